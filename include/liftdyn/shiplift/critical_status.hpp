#pragma once
/// \file critical_status.hpp
/// The outcome of every search for a critical distance of the lifting points: the matrix methods
/// (critical_distance.hpp), the closed form of the static criterion (static_criterion.hpp) and the
/// time-domain bisection. Its own header so that the closed form, which critical_distance.cpp calls,
/// does not include its caller.

#include "liftdyn/enum_names.hpp"

namespace liftdyn {

enum class CriticalStatus {
  kFound,              ///< a_cr located; the model is stable (or marginal, undamped) on (a_cr, a_max].
  kNoCrossing,         ///< Stable on the whole probed range [a_min, a_max]: no critical distance.
  kUnstableAtMaximum,  ///< Not stable even at a = a_max: no critical distance in (0, a_max].
  kFailed,             ///< The root finder did not converge or met a non-finite value.
};

/// Names of CriticalStatus (enum_names.hpp).
template <>
struct EnumNames<CriticalStatus> {
  static constexpr const char* kWhat = "critical-distance status";
  static constexpr std::array kEntries{std::pair{CriticalStatus::kFound, "found"},
                                       std::pair{CriticalStatus::kNoCrossing, "no-crossing"},
                                       std::pair{CriticalStatus::kUnstableAtMaximum, "unstable-at-maximum"},
                                       std::pair{CriticalStatus::kFailed, "failed"}};
};

}  // namespace liftdyn
