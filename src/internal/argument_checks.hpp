#pragma once
// Internal: argument checks shared by the library's sources. Each throws std::invalid_argument whose
// message names the argument and the bad value in the user's words, without the function that checks
// it (the command line shows these messages as they are), e.g. "L must be finite and > 0, got -1".

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace liftdyn::detail {

inline void require_positive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(fmt::format("{} must be finite and > 0, got {}", name, value));
}

inline void require_non_negative(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0))
    throw std::invalid_argument(fmt::format("{} must be finite and >= 0, got {}", name, value));
}

}  // namespace liftdyn::detail
