#pragma once
// Private to src/shiplift/: the start of every integration of an LtiProblem, shared by the three integrators
// (RK45, CVODE, the exact propagator), so that each of them only steps.

#include <optional>

#include "liftdyn/shiplift/lti_problem.hpp"

namespace liftdyn::detail {

/// Validates `problem` (errors name `caller`) and settles the runs that end at t = 0: a non-finite
/// initial state (kNonFiniteState), the observer declining the t = 0 sample or the stop threshold
/// reached by x0 (kStopped), t_end = 0 (kSuccess). Returns the finished result for those, nothing when
/// the integrator has to step; the t = 0 sample has then been delivered to the observer when
/// `output_step` > 0.
std::optional<LtiResult> start_lti_run(const LtiProblem& problem, const LtiObserver& observer,
                                       const char* caller);

}  // namespace liftdyn::detail
