#include <fmt/format.h>

#include <cmath>

#include "commands.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct CoeffMinCommand {
  LiftOptions lift;
  double a_min = 0.0;
  double a_max = 200.0;
  int threads = 0;
  std::string format;
};

void run(const CoeffMinCommand& command) {
  const LiftParameters p = command.lift.load_lift().parameters;
  CoefficientSearchOptions options;
  options.a_min = command.a_min;
  options.a_max = command.a_max;
  options.variant = command.lift.variant();
  options.threads = command.threads;
  const std::vector<CoefficientMinimum> minima = minimize_coefficients(p, options);
  const numerics::RootSearchResult root = b14_root(p, options);
  const std::optional<double> b14_zero =
      root.status == numerics::RootStatus::kConverged ? std::optional<double>(root.root) : std::nullopt;
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  const CriticalDistance s = a_cr_static(p, critical);
  const std::optional<double> a_static = s.value();
  const std::optional<double> difference =
      b14_zero && a_static ? std::optional<double>(std::abs(*b14_zero - *a_static) / *a_static)
                           : std::nullopt;

  if (command.format == "json") {
    nlohmann::json out = nlohmann::json::array();
    for (const CoefficientMinimum& m : minima) {
      nlohmann::json row = {{"i", m.i},
                            {"min", m.min},
                            {"argmin", m.argmin},
                            {"scale", m.scale},
                            {"status", enum_name(m.summary.status)},
                            {"evaluations", m.summary.global_evaluations + m.summary.local_evaluations}};
      if (m.i == kPolynomialDegree) {
        row["root"] = json_number(b14_zero);
        row["a_cr_static"] = json_number(a_static);
        row["root_relative_difference"] = json_number(difference);
      }
      out.push_back(row);
    }
    emit(out.dump(2) + "\n");
    return;
  }
  TextTable table;
  table.columns = {"i", "min", "argmin", "scale", "status"};
  for (const CoefficientMinimum& m : minima) {
    table.rows.push_back({std::to_string(m.i), format_number(m.min), format_number(m.argmin),
                          format_number(m.scale), enum_name(m.summary.status)});
  }
  if (command.format == "csv") {
    emit(render_csv(table));
    return;
  }
  emit(render_table(table) +
       fmt::format(
           "\nlift {}, model {}, a in [{}, {}] m (evaluated from {} m: the model needs a > 0)\n"
           "b_i in SI units [1/s^i], monic (the normalisation of `stability`); paper 1's printed minima\n"
           "[63, 57, 22, -45, -258] are in an unstated normalisation and are not comparable.\n"
           "root of b14(a): {} m; a_cr_static (det S = 0): {} m; relative difference {}\n",
           p.name, command.lift.model, format_number(command.a_min), format_number(command.a_max),
           format_number(std::max(command.a_min, kSmallestDistance)), format_number(b14_zero),
           format_number(a_static), difference ? fmt::format("{:.2e}", *difference) : "-"));
}

}  // namespace

void register_coeff_min_command(CLI::App& app) {
  auto command = std::make_shared<CoeffMinCommand>();
  CLI::App* sub = app.add_subcommand(
      "coeff-min",
      "minima of the characteristic-polynomial coefficients b10..b14 over a (NLopt), root of b14");
  add_lift_options(sub, command->lift);
  sub->add_option("--a-min", command->a_min, "lower end of a [m], >= 0 (a = 0 is evaluated at 1e-6 m)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--a-max", command->a_max, "upper end of a [m], > a-min")->check(positive_finite());
  add_threads_option(sub, command->threads);
  add_format_option(sub, command->format, {"table", "json", "csv"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
