#include "liftdyn/shiplift/exact_propagator.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "shiplift/lti_run_start.hpp"

namespace liftdyn {

void ExactPropagatorOptions::validate() const { detail::require_positive("step", step); }

LtiResult propagate_exact(const LtiProblem& problem, const ExactPropagatorOptions& options,
                          const LtiObserver& observer) {
  options.validate();
  if (auto finished = detail::start_lti_run(problem, observer, "propagate_exact")) return *finished;
  LtiResult result{{}, problem.x0};
  numerics::IntegrationSummary& summary = result.summary;
  StateVector& x = result.x_final;
  const bool grid = problem.output_step > 0.0 && observer;
  const double h = problem.output_step > 0.0 ? problem.output_step : options.step;

  const StateMatrix phi = (problem.A * h).exp();
  if (!phi.allFinite())
    return result.finish(numerics::IntegrationStatus::kOverflow, 0.0,
                         fmt::format("exp(A h) overflows the range of double for h = {} s", h));
  const long full_steps = numerics::time_grid_size(problem.t_end, h) - 1;
  StateVector next;
  double t = 0.0;
  for (long k = 1; k <= full_steps + 1; ++k) {
    const bool remainder = k > full_steps;
    const double t_prev = t;
    if (remainder) {
      const double rest = problem.t_end - t;
      if (rest <= numerics::kTimeGridSlack * h) break;  // t_end is the last grid point
      next.noalias() = (problem.A * rest).exp() * x;
      t = problem.t_end;
    } else {
      next.noalias() = phi * x;
      t = numerics::time_grid_point(k, problem.t_end, h);
    }
    ++summary.steps;
    if (!next.allFinite())
      return result.finish(numerics::IntegrationStatus::kOverflow, t_prev,
                           fmt::format("the state overflows the range of double after t = {} s", t_prev));
    x = next;
    if (grid && !remainder && !observer(t, x))
      return result.finish(numerics::IntegrationStatus::kStopped, t,
                           fmt::format("stopped by the observer at t = {} s", t));
    if (problem.stop_reached(x))
      return result.finish(numerics::IntegrationStatus::kStopped, t,
                           fmt::format("stop threshold {:g} reached at t = {} s after {} steps",
                                       problem.stop_threshold, t, summary.steps));
  }
  return result.finish(
      numerics::IntegrationStatus::kSuccess, problem.t_end,
      fmt::format("reached t = {} s in {} steps of exp(A h), h = {} s", problem.t_end, summary.steps, h));
}

}  // namespace liftdyn
