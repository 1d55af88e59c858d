#pragma once
/// \file constants.hpp
/// Physical and mathematical constants shared by every layer of liftdyn, named once.

namespace liftdyn {

/// pi to double precision.
inline constexpr double kPi = 3.14159265358979323846;

/// Standard gravity g [m/s^2] (ISO 80000-3; CGPM 1901), used by both papers' models.
inline constexpr double kStandardGravity = 9.80665;

/// One degree in radians [rad/deg].
inline constexpr double kRadiansPerDegree = kPi / 180.0;

}  // namespace liftdyn
