#include "sampling_options.hpp"

#include <fmt/format.h>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/version.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {

UncertaintyProblem SamplingOptions::problem(double n_required) const {
  const LiftParameters nominal = lift.load_lift().parameters;
  return make_uncertainty_problem(nominal, read_uncertainty_spec(spec),
                                  parse_uncertainty_criterion(criterion), lift.variant(), samples, seed,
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
  command->add_option("--seed", options.seed, "seed of the counter-based generator (0 .. 2^64 - 1)")
      ->required();
  command->add_option("--criterion", options.criterion, "static (det S = 0, default), eigen or eq18")
      ->check(CLI::IsMember({"static", "eigen", "eq18"}));
  add_threads_option(command, options.threads);
}

nlohmann::json sampling_header(const SamplingOptions& options, const UncertaintyProblem& problem) {
  nlohmann::json inputs = nlohmann::json::object();
  for (const UncertainInput& in : problem.inputs)
    inputs[model_input_name(in.input)] = in.distribution.describe();
  return {{"version", version()},        {"lift", problem.nominal.name},
          {"model", options.lift.model}, {"criterion", uncertainty_criterion_name(problem.criterion)},
          {"spec", options.spec},        {"samples", problem.samples},
          {"seed", problem.seed},        {"inputs", inputs}};
}

std::string sampling_summary(const SamplingOptions& options, const UncertaintyProblem& problem) {
  std::string text =
      fmt::format("lift {} (model {}), criterion {}, {} samples, seed {}, spec {}\n", problem.nominal.name,
                  options.lift.model, uncertainty_criterion_name(problem.criterion), problem.samples,
                  problem.seed, options.spec);
  for (const UncertainInput& in : problem.inputs) {
    text += fmt::format("  {:<7} {}\n", model_input_name(in.input), in.distribution.describe());
  }
  return text;
}

}  // namespace liftdyn::cli
