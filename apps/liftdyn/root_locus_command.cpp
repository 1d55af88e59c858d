#include <fmt/format.h>

#include "commands.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/root_locus.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct RootLocusCommand {
  LiftOptions lift;
  RootLocusOptions locus;
  std::string format;
};

void run(const RootLocusCommand& command) {
  const LiftParameters p = command.lift.load_lift().parameters;
  RootLocusOptions options = command.locus;
  options.variant = command.lift.variant();
  const RootLocus locus = root_locus(p, options);
  auto is_crossing_branch = [&](int j) {
    for (const auto& c : locus.crossings) {
      if (c.branch == j) return true;
    }
    return false;
  };
  if (command.format == "csv") {
    TextTable table;
    table.columns = {"a", "branch", "re", "im", "crosses"};
    for (std::size_t k = 0; k < locus.a.size(); ++k) {
      for (int j = 0; j < kNumStates; ++j) {
        table.rows.push_back(
            {format_number(locus.a[k]), std::to_string(j), format_number(locus.branches[k](j).real()),
             format_number(locus.branches[k](j).imag()), is_crossing_branch(j) ? "true" : "false"});
      }
    }
    emit(render_csv(table));
    return;
  }
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  const CriticalDistance eigen = a_cr_eigen(p, critical);
  const std::optional<double> a_eigen = eigen.value();
  if (command.format == "json") {
    nlohmann::json crossings = nlohmann::json::array();
    for (const auto& c : locus.crossings) {
      crossings.push_back({{"branch", c.branch},
                           {"a", c.a},
                           {"direction", c.direction > 0 ? "destabilising" : "stabilising"},
                           {"eigenvalue", {c.eigenvalue.real(), c.eigenvalue.imag()}},
                           {"dominant_dof", enum_name(c.dominant_dof)},
                           {"brent_evaluations", c.refinement.evaluations}});
    }
    nlohmann::json branches = nlohmann::json::array();
    for (std::size_t k = 0; k < locus.a.size(); ++k) {
      nlohmann::json step = nlohmann::json::array();
      for (int j = 0; j < kNumStates; ++j)
        step.push_back({locus.branches[k](j).real(), locus.branches[k](j).imag()});
      branches.push_back(step);
    }
    emit(nlohmann::json{{"lift", p.name},
                        {"model", command.lift.model},
                        {"a", locus.a},
                        {"branches", branches},
                        {"crossings", crossings},
                        {"a_cr_eigen", json_number(a_eigen)}}
             .dump(2) +
         "\n");
    return;
  }
  TextTable table;
  table.columns = {"branch", "a_crossing", "direction", "re", "im", "dominant"};
  for (const auto& c : locus.crossings) {
    table.rows.push_back(
        {std::to_string(c.branch), format_number(c.a), c.direction > 0 ? "destabilising" : "stabilising",
         format_number(c.eigenvalue.real()), format_number(c.eigenvalue.imag()), enum_name(c.dominant_dof)});
  }
  emit(fmt::format("lift {}, model {}: {} values of a in [{}, {}] m, {} crossing(s) of Re = 0\n\n", p.name,
                   command.lift.model, locus.a.size(), format_number(options.from), format_number(options.to),
                   locus.crossings.size()) +
       render_table(table) +
       fmt::format("\na_cr_eigen (max Re(lambda) = 0): {} m\n", format_number(a_eigen)));
}

}  // namespace

void register_root_locus_command(CLI::App& app) {
  auto command = std::make_shared<RootLocusCommand>();
  CLI::App* sub = app.add_subcommand(
      "root-locus", "the 14 eigenvalues as continuous branches in a, and their crossings of Re = 0");
  add_lift_options(sub, command->lift);
  sub->add_option("--from", command->locus.from, "first a [m], > 0")->required()->check(positive_finite());
  sub->add_option("--to", command->locus.to, "last a [m], > from")->required()->check(positive_finite());
  sub->add_option("--steps", command->locus.steps, "number of values of a, >= 2")->required();
  add_threads_option(sub, command->locus.threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
