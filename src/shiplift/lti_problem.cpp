#include "liftdyn/shiplift/lti_problem.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "internal/argument_checks.hpp"
#include "shiplift/lti_run_start.hpp"

namespace liftdyn {

void LtiProblem::validate(const char* caller) const {
  if (!A.allFinite())
    throw std::invalid_argument(fmt::format("{}: the state matrix A has non-finite entries", caller));
  detail::require_non_negative("t_end", t_end);
  detail::require_non_negative("output_step", output_step);
  if (!(stop_weights.array() >= 0.0).all() || !stop_weights.allFinite())
    throw std::invalid_argument(fmt::format("{}: stop_weights must be finite and >= 0", caller));
  if (!(stop_threshold > 0.0))
    throw std::invalid_argument(
        fmt::format("{}: stop_threshold must be > 0, got {}", caller, stop_threshold));
}

double LtiProblem::stop_on_growth(const StateVector& weights, double growth_factor, const char* watched) {
  stop_weights = weights;
  const double norm0 = stop_norm(x0);
  if (!std::isfinite(norm0) || !(norm0 > 0.0))
    throw std::invalid_argument(fmt::format(
        "the growth rule watches {}, which must be finite and > 0 at t = 0, got {}", watched, norm0));
  stop_threshold = growth_factor * norm0;
  return norm0;
}

namespace detail {

std::optional<LtiResult> start_lti_run(const LtiProblem& problem, const LtiObserver& observer,
                                       const char* caller) {
  problem.validate(caller);
  LtiResult result{{}, problem.x0};
  auto finished = [&](numerics::IntegrationStatus status, const char* message) {
    return std::optional<LtiResult>(result.finish(status, 0.0, message));
  };
  if (!problem.x0.allFinite())
    return finished(numerics::IntegrationStatus::kNonFiniteState, "non-finite initial state at t = 0");
  if (problem.output_step > 0.0 && observer && !observer(0.0, problem.x0))
    return finished(numerics::IntegrationStatus::kStopped, "stopped by the observer at t = 0");
  if (problem.stop_reached(problem.x0))
    return finished(numerics::IntegrationStatus::kStopped, "stop threshold reached at t = 0");
  if (problem.t_end == 0.0)
    return finished(numerics::IntegrationStatus::kSuccess, "nothing to do: t_end = 0");
  return std::nullopt;
}

}  // namespace detail
}  // namespace liftdyn
