#include "liftdyn/lti_problem.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace liftdyn {

void LtiProblem::validate(const char* caller) const {
  if (!A.allFinite())
    throw std::invalid_argument(fmt::format("{}: the state matrix A has non-finite entries", caller));
  if (!std::isfinite(t_end) || t_end < 0.0)
    throw std::invalid_argument(fmt::format("{}: t_end must be finite and >= 0, got {}", caller, t_end));
  if (!std::isfinite(output_step) || output_step < 0.0)
    throw std::invalid_argument(
        fmt::format("{}: output_step must be finite and >= 0, got {}", caller, output_step));
  if (!(stop_weights.array() >= 0.0).all() || !stop_weights.allFinite())
    throw std::invalid_argument(fmt::format("{}: stop_weights must be finite and >= 0", caller));
  if (!(stop_threshold > 0.0))
    throw std::invalid_argument(
        fmt::format("{}: stop_threshold must be > 0, got {}", caller, stop_threshold));
}

}  // namespace liftdyn
