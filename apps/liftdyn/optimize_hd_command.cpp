#include <fmt/format.h>

#include "commands.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

struct OptimizeHdCommand {
  LiftOptions lift;
  HdBox box;
  std::string format;
};

const char* active_bound(const HdVariableKkt& k) {
  return k.at_lower ? "lower" : (k.at_upper ? "upper" : "none");
}

nlohmann::json kkt_json(const HdVariableKkt& k) {
  return {{"active", active_bound(k)}, {"derivative", k.derivative}, {"multiplier", k.multiplier}};
}

nlohmann::json optimum_json(const HdOptimum& o) {
  nlohmann::json active = nlohmann::json::array();
  for (const auto& [k, name] : {std::pair{0, "H"}, std::pair{1, "d"}}) {
    const HdVariableKkt& v = o.kkt[static_cast<std::size_t>(k)];
    if (v.at_lower || v.at_upper) active.push_back(std::string(name) + (v.at_lower ? "_min" : "_max"));
  }
  return {{"criterion", enum_name(o.criterion)},
          {"active_bounds", active},
          {"H", o.H},
          {"d", o.d},
          {"a_min", o.a_min},
          {"K", o.K},
          {"R", o.R},
          {"kkt", {{"H", kkt_json(o.kkt[0])}, {"d", kkt_json(o.kkt[1])}}},
          {"status", enum_name(o.summary.status)},
          {"evaluations", o.summary.global_evaluations + o.summary.local_evaluations}};
}

void run(const OptimizeHdCommand& command) {
  const LiftParameters base = command.lift.load_lift().parameters;
  HdDesignOptions options;
  options.box = command.box;
  options.variant = command.lift.variant();
  const HdDesign design = optimize_hd(base, options);
  if (command.format == "json") {
    nlohmann::json out = optimum_json(design.eq18);
    out["lift"] = base.name;
    out["box"] = {{"H_min", command.box.H_min},
                  {"H_max", command.box.H_max},
                  {"d_min", command.box.d_min},
                  {"d_max", command.box.d_max}};
    out["rope"] = {
        {"N", options.N}, {"E", options.E}, {"hoist_diameter_ratio", options.hoist_diameter_ratio}};
    out["exact"] = optimum_json(design.exact);
    out["exact"]["a_cr_static_check"] = json_number(design.a_cr_static_check);
    emit(out.dump(2) + "\n");
    return;
  }
  TextTable table;
  table.columns = {"criterion", "H",       "d",    "a_min", "K",     "R",     "H bound",
                   "mu_H",      "d bound", "mu_d", "da/dH", "da/dd", "status"};
  for (const HdOptimum* o : {&design.eq18, &design.exact}) {
    table.rows.push_back({enum_name(o->criterion), format_number(o->H), format_number(o->d),
                          format_number(o->a_min), format_number(o->K), format_number(o->R),
                          active_bound(o->kkt[0]), format_number(o->kkt[0].multiplier),
                          active_bound(o->kkt[1]), format_number(o->kkt[1].multiplier),
                          format_number(o->kkt[0].derivative), format_number(o->kkt[1].derivative),
                          enum_name(o->summary.status)});
  }
  emit(render_table(table) +
       fmt::format(
           "\nlift {}: a(H, d) minimised over H in [{}, {}] m, d in [{}, {}] m; K by Eq. (32) with N = {}, "
           "E = {} Pa; R = {} d / 2.\nmu: KKT multiplier of the active bound [m/m] (>= 0 at a minimum); "
           "a_cr_static at the static optimum: {} m\neq18 search: {}\nstatic search: {}\n",
           base.name, format_number(command.box.H_min), format_number(command.box.H_max),
           format_number(command.box.d_min), format_number(command.box.d_max), format_number(options.N),
           format_number(options.E), format_number(options.hoist_diameter_ratio),
           format_number(design.a_cr_static_check), design.eq18.summary.brief_report(),
           design.exact.summary.brief_report()));
}

}  // namespace

void register_optimize_hd_command(CLI::App& app) {
  auto command = std::make_shared<OptimizeHdCommand>();
  CLI::App* sub = app.add_subcommand(
      "optimize-hd", "minimise the critical distance over lifting height H and rope diameter d (Sec. 3.4)");
  add_lift_options(sub, command->lift);
  sub->add_option("--H-min", command->box.H_min, "smallest lifting height [m]")->check(positive_finite());
  sub->add_option("--H-max", command->box.H_max, "largest lifting height [m]")->check(positive_finite());
  sub->add_option("--d-min", command->box.d_min, "smallest rope diameter [m]")->check(positive_finite());
  sub->add_option("--d-max", command->box.d_max, "largest rope diameter [m]")->check(positive_finite());
  add_format_option(sub, command->format, {"table", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
