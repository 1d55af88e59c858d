#pragma once
// Internal: argument checks shared by the library's sources. Each throws std::invalid_argument whose
// message starts with the calling function and names the bad value, e.g.
// "Pendulum: L must be finite and > 0, got -1".

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace liftdyn::detail {

inline void require_positive(const char* where, const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(fmt::format("{}: {} must be finite and > 0, got {}", where, name, value));
}

inline void require_non_negative(const char* where, const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0))
    throw std::invalid_argument(fmt::format("{}: {} must be finite and >= 0, got {}", where, name, value));
}

}  // namespace liftdyn::detail
