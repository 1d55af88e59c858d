#include <fmt/format.h>

#include <utility>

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
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  RootLocusOptions options = command.locus;
  options.variant = command.lift.variant();
  const RootLocus locus = root_locus(p, options);
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  const CriticalDistance eigen = a_cr_eigen(p, critical);

  Document d = std::move(lift.document);
  d.title = fmt::format("root locus of {}: {} values of a in [{}, {}] m, {} crossing(s) of Re = 0", p.name,
                        locus.a.size(), options.from, options.to, locus.crossings.size());
  d.add("lift", "", p.name);
  d.add_field_table("points", root_locus_points(locus));
  d.add_field_table("crossings", locus.crossings);
  d.add("a_cr_eigen", "m", number(eigen.value()));
  d.add("a_cr_eigen_status", "", enum_name(eigen.status));
  emit(d, parse_format(command.format));
}

}  // namespace

void register_root_locus_command(CLI::App& app) {
  auto [sub, command] = add_command<RootLocusCommand>(
      app, "root-locus", "the 14 eigenvalues as continuous branches in a, and their crossings of Re = 0",
      run);
  add_lift_options(sub, command->lift);
  sub->add_option("--from", command->locus.from, "first a [m], > 0")->required()->check(positive_finite());
  sub->add_option("--to", command->locus.to, "last a [m], > from")->required()->check(positive_finite());
  sub->add_option("--steps", command->locus.steps, "number of values of a, >= 2")
      ->required()
      ->check(integer_at_least(2));
  add_threads_option(sub, command->locus.threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
