#pragma once
/// \file sampling_options.hpp
/// Options shared by the sampling commands (uncertainty, sobol): the lift, --spec, --samples, --seed,
/// --criterion, --threads, and the header every output of theirs carries.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "liftdyn/shiplift/uncertainty.hpp"
#include "options.hpp"

namespace liftdyn::cli {

struct SamplingOptions {
  LiftOptions lift;
  std::string spec;
  std::uint64_t samples = 0;
  std::uint64_t seed = 0;
  std::string criterion = "static";
  int threads = 0;
  /// Loads the lift and the spec and builds the problem (make_uncertainty_problem()).
  UncertaintyProblem problem(double n_required) const;
};

void add_sampling_options(CLI::App* command, SamplingOptions& options);

/// JSON keys version, lift, model, criterion, spec, samples, seed, inputs (parameter -> distribution text).
nlohmann::json sampling_header(const SamplingOptions& options, const UncertaintyProblem& problem);
/// The same as text lines for the table format.
std::string sampling_summary(const SamplingOptions& options, const UncertaintyProblem& problem);

}  // namespace liftdyn::cli
