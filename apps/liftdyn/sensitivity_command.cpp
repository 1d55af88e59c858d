#include <fmt/format.h>

#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

struct SensitivityCommand {
  LiftOptions lift;
  std::optional<double> a;
  std::string format;
};

void run(const SensitivityCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const SensitivityReport r = sensitivity_report(p, command.a, command.lift.variant());
  Document d = std::move(lift.document);
  d.title = fmt::format("local sensitivities of the critical distance of {} (forward-mode AD)", r.lift);
  d.add_fields(r);
  // The parameters have different units: `unit` names each row's, the derivatives are per that unit.
  d.add_field_table("rows", r.rows);
  d.notes = {
      "elasticity = (p / a_cr) d a_cr / dp by forward AD: static = root of det S = 0 (implicit "
      "differentiation),",
      "static_eigen = the same via -(d lambda / dp) / (d lambda / da) of the critical eigenvalue, eq18/23/29 "
      "as printed;",
      "d_sigma = d (max Re lambda) / dp at a (left and right eigenvectors)."};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_sensitivity_command(CLI::App& app) {
  auto [sub, command] = add_command<SensitivityCommand>(
      app, "sensitivity", "exact local sensitivities of a_cr to every parameter (forward AD)", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--a", command->a, "distance [m] where d(max Re lambda)/dp is evaluated (default a0)")
      ->check(positive_finite());
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
