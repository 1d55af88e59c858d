#include "liftdyn/shiplift/global_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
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
  plan.resolution = numerics::RootSearchOptions{}.relative_tolerance * std::max(1.0, problem.reference_a_cr);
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

std::vector<SobolIndexRow> sobol_index_rows(const UncertaintyProblem& problem,
                                            const numerics::SobolResult& result) {
  numerics::SobolIndex none;
  none.estimate = std::numeric_limits<double>::quiet_NaN();
  none.status = result.message;
  std::vector<SobolIndexRow> rows;
  for (std::size_t i = 0; i < problem.inputs.size(); ++i) {
    const std::string name = model_input_name(problem.inputs[i].input);
    rows.push_back(result.ok() ? SobolIndexRow{name, result.first[i], result.total[i]}
                               : SobolIndexRow{name, none, none});
  }
  return rows;
}

template <>
const FieldTable<numerics::SobolResult>& field_table<numerics::SobolResult>() {
  using R = const numerics::SobolResult&;
  static const FieldTable<numerics::SobolResult> table = {
      {"rows", "", [](R r) -> FieldValue { return static_cast<std::int64_t>(r.rows); }},
      {"excluded_rows", "", [](R r) -> FieldValue { return static_cast<std::int64_t>(r.excluded); }},
      {"mean", "m", [](R r) { return r.ok() ? field_number(r.mean) : FieldValue(); }},
      {"variance", "m^2", [](R r) { return r.ok() ? field_number(r.variance) : FieldValue(); }},
      {"status", "", [](R r) -> FieldValue { return r.message; }},
  };
  return table;
}

template <>
const FieldTable<SobolIndexRow>& field_table<SobolIndexRow>() {
  using R = const SobolIndexRow&;
  static const FieldTable<SobolIndexRow> table = {
      {"parameter", "", [](R r) -> FieldValue { return r.parameter; }},
      {"S1", "-", [](R r) { return field_number(r.first.estimate); }},
      {"S1_ci95_lower", "-", [](R r) { return field_number(r.first.lower); }},
      {"S1_ci95_upper", "-", [](R r) { return field_number(r.first.upper); }},
      {"S1_status", "", [](R r) -> FieldValue { return r.first.status; }},
      {"ST", "-", [](R r) { return field_number(r.total.estimate); }},
      {"ST_ci95_lower", "-", [](R r) { return field_number(r.total.lower); }},
      {"ST_ci95_upper", "-", [](R r) { return field_number(r.total.upper); }},
      {"ST_status", "", [](R r) -> FieldValue { return r.total.status; }},
  };
  return table;
}

}  // namespace liftdyn
