#include "sampling_options.hpp"

#include <fmt/format.h>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {

UncertaintyProblem SamplingOptions::problem(const LiftTable& lifts, double n_required) const {
  numerics::require_samples(samples, max_samples);
  const LiftParameters nominal = lifts.find(lift.lift).parameters;
  return make_uncertainty_problem(nominal, read_uncertainty_spec(spec),
                                  parse_enum<UncertaintyCriterion>(criterion), lift.variant(), samples, seed,
                                  n_required);
}

void add_sampling_options(CLI::App* command, SamplingOptions& options) {
  add_lift_options(command, options.lift);
  command
      ->add_option("--spec", options.spec,
                   "uncertainty spec CSV (docs/cli.md; e.g. data/uncertainty_example.csv)")
      ->required();
  command->add_option("--samples", options.samples, "number of samples N >= 1")
      ->required()
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  command
      ->add_option("--max-samples", options.max_samples,
                   "most samples allowed (default 1e10, the sample limit: docs/uncertainty.md)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  command->add_option("--seed", options.seed, "seed of the counter-based generator (0 .. 2^64 - 1)")
      ->required()
      ->check(unsigned_64_integer());
  command->add_option("--criterion", options.criterion, "static (det S = 0, default), eigen or eq18")
      ->check(CLI::IsMember(enum_name_list<UncertaintyCriterion>()));
  add_threads_option(command, options.threads);
  add_output_option(command, options.output);
}

Document sampling_document(const SamplingOptions& options, const LiftTable& lifts,
                           const UncertaintyProblem& problem) {
  Document d = options.lift.document(lifts);
  d.add("lift", "", problem.nominal.name);
  d.add("criterion", "", enum_name(problem.criterion));
  d.add("spec", "", options.spec);
  d.add("samples", "", std::int64_t(problem.samples));
  d.add("seed", "", std::to_string(problem.seed));  // up to 2^64 - 1: text, exact in every format
  Group inputs;
  for (const UncertainInput& in : problem.inputs)
    inputs.entries.push_back({model_input_name(in.input), "", in.distribution.describe()});
  d.add("inputs", "", inputs);
  return d;
}

}  // namespace liftdyn::cli
