#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct CoeffMinCommand {
  LiftOptions lift;
  CoefficientSearchOptions search;  ///< Filled by the options, apart from `variant`.
  std::string format;
};

void run(const CoeffMinCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  CoefficientSearchOptions options = command.search;
  options.variant = command.lift.variant();
  const std::vector<CoefficientMinimum> minima = minimize_coefficients(p, options);
  const B14RootCheck check = b14_root_check(p, options);

  Document d = std::move(lift.document);
  d.title =
      fmt::format("minima of b10..b14 of {} over a in [{}, {}] m", p.name, options.a_min, options.a_max);
  d.add("lift", "", p.name);
  d.add("a_min", "m", options.a_min);
  d.add("a_max", "m", options.a_max);
  d.add("a_evaluated_from", "m", std::max(options.a_min, kSmallestDistance));
  d.add_field_table("minima", minima);
  d.add_fields(check);
  d.notes = {"b_i in SI units [1/s^i], monic (the normalisation of `stability`); paper 1's printed minima",
             "[63, 57, 22, -45, -258] are in an unstated normalisation and are not comparable."};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_coeff_min_command(CLI::App& app) {
  auto [sub, command] = add_command<CoeffMinCommand>(
      app, "coeff-min",
      "minima of the characteristic-polynomial coefficients b10..b14 over a (NLopt), root of b14", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--a-min", command->search.a_min, "lower end of a [m], >= 0 (a = 0 is evaluated at 1e-6 m)")
      ->check(non_negative_finite());
  sub->add_option("--a-max", command->search.a_max, "upper end of a [m], > a-min")->check(positive_finite());
  add_threads_option(sub, command->search.threads);
  add_format_option(sub, command->format, {"table", "json", "csv"});
}

}  // namespace liftdyn::cli
