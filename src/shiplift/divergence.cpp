#include "liftdyn/shiplift/divergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "internal/argument_checks.hpp"

namespace liftdyn {

void DivergenceRule::validate() const {
  detail::require_positive("t_end", t_end);
  if (!std::isfinite(growth_factor) || !(growth_factor > 1.0))
    throw std::invalid_argument(fmt::format("growth_factor must be > 1, got {}", growth_factor));
  detail::require_positive("sample_step", sample_step);
  if (!weights.allFinite() || !(weights.array() >= 0.0).all())
    throw std::invalid_argument("weights must be finite and >= 0");
}

DivergenceRun classify_run(const StateMatrix& A, const StateVector& x0, const DivergenceRule& rule,
                           const IntegratorOptions& integrator) {
  rule.validate();
  LtiProblem problem{A, x0, rule.t_end, rule.sample_step};
  const double norm0 = problem.stop_on_growth(rule.weights, rule.growth_factor, "the weighted norm ||x0||_w");

  // Largest norm on the first and on the last fifth of the run.
  const double early_end = 0.2 * rule.t_end;
  const double late_begin = 0.8 * rule.t_end;
  double early_max = 0.0;
  double late_max = 0.0;
  DivergenceRun run;
  run.integration = integrate_lti(problem, integrator, [&](double t, const StateVector& x) {
    const double norm = problem.stop_norm(x);
    if (t <= early_end) early_max = std::max(early_max, norm);
    if (t >= late_begin) late_max = std::max(late_max, norm);
    run.max_growth = std::max(run.max_growth, norm / norm0);
    return true;
  });
  const numerics::IntegrationSummary& summary = run.integration.summary;
  const double final_growth = problem.stop_norm(run.integration.x_final) / norm0;
  run.max_growth = std::max(run.max_growth, final_growth);
  if (summary.failed()) {
    run.verdict = RunVerdict::kFailed;
  } else if (summary.status == numerics::IntegrationStatus::kStopped) {
    run.verdict = RunVerdict::kDiverging;
  } else {
    run.verdict = late_max < 0.5 * early_max ? RunVerdict::kConverging : RunVerdict::kBounded;
  }
  return run;
}

void DivergenceBisectionOptions::validate() const {
  if (!std::isfinite(tolerance) || !(tolerance > 0.0))
    throw std::invalid_argument(
        fmt::format("time-domain bisection: tolerance must be finite and > 0, got {}", tolerance));
  if (!(a_min > 0.0) || !(a_max > a_min) || !std::isfinite(a_max))
    throw std::invalid_argument(
        fmt::format("time-domain bisection: need 0 < a_min < a_max < inf, got [{}, {}]", a_min, a_max));
  if (!(max_runs > 0))
    throw std::invalid_argument(fmt::format("time-domain bisection: max_runs must be > 0, got {}", max_runs));
  rule.validate();
  integrator.validate();
}

DivergenceBisection bisect_divergence(const std::function<StateMatrix(double a)>& state_matrix_at,
                                      const StateVector& x0, double a_start,
                                      const DivergenceBisectionOptions& options) {
  options.validate();
  if (!std::isfinite(a_start) || !(a_start >= options.a_min && a_start <= options.a_max))
    throw std::invalid_argument(
        fmt::format("time-domain bisection: the start a = {} m must lie in [a_min, a_max] = [{}, {}] m",
                    a_start, options.a_min, options.a_max));

  DivergenceBisection result;
  double a_diverging = 0.0;
  double a_stable = std::numeric_limits<double>::infinity();
  std::string failure;
  // Runs at a; returns diverging / not, or leaves `failure` set.
  auto diverges = [&](double a) {
    const DivergenceRun run = classify_run(state_matrix_at(a), x0, options.rule, options.integrator);
    ++result.runs;
    result.rhs_evaluations += run.integration.summary.rhs_evaluations;
    if (run.verdict == RunVerdict::kFailed)
      failure = fmt::format("run at a = {} m failed: {}", a, run.integration.summary.message);
    const bool diverging = run.verdict == RunVerdict::kDiverging;
    if (failure.empty() && diverging) a_diverging = std::max(a_diverging, a);
    if (failure.empty() && !diverging) a_stable = std::min(a_stable, a);
    if (options.progress) options.progress(result.runs, a_diverging, a_stable);
    return diverging;
  };
  auto fail = [&](BisectionStatus status, std::string message) {
    result.status = status;
    result.a_diverging = a_diverging;
    result.a_cr = std::isfinite(a_stable) ? a_stable : 0.0;
    result.message = std::move(message);
    return result;
  };

  // Bracket: a diverging run below a stable one.
  double a = a_start;
  if (diverges(a)) {
    while (failure.empty() && a < options.a_max && diverges(a = std::min(2.0 * a, options.a_max))) {
    }
  } else {
    while (failure.empty() && a > options.a_min && !diverges(a = std::max(0.5 * a, options.a_min))) {
    }
  }
  if (!failure.empty()) return fail(BisectionStatus::kFailed, failure);
  if (!std::isfinite(a_stable))
    return fail(BisectionStatus::kDivergingAtMaximum,
                fmt::format("runs diverge up to a_max = {} m", options.a_max));
  if (a_diverging == 0.0)
    return fail(BisectionStatus::kNoDivergence,
                fmt::format("no run diverges down to a_min = {} m", options.a_min));

  // The narrowest bracket double resolves at a_stable: 4 ulp (a_stable only shrinks from here on).
  const double resolution =
      4.0 * (std::nextafter(a_stable, std::numeric_limits<double>::infinity()) - a_stable);
  result.tolerance = std::max(options.tolerance, resolution);
  const std::string clamped =
      result.tolerance > options.tolerance
          ? fmt::format("; tolerance {:g} m is below what double resolves at a = {:g} m, clamped to {:g} m",
                        options.tolerance, a_stable, result.tolerance)
          : std::string();
  while (a_stable - a_diverging > result.tolerance) {
    if (result.runs >= options.max_runs)
      return fail(BisectionStatus::kMaxRuns,
                  fmt::format("{} runs made, bracket [{}, {}] m still wider than {:g} m{}", result.runs,
                              a_diverging, a_stable, result.tolerance, clamped));
    diverges(0.5 * (a_diverging + a_stable));
    if (!failure.empty()) return fail(BisectionStatus::kFailed, failure);
  }
  result.status = BisectionStatus::kFound;
  result.a_cr = a_stable;
  result.a_diverging = a_diverging;
  result.message = fmt::format(
      "a_cr = {:.4f} m: diverging at {:.4f} m, not at {:.4f} m ({} runs of {} s, {}){}", a_stable,
      a_diverging, a_stable, result.runs, options.rule.t_end, enum_name(options.integrator.kind), clamped);
  return result;
}

}  // namespace liftdyn
