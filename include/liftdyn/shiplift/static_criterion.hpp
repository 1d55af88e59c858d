#pragma once
/// \file static_criterion.hpp
/// The static criterion det S(a) = 0 in closed form. S(a) (model.hpp) enters det S only through the
/// pitch row and column, linearly in a off the diagonal and as a^2 on it, so det S is an even quadratic
/// c0 + c2 a^2. Eliminating the sloshing row (row theta = row alpha + (J3 + 2 Js) w e_theta, Eq. 5),
/// the counterweights (Schur complement of their t2 K block: both model variants reduce to the same
/// chamber-and-hoist block) and splitting the hoists into their symmetric and antisymmetric rotation,
/// with w = 10 g h / L^2 and F = (t2 K)^2 (J3 + 2 Js) w 2 K t1 C:
///
///   c2 = F K (2 + t1) C / 2,   c0 = -F Cs [K R^2 + (2 + t1) C],
///   a_cr^2 = -c0 / c2 = (2 Cs / K) [1 + K R^2 / ((2 + t1) C)] = a''^2 [1 + K R^2 / ((2 + t1) C)].
///
/// So the model's a_cr depends on Cs, K, R, C and t1 only (not on t2, the inertias, L or h, which only
/// scale det S). tests/shiplift/static_criterion_test.cpp checks c0 + c2 a^2 against the determinant
/// of the assembled S for both variants and a_cr against the bracketing search.

#include <cmath>

#include "liftdyn/shiplift/critical_status.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// det S(a) = c0 + c2 a^2 [units of det S].
template <class T>
struct StiffnessDeterminant {
  T c0, c2;
};

/// The coefficients of det S(a) in closed form (any scalar type: double, Dual, long double).
template <class T>
StiffnessDeterminant<T> stiffness_determinant_coefficients(const ModelInputs<T>& x) {
  const T w = 10.0 * kStandardGravity * x.h / (x.L * x.L);
  const T shafts = (2.0 + x.t1) * x.C;
  const T F = (x.t2 * x.K) * (x.t2 * x.K) * (x.J3 + 2.0 * x.Js) * w * 2.0 * x.K * x.t1 * x.C;
  return {-1.0 * F * x.Cs * (x.K * x.R * x.R + shafts), 0.5 * F * x.K * shafts};
}

/// a_cr^2 = (2 Cs / K) [1 + K R^2 / ((2 + t1) C)] [m^2], the root of det S = 0 where t1 > 0, t2 > 0,
/// evaluated as 2 Cs / K + 2 Cs R^2 / ((2 + t1) C), which has no product K R^2 to overflow.
template <class T>
T static_critical_distance_squared(const ModelInputs<T>& x) {
  return 2.0 * x.Cs / x.K + 2.0 * x.Cs * x.R * x.R / ((2.0 + x.t1) * x.C);
}

/// The outcome of the closed form without a message (for sampling loops).
struct StaticCriticalDistance {
  CriticalStatus status = CriticalStatus::kFailed;
  double a_cr = 0.0;  ///< [m] when status == kFound.
};

/// The largest root of det S on [a_min, a_max] from the closed form, with the statuses of
/// a_cr_static(): kFailed when t1 = 0 or t2 = 0 (det S = 0 for every a) or when a_cr^2 is beyond the
/// range of double. Inputs must be valid.
inline StaticCriticalDistance static_critical_distance(const ModelInputs<double>& x, double a_min = 1e-3,
                                                       double a_max = 1000.0) {
  if (!(x.t1 > 0.0 && x.t2 > 0.0)) return {CriticalStatus::kFailed, 0.0};
  const double a2 = static_critical_distance_squared(x);
  if (!std::isfinite(a2)) return {CriticalStatus::kFailed, 0.0};
  if (!(a2 < a_max * a_max)) return {CriticalStatus::kUnstableAtMaximum, 0.0};
  if (a2 < a_min * a_min) return {CriticalStatus::kNoCrossing, 0.0};
  return {CriticalStatus::kFound, std::sqrt(a2)};
}

}  // namespace liftdyn
