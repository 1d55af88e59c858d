#include "liftdyn/shiplift/integrator.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace liftdyn {

const char* integrator_kind_name(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kRk45:
      return "rk45";
    case IntegratorKind::kCvode:
      return "cvode";
    case IntegratorKind::kExact:
      return "exact";
  }
  return "unknown";
}

IntegratorKind parse_integrator_kind(const std::string& text) {
  if (text == "rk45") return IntegratorKind::kRk45;
  if (text == "cvode") return IntegratorKind::kCvode;
  if (text == "exact") return IntegratorKind::kExact;
  throw std::invalid_argument(
      fmt::format("parse_integrator_kind: expected rk45, cvode or exact, got '{}'", text));
}

LtiResult rk45_integrate_lti(const LtiProblem& problem, const numerics::Rk45Options& options,
                             const LtiObserver& observer) {
  problem.validate("rk45_integrate_lti");
  LtiResult result;
  StateVector& x = result.x_final;
  x = problem.x0;
  const bool grid = problem.output_step > 0.0 && observer;
  if (grid && !observer(0.0, x)) {
    result.summary.status = numerics::IntegrationStatus::kStopped;
    result.summary.message = "stopped by the observer at t = 0";
    return result;
  }
  if (x.allFinite() && problem.stop_norm(x) >= problem.stop_threshold) {
    result.summary.status = numerics::IntegrationStatus::kStopped;
    result.summary.message = "stop threshold reached at t = 0";
    return result;
  }
  const StateMatrix& A = problem.A;
  auto rhs = [&A](double, const StateVector& state, StateVector& dxdt) { dxdt.noalias() = A * state; };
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
    threshold_reached = problem.stop_norm(step.x_end()) >= problem.stop_threshold;
    return !threshold_reached;
  };
  result.summary = numerics::rk45_integrate(rhs, 0.0, problem.t_end, x, options, on_step);
  if (threshold_reached) {
    result.summary.message =
        fmt::format("stop threshold {:g} reached at t = {} s after {} steps", problem.stop_threshold,
                    result.summary.t_final, result.summary.steps);
  } else if (observer_stopped) {
    result.summary.message = fmt::format("stopped by the observer at t = {} s", result.summary.t_final);
  }
  return result;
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
  throw std::invalid_argument("integrate_lti: unknown integrator kind");
}

}  // namespace liftdyn
