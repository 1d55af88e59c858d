#pragma once
/// \file sampling_options.hpp
/// Options shared by the sampling commands (uncertainty, sobol): the lift, --spec, --samples, --seed,
/// --criterion, --max-samples, --threads, --output, and the header every output of theirs carries.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "liftdyn/numerics/work_limits.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {

struct SamplingOptions {
  LiftOptions lift;
  std::string spec;
  std::uint64_t samples = 0;
  std::uint64_t max_samples = numerics::kDefaultMaxSamples;  ///< --max-samples (work_limits.hpp).
  std::uint64_t seed = 0;
  std::string criterion = "static";
  int threads = 0;
  std::optional<std::string> output;  ///< --output FILE (output.hpp add_output_option()).
  /// Refuses samples above max_samples, reads the spec and builds the problem
  /// (make_uncertainty_problem()) for the lift in `lifts`.
  UncertaintyProblem problem(const LiftTable& lifts, double n_required) const;
};

void add_sampling_options(CLI::App* command, SamplingOptions& options);

/// The document every sampling command starts from: the lifts file, the model, `lift`, `criterion`,
/// `spec`, `samples`, `seed` and `inputs` (parameter -> its distribution).
Document sampling_document(const SamplingOptions& options, const LiftTable& lifts,
                           const UncertaintyProblem& problem);

}  // namespace liftdyn::cli
