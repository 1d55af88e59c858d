#include <fmt/format.h>

#include <utility>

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

/// The entries of one optimum (the eq18 one at the top level, the exact one under `exact`): its fields,
/// with the names of its active bounds and (unless the search failed) its KKT data.
std::vector<Entry> optimum_entries(const HdOptimum& o) {
  Texts active;
  for (const auto& [k, name] : {std::pair{0, "H"}, std::pair{1, "d"}}) {
    const HdVariableKkt& v = o.kkt[static_cast<std::size_t>(k)];
    if (v.at_lower || v.at_upper) active.push_back(std::string(name) + (v.at_lower ? "_min" : "_max"));
  }
  std::vector<Entry> entries = field_entries(o);
  insert_after(entries, "criterion", {"active_bounds", "", active});
  const bool found = o.summary.status != numerics::SearchStatus::kFailed;
  const Group kkt{{{"H", "", field_group(o.kkt[0])}, {"d", "", field_group(o.kkt[1])}}};
  insert_after(entries, "R", {"kkt", "", found ? Value(kkt) : Value()});
  return entries;
}

void run(const OptimizeHdCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& base = lift.record.parameters;
  HdDesignOptions options;
  options.box = command.box;
  options.variant = command.lift.variant();
  const HdDesign design = optimize_hd(base, options);

  Document d = std::move(lift.document);
  d.title = fmt::format("a(H, d) of {} minimised over the box (Eq. 18 and the exact criterion)", base.name);
  d.add("lift", "", base.name);
  d.add("box", "", field_group(command.box));
  d.add_fields(options);  // the rope group
  for (Entry& e : optimum_entries(design.eq18)) d.entries.push_back(std::move(e));
  std::vector<Entry> exact = optimum_entries(design.exact);
  exact.push_back({"a_cr_static_check", "m", number(design.a_cr_static_check)});
  d.add("exact", "", Group{exact});
  d.notes = {
      "K by Eq. (32); R = hoist_diameter_ratio d / 2; multiplier: KKT multiplier of the active bound "
      "[m/m] (>= 0 at a minimum)",
      "eq18 search: " + design.eq18.summary.brief_report(),
      "static search: " + design.exact.summary.brief_report()};
  for (const HdOptimum* o : {&design.eq18, &design.exact}) {
    if (o->summary.status == numerics::SearchStatus::kFailed && !d.numerical_failure)
      d.numerical_failure = fmt::format("the {} search found no optimum in the box: {}",
                                        enum_name(o->criterion), o->summary.brief_report());
  }
  emit(d, parse_format(command.format));
}

}  // namespace

void register_optimize_hd_command(CLI::App& app) {
  auto [sub, command] = add_command<OptimizeHdCommand>(
      app, "optimize-hd",
      "minimise the critical distance over lifting height H and rope diameter d (Sec. 3.4)", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--H-min", command->box.H_min, "smallest lifting height [m]")->check(positive_finite());
  sub->add_option("--H-max", command->box.H_max, "largest lifting height [m]")->check(positive_finite());
  sub->add_option("--d-min", command->box.d_min, "smallest rope diameter [m]")->check(positive_finite());
  sub->add_option("--d-max", command->box.d_max, "largest rope diameter [m]")->check(positive_finite());
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
