#include "liftdyn/shiplift/lti_problem.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "internal/argument_checks.hpp"

namespace liftdyn {

void LtiProblem::validate(const char* caller) const {
  if (!A.allFinite())
    throw std::invalid_argument(fmt::format("{}: the state matrix A has non-finite entries", caller));
  detail::require_non_negative(caller, "t_end", t_end);
  detail::require_non_negative(caller, "output_step", output_step);
  if (!(stop_weights.array() >= 0.0).all() || !stop_weights.allFinite())
    throw std::invalid_argument(fmt::format("{}: stop_weights must be finite and >= 0", caller));
  if (!(stop_threshold > 0.0))
    throw std::invalid_argument(
        fmt::format("{}: stop_threshold must be > 0, got {}", caller, stop_threshold));
}

}  // namespace liftdyn
