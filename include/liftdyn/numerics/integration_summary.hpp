#pragma once
/// \file integration_summary.hpp
/// Outcome of one initial-value integration, shared by every integrator of liftdyn (RK45, CVODE, the
/// exact propagator). Numerical outcomes are values of IntegrationStatus, never exceptions.

#include <string>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// How an integration ended.
enum class IntegrationStatus {
  kSuccess,            ///< Reached the requested end time.
  kStopped,            ///< Stopped early because the observer (or a root/event) asked for it.
  kStepSizeUnderflow,  ///< The step-size controller asked for a step below the minimum step.
  kMaxSteps,           ///< The maximum number of attempted steps was reached before the end time.
  kNonFiniteState,     ///< The state or its derivative became NaN or infinite.
  kSolverFailure,      ///< A solver library reported an error flag (the message names it).
  /// The state, finite until then, grew beyond the range of double (a diverging response run for too
  /// long); t_final and the final state are the last finite ones.
  kOverflow,
};

/// Counters and outcome of one integration run.
struct IntegrationSummary {
  IntegrationStatus status = IntegrationStatus::kSuccess;
  long steps = 0;            ///< Accepted steps.
  long rejected_steps = 0;   ///< Steps rejected by the error test (and retried with a smaller step).
  long rhs_evaluations = 0;  ///< Evaluations of the right-hand side f(t, x).
  /// Set-ups (factorizations) of the linear solver of a Newton iteration; 0 for the explicit
  /// integrators and CVODE's fixed-point iteration, which solve no linear system.
  long linear_solver_setups = 0;
  double t_final = 0.0;  ///< Time reached [time units of the problem, s for the lift].
  std::string message;   ///< One line saying what happened, e.g. "reached t = 500 in 812 steps ...".

  /// True for the outcomes that mean the integrator could not go on (underflow, max steps, non-finite
  /// state, solver failure, overflow); false for kSuccess and kStopped.
  bool failed() const {
    return status != IntegrationStatus::kSuccess && status != IntegrationStatus::kStopped;
  }
};

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::IntegrationStatus (enum_names.hpp).
template <>
struct EnumNames<numerics::IntegrationStatus> {
  static constexpr const char* kWhat = "integration status";
  static constexpr std::array kEntries{
      std::pair{numerics::IntegrationStatus::kSuccess, "success"},
      std::pair{numerics::IntegrationStatus::kStopped, "stopped"},
      std::pair{numerics::IntegrationStatus::kStepSizeUnderflow, "step-size-underflow"},
      std::pair{numerics::IntegrationStatus::kMaxSteps, "max-steps"},
      std::pair{numerics::IntegrationStatus::kNonFiniteState, "non-finite-state"},
      std::pair{numerics::IntegrationStatus::kSolverFailure, "solver-failure"},
      std::pair{numerics::IntegrationStatus::kOverflow, "overflow"}};
};

}  // namespace liftdyn
