#include "liftdyn/shiplift/global_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "liftdyn/numerics/parallel_for.hpp"

namespace liftdyn {

numerics::SobolPlan sobol_plan(const UncertaintyProblem& problem, int bootstrap) {
  if (problem.samples < 2) throw std::invalid_argument("sobol needs samples >= 2, got 1");
  numerics::SobolPlan plan;
  plan.samples = problem.samples;
  plan.dimensions = static_cast<int>(problem.inputs.size());
  plan.seed = problem.seed;
  plan.bootstrap = bootstrap;
  plan.reference = problem.reference_a_cr;
  // The criteria's accuracy: the root searches' relative tolerance (1e-13, root_finding.hpp), which
  // also bounds the closed forms' rounding.
  plan.resolution = 1e-13 * std::max(1.0, problem.reference_a_cr);
  return plan;
}

std::vector<numerics::SobolBlockSums> run_sobol_blocks(const UncertaintyProblem& problem,
                                                       const numerics::SobolPlan& plan, std::uint64_t first,
                                                       std::uint64_t end, int threads,
                                                       const numerics::Progress& progress) {
  if (first > end || end > numerics::sobol_block_count(plan.samples)) {
    throw std::invalid_argument(fmt::format("sobol blocks [{}, {}) out of range", first, end));
  }
  const numerics::SobolModel model = [&problem](const std::vector<double>& u, double& value) {
    ModelInputs<double> x = model_inputs(problem.nominal);
    for (std::size_t k = 0; k < u.size(); ++k)
      x[problem.inputs[k].input] = problem.inputs[k].distribution.sample(u[k]);
    try {
      const CriterionValue c = evaluate_criterion(problem, x);
      value = c.a_cr;
      return c.status == CriticalStatus::kFound;
    } catch (const std::exception&) {
      return false;  // matrices that overflow at an extreme sample: the row is excluded
    }
  };
  const auto count = static_cast<std::size_t>(end - first);
  std::vector<numerics::SobolBlockSums> blocks(count);
  const int workers = numerics::resolve_threads(threads, count, "sobol");
  numerics::ProgressReporter reporter(progress, numerics::sobol_block_first_row(plan.samples, end) -
                                                    numerics::sobol_block_first_row(plan.samples, first));
  numerics::parallel_for(
      count, workers,
      [&](std::size_t b) { blocks[b] = numerics::sobol_block(plan, model, first + b, &reporter); }, reporter);
  return blocks;
}

std::uint64_t sobol_model_evaluations(const UncertaintyProblem& problem) {
  return problem.samples * (problem.inputs.size() + 2);
}

std::string sobol_failure(const UncertaintyProblem& problem, const numerics::SobolResult& result) {
  if (result.rows > 0) return "";
  return fmt::format("all {} rows failed: no row has an a_cr at all of its {} points", problem.samples,
                     problem.inputs.size() + 2);
}

}  // namespace liftdyn
