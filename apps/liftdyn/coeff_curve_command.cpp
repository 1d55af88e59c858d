#include <fmt/format.h>

#include "commands.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct CoeffCurveCommand {
  LiftOptions lift;
  double a_min = 0.0;
  double a_max = 30.0;
  int steps = 301;
  int threads = 0;
  std::string format;
};

void run(const CoeffCurveCommand& command) {
  const LiftParameters p = command.lift.load_lift().parameters;
  const CoefficientCurve curve = coefficient_curve(p, command.a_min, command.a_max, command.steps,
                                                   command.lift.variant(), command.threads);
  TextTable table;
  table.columns = {"a"};
  for (int i = kFirstSearchedCoefficient; i <= kLastSearchedCoefficient; ++i)
    table.columns.push_back(fmt::format("b{}", i));
  for (std::size_t k = 0; k < curve.a.size(); ++k) {
    std::vector<std::string> row{format_number(curve.a[k])};
    for (int i = kFirstSearchedCoefficient; i <= kLastSearchedCoefficient; ++i)
      row.push_back(format_number(curve.b[k](i)));
    table.rows.push_back(row);
  }
  if (command.format == "csv") {
    emit(render_csv(table));
  } else if (command.format == "json") {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t k = 0; k < curve.a.size(); ++k) {
      nlohmann::json row = {{"a", curve.a[k]}};
      for (int i = kFirstSearchedCoefficient; i <= kLastSearchedCoefficient; ++i)
        row[fmt::format("b{}", i)] = curve.b[k](i);
      out.push_back(row);
    }
    emit(out.dump(2) + "\n");
  } else {
    emit(render_table(table) +
         fmt::format("\nlift {}: b_i [1/s^i], SI units (monic, as `stability`); a = 0 is "
                     "evaluated at {} m (the model needs a > 0)\n",
                     p.name, format_number(kSmallestDistance)));
  }
}

}  // namespace

void register_coeff_curve_command(CLI::App& app) {
  auto command = std::make_shared<CoeffCurveCommand>();
  CLI::App* sub = app.add_subcommand(
      "coeff-curve", "coefficients b10..b14 of the characteristic polynomial against a (Fig. 3)");
  add_lift_options(sub, command->lift);
  sub->add_option("--a-min", command->a_min, "first a [m], >= 0 (a = 0 is evaluated at 1e-6 m)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--a-max", command->a_max, "last a [m], > a-min")->check(positive_finite());
  sub->add_option("--steps", command->steps, "number of values of a, >= 2");
  add_threads_option(sub, command->threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
