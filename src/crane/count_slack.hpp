#pragma once
// Private to src/crane/: the slack of a whole count taken from a quotient of times.

namespace liftdyn::detail {

/// Relative slack of a count of whole periods or samples taken from a quotient of times (V / (u_max
/// T_n), T / dt): the quotient, or the end it is compared with, is scaled by (1 - kCountSlack) before
/// it is rounded up (std::ceil) or compared (i dt < T), so that a quotient that is a whole number up to
/// the rounding of the division (a few ulps, ~1e-16 relative) counts as that number, not the next, and
/// a T that is a multiple of dt is not sampled twice. 1e-12 is far above that rounding and far below
/// any difference a user means (a relative 1e-12 of a period or of a duration).
inline constexpr double kCountSlack = 1e-12;

}  // namespace liftdyn::detail
