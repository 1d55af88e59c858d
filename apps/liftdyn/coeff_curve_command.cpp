#include <fmt/format.h>

#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct CoeffCurveCommand {
  LiftOptions lift;
  double a_min = kCurveFrom;
  double a_max = kCurveTo;
  int steps = kCurveSteps;
  int threads = 0;
  std::string format;
};

void run(const CoeffCurveCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const CoefficientCurve curve = coefficient_curve(p, command.a_min, command.a_max, command.steps,
                                                   command.lift.variant(), command.threads);
  Document d = std::move(lift.document);
  d.title = fmt::format("coefficients b10..b14 of {} against a", p.name);
  d.add("lift", "", p.name);
  d.add_field_table("rows", curve.a.size(), [&](std::size_t k) {
    return CoefficientCurvePoint{curve.a[k], curve.b[k]};
  });
  d.notes = {fmt::format("b_i monic, as `stability`; a = 0 is evaluated at {} m (the model needs a > 0)",
                         kSmallestDistance)};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_coeff_curve_command(CLI::App& app) {
  auto [sub, command] = add_command<CoeffCurveCommand>(
      app, "coeff-curve", "coefficients b10..b14 of the characteristic polynomial against a (Fig. 3)", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--a-min", command->a_min, "first a [m], >= 0 (a = 0 is evaluated at 1e-6 m)")
      ->check(non_negative_finite());
  sub->add_option("--a-max", command->a_max, "last a [m], > a-min")->check(positive_finite());
  sub->add_option("--steps", command->steps, "number of values of a, >= 2")->check(integer_at_least(2));
  add_threads_option(sub, command->threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
