#include <fmt/format.h>

#include "commands.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"
#include "liftdyn/version.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

struct SensitivityCommand {
  LiftOptions lift;
  std::optional<double> a;
  std::string format;
};

const std::vector<std::string> kColumns = {"parameter",
                                           "value",
                                           "d_a_cr_static",
                                           "elasticity_static",
                                           "elasticity_static_eigen",
                                           "elasticity_eq18",
                                           "elasticity_eq23",
                                           "elasticity_eq29",
                                           "d_sigma"};

std::vector<std::optional<double>> values(const ParameterSensitivity& r) {
  return {r.value,           r.d_static,        r.elasticity_static, r.elasticity_static_eigen,
          r.elasticity_eq18, r.elasticity_eq23, r.elasticity_eq29,   r.d_sigma};
}

void run(const SensitivityCommand& command) {
  const LiftParameters p = command.lift.load_lift().parameters;
  const SensitivityReport r = sensitivity_report(p, command.a, command.lift.variant());
  if (command.format == "json") {
    nlohmann::json rows = nlohmann::json::array();
    for (const ParameterSensitivity& s : r.rows) {
      nlohmann::json row = {{"parameter", s.parameter}};
      const auto v = values(s);
      for (std::size_t c = 0; c < v.size(); ++c) row[kColumns[c + 1]] = json_number(v[c]);
      rows.push_back(row);
    }
    emit(nlohmann::json{{"version", version()},
                        {"units",
                         {{"a", "m"},
                          {"a_cr_static", "m"},
                          {"a_cr_eq18", "m"},
                          {"a_prime_eq23", "m"},
                          {"a_dprime_eq29", "m"},
                          {"spectral_abscissa", "1/s"},
                          {"value", "SI unit of the parameter"},
                          {"d_a_cr_static", "m per unit of the parameter"},
                          {"elasticity", "1"},
                          {"d_sigma", "1/s per unit of the parameter"}}},
                        {"lift", r.lift},
                        {"model", command.lift.model},
                        {"a", r.a},
                        {"a_cr_static", json_number(r.a_cr_static)},
                        {"a_cr_eq18", json_number(r.a_cr_eq18)},
                        {"a_prime_eq23", json_number(r.a_prime_eq23)},
                        {"a_dprime_eq29", json_number(r.a_dprime_eq29)},
                        {"spectral_abscissa", r.spectral_abscissa},
                        {"status", r.status},
                        {"rows", rows}}
             .dump(2) +
         "\n");
    return;
  }
  TextTable table;
  table.columns = kColumns;
  for (const ParameterSensitivity& s : r.rows) {
    std::vector<std::string> cells = {s.parameter};
    for (const auto& v : values(s)) cells.push_back(format_number(v ? std::optional<double>(*v + 0.0) : v));
    table.rows.push_back(cells);
  }
  if (command.format == "csv") {
    emit(render_csv(table));
    return;
  }
  emit(fmt::format("lift {} (model {}): a_cr_static {} m, Eq. (18) {} m, Eq. (23) {} m, Eq. (29) {} m; "
                   "spectral abscissa {} 1/s at a = {} m; {}\n\n",
                   r.lift, command.lift.model, format_number(r.a_cr_static), format_number(r.a_cr_eq18),
                   format_number(r.a_prime_eq23), format_number(r.a_dprime_eq29),
                   format_number(r.spectral_abscissa), format_number(r.a), r.status) +
       render_table(table) +
       "\nelasticity = (p / a) da/dp by forward AD: static = root of det S = 0 (implicit differentiation),\n"
       "static_eigen = the same via -(dlambda/dp)/(dlambda/da) of the critical eigenvalue, eq18/23/29 as "
       "printed;\n"
       "d_sigma = d(max Re lambda)/dp at a (left and right eigenvectors).\n");
}

}  // namespace

void register_sensitivity_command(CLI::App& app) {
  auto command = std::make_shared<SensitivityCommand>();
  CLI::App* sub =
      app.add_subcommand("sensitivity", "exact local sensitivities of a_cr to every parameter (forward AD)");
  add_lift_options(sub, command->lift);
  sub->add_option("--a", command->a, "distance [m] where d(max Re lambda)/dp is evaluated (default a0)")
      ->check(positive_finite());
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
