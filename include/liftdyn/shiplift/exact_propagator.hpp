#pragma once
/// \file exact_propagator.hpp
/// Exact propagation of the linear time-invariant lift model, x(t + h) = exp(A h) x(t) (paper 1,
/// Eq. 14 is LTI). exp(A h) is computed once per run by Eigen's scaling-and-squaring Pade
/// approximant (unsupported/MatrixFunctions), so the only error is rounding.

#include "liftdyn/shiplift/lti_problem.hpp"

namespace liftdyn {

/// Options of propagate_exact.
struct ExactPropagatorOptions {
  /// Step h [s], > 0, used when the problem has no output grid (output_step = 0); with a grid the step
  /// is the grid step. The stop threshold is tested at the end of every step, so h is the time
  /// resolution of the early stop.
  double step = 0.1;

  /// Throws std::invalid_argument("step must be finite and > 0, got 0").
  void validate() const;
};

/// Propagates the problem with x_{k+1} = exp(A h) x_k (and one shorter last step to reach t_end).
/// Summary: steps = propagation steps, rhs_evaluations = 0, rejected_steps = 0. A non-finite x0 gives
/// kNonFiniteState; an exp(A h) or a state that leaves the range of double gives kOverflow (t_final and
/// x_final: the last finite state). Invalid problems or options throw std::invalid_argument.
LtiResult propagate_exact(const LtiProblem& problem, const ExactPropagatorOptions& options,
                          const LtiObserver& observer = {});

}  // namespace liftdyn
