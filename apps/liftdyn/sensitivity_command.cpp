#include <fmt/format.h>

#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

/// Elasticities d ln a_cr / d ln p are O(0.01..1); below this they are rounding [-].
constexpr double kElasticityResolution = 1e-12;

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
  d.add("lift", "", r.lift);
  d.add("a", "m", r.a);
  d.add("a_cr_static", "m", number(r.a_cr_static));
  d.add("a_cr_eq18", "m", number(r.a_cr_eq18));
  d.add("a_prime_eq23", "m", number(r.a_prime_eq23));
  d.add("a_dprime_eq29", "m", number(r.a_dprime_eq29));
  d.add("spectral_abscissa", "1/s", r.spectral_abscissa);
  d.add("status", "", r.status);
  Table& table = d.add_table("rows");
  // The parameters have different units: `unit` names each row's, the derivatives are per that unit.
  // An elasticity below kElasticityResolution is the rounding of a parameter the criterion does not
  // depend on (8e-16 for L in the static criterion): 0 in the table format.
  table.columns = {{"parameter", ""},
                   {"unit", ""},
                   {"value", "unit"},
                   {"d_a_cr_static", "m/unit"},
                   {"elasticity_static", "-", kElasticityResolution},
                   {"elasticity_static_eigen", "-", kElasticityResolution},
                   {"elasticity_eq18", "-", kElasticityResolution},
                   {"elasticity_eq23", "-", kElasticityResolution},
                   {"elasticity_eq29", "-", kElasticityResolution},
                   {"d_sigma", "1/s/unit"}};
  for (const ParameterSensitivity& s : r.rows)
    table.add_row({s.parameter, parameter_unit(s.parameter), number(s.value), number(s.d_static),
                   number(s.elasticity_static), number(s.elasticity_static_eigen), number(s.elasticity_eq18),
                   number(s.elasticity_eq23), number(s.elasticity_eq29), number(s.d_sigma)});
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
