#include <fmt/format.h>

#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct StabilityCommand {
  LiftOptions lift;
  double a = 0.0;
  bool undamped = false;
  std::string format;
};

void run(const StabilityCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftRecord& record = lift.record;
  const LiftParameters p = command.undamped ? record.parameters.undamped() : record.parameters;
  const SecondOrderSystem system = assemble_second_order(p, command.a, command.lift.variant());
  const StateMatrix A = state_matrix(system);
  const StabilityReport report = analyze_stability(A);

  Document d = std::move(lift.document);
  d.title = fmt::format("stability of {} at a = {} m", p.name, command.a);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("damped", "", p.damped());
  d.add("eigenvalues", "1/s", number_rows(report.eigenvalues));
  d.add("eigenvalue_error_bounds", "1/s", numbers(report.eigenvalue_error_bounds));
  std::vector<Entry> scalars = field_entries(report);
  insert_after(scalars, "spectral_abscissa", {"coefficients", "1/s^i", numbers(report.coefficients)});
  d.add_entries(std::move(scalars));
  d.add_field_table("modes", modal_table(A, system.M.diagonal()));
  d.add_field_table("hurwitz_determinants", hurwitz_rows(report.hurwitz));
  d.add("state_matrix", "SI", number_rows(A));
  d.notes = {
      "coefficients: b0..b14 of the monic characteristic polynomial, b_i in 1/s^i; the verdict is the "
      "eigenvalues'" +
      std::string(report.verdicts_agree ? "" : " (the Routh-Hurwitz verdict DISAGREES)")};
  if (report.verdict == Verdict::kMarginal)
    d.notes.push_back("verdict marginal: " + unresolved_verdict_cause(p));
  emit(d, parse_format(command.format));
}

}  // namespace

void register_stability_command(CLI::App& app) {
  auto [sub, command] = add_command<StabilityCommand>(
      app, "stability", "eigenvalues, characteristic polynomial and Hurwitz test at one a", run);
  add_lift_options(sub, command->lift);
  add_distance_option(sub, command->a);
  sub->add_flag("--undamped", command->undamped, "set gamma1 = gamma2 = gamma3 = 0");
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
