#include "liftdyn/shiplift/integrator.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "liftdyn/numerics/rk45.hpp"
#include "shiplift/lti_run_start.hpp"

namespace liftdyn {

LtiResult rk45_integrate_lti(const LtiProblem& problem, const numerics::Rk45Options& options,
                             const LtiObserver& observer) {
  if (auto finished = detail::start_lti_run(problem, observer, "rk45_integrate_lti")) return *finished;
  LtiResult result;
  StateVector& x = result.x_final;
  x = problem.x0;
  const bool grid = problem.output_step > 0.0 && observer;
  const StateMatrix& A = problem.A;
  auto rhs = [&A](double, const StateVector& state, StateVector& dxdt) { dxdt.noalias() = A * state; };
  const StateMatrix abs_a = problem.rounding_bound();
  auto rounding = [&abs_a](const StateVector& x_abs, StateVector& r) { r.noalias() = abs_a * x_abs; };
  const long points = grid ? numerics::time_grid_size(problem.t_end, problem.output_step) : 0;
  long next = 1;
  bool threshold_reached = false;
  bool observer_stopped = false;
  auto on_step = [&](const numerics::Rk45Step<kNumStates>& step) {
    for (; next < points; ++next) {
      const double t = numerics::time_grid_point(next, problem.t_end, problem.output_step);
      if (t > step.t_end()) break;
      if (!observer(t, t == step.t_end() ? step.x_end() : step.interpolate(t))) {
        observer_stopped = true;
        return false;
      }
    }
    threshold_reached = problem.stop_reached(step.x_end());
    return !threshold_reached;
  };
  result.summary = numerics::rk45_integrate(rhs, 0.0, problem.t_end, x, options, on_step, rounding);
  if (threshold_reached) {
    result.summary.message =
        fmt::format("stop threshold {:g} reached at t = {} s after {} steps", problem.stop_threshold,
                    result.summary.t_final, result.summary.steps);
  } else if (result.summary.status == numerics::IntegrationStatus::kNonFiniteState &&
             problem.x0.allFinite()) {
    // A finite A maps a finite state to a finite one unless the values leave the range of double.
    result.summary.status = numerics::IntegrationStatus::kOverflow;
    result.summary.message =
        fmt::format("the state overflows the range of double after t = {} s", result.summary.t_final);
  } else if (observer_stopped) {
    result.summary.message = fmt::format("stopped by the observer at t = {} s", result.summary.t_final);
  }
  return result;
}

void IntegratorOptions::validate() const {
  switch (kind) {
    case IntegratorKind::kRk45:
      return rk45.validate();
    case IntegratorKind::kCvode:
      return cvode.validate();
    case IntegratorKind::kExact:
      return exact.validate();
  }
  throw std::invalid_argument("unknown integrator kind");
}

LtiResult integrate_lti(const LtiProblem& problem, const IntegratorOptions& options,
                        const LtiObserver& observer) {
  switch (options.kind) {
    case IntegratorKind::kRk45:
      return rk45_integrate_lti(problem, options.rk45, observer);
    case IntegratorKind::kCvode:
      return cvode_integrate(problem, options.cvode, observer);
    case IntegratorKind::kExact:
      return propagate_exact(problem, options.exact, observer);
  }
  throw std::invalid_argument("unknown integrator kind");
}

}  // namespace liftdyn
