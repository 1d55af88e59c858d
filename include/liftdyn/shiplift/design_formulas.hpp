#pragma once
/// \file design_formulas.hpp
/// The closed-form design formulas of paper 1 exactly as printed: Eqs. (18), (19), (23), (24),
/// (25), (26), (29), (30), (31), (32) and the safety factor n = a0 / a. Each returns an empty
/// optional where the printed formula has no real value (negative radicand, zero denominator).
/// They are the paper's formulas, not the engine's criterion: see critical_distance.hpp.

#include <array>
#include <optional>

#include "liftdyn/constants.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"

namespace liftdyn {

/// The auxiliary quantities A1, A2 (Eqs. 19.1-19.2) and B1, B2, B3 (Eqs. 19.3-19.5), over any scalar.
template <class T>
struct BasicEq19Terms {
  T A1;  ///< [(J3 + 2Js) 10gh/L^2 + Cs] [K R^2 (1 + t2) + (1 + t1) C]
  T A2;  ///< (Cs - Js 10gh/L^2) [K R^2 (1 + t2) + (1 + t1) C]
  T B1;  ///< (1 + t1) C - t2 K R^2
  /// K^2 R^2 (t2^2 - 1) - t2 K C (1 + t1) - (1 + t2) t2^2 K^3 R^4 / [K R^2 (1 + t2) + (1 + t1) C]
  T B2;
  T B3;  ///< t2^2 K^2 R^4 (3 Js + J3) 10gh/L^2
};
using Eq19Terms = BasicEq19Terms<double>;

/// Eqs. (19.1)-(19.5) over any scalar (forward AD: shiplift/sensitivity.hpp).
template <class T>
BasicEq19Terms<T> eq19_terms_of(const ModelInputs<T>& x) {
  const T w = 10.0 * kStandardGravity * x.h / (x.L * x.L);
  const T R2 = x.R * x.R, R4 = R2 * R2;
  const T Q = x.K * R2 * (1.0 + x.t2) + (1.0 + x.t1) * x.C;
  return {((x.J3 + 2.0 * x.Js) * w + x.Cs) * Q, (x.Cs - x.Js * w) * Q, (1.0 + x.t1) * x.C - x.t2 * x.K * R2,
          x.K * x.K * R2 * (x.t2 * x.t2 - 1.0) - x.t2 * x.K * x.C * (1.0 + x.t1) -
              (1.0 + x.t2) * x.t2 * x.t2 * x.K * x.K * x.K * R4 / Q,
          x.t2 * x.t2 * x.K * x.K * R4 * (3.0 * x.Js * w + x.J3 * w)};
}
Eq19Terms eq19_terms(const LiftParameters& p);

/// A ratio numerator / denominator of a squared distance [m^2], over any scalar.
template <class T>
struct SquaredDistance {
  T numerator, denominator;
};

/// Eq. (18) squared as printed: a_cr^2 = 2 Cs [(A1 - A2) B1 + B3] / [K (1 + t2) ((A1 - A2) B1 + B3)
/// + (A1 - A2) B2].
template <class T>
SquaredDistance<T> eq18_squared(const ModelInputs<T>& x) {
  const BasicEq19Terms<T> t = eq19_terms_of(x);
  const T numerator_term = (t.A1 - t.A2) * t.B1 + t.B3;
  return {2.0 * x.Cs * numerator_term, x.K * (1.0 + x.t2) * numerator_term + (t.A1 - t.A2) * t.B2};
}

/// Eq. (23) squared: a'^2 = (2 Cs / K) / (1 - K R^2 / ((1 + t1) C)).
template <class T>
SquaredDistance<T> eq23_squared(const ModelInputs<T>& x) {
  return {2.0 * x.Cs / x.K, 1.0 - x.K * x.R * x.R / ((1.0 + x.t1) * x.C)};
}

/// Eq. (29) squared: a''^2 = 2 Cs / K.
template <class T>
SquaredDistance<T> eq29_squared(const ModelInputs<T>& x) {
  return {2.0 * x.Cs, x.K};
}

/// Critical distance of the lifting points a_cr [m], Eq. (18) as printed.
std::optional<double> a_cr_eq18(const LiftParameters& p);

/// a' [m], Eq. (23): Eq. (18) with t2 = 0, sqrt(1 / (1 - K R^2 / ((1 + t1) C))) sqrt(2 Cs / K).
std::optional<double> a_prime_eq23(const LiftParameters& p);

/// a'' [m], Eq. (29): the static balance of overturning and rope torques, sqrt(2 Cs / K).
double a_dprime_eq29(const LiftParameters& p);

/// eta = a / a' [-] as a function of t2, Eq. (24) (uses K, R, C and the given t2).
std::optional<double> eta_eq24(const LiftParameters& p, double t2);

/// d eta / d t2 [-], Eq. (25) as printed. It is not the derivative of Eq. (24): see deta_dt2_exact()
/// and docs/model.md.
double deta_dt2_eq25(const LiftParameters& p, double t2);

/// The derivative of Eq. (24), d eta / d t2 [-], derived exactly (k = K R^2, u = 1 + t2):
/// d(eta^2)/dt2 = [k^4 (k - C) u^2 + 2 k^2 (C^3 - k^3) u + k^2 C^2 (k - C)] / (C (C^2 - k^2 u^2)^2),
/// d eta / d t2 = d(eta^2)/dt2 / (2 eta). Empty where Eq. (24) has no real value.
std::optional<double> deta_dt2_exact(const LiftParameters& p, double t2);

/// The two extreme points t2' of eta, Eq. (26) as printed: +-[ P/Q + sqrt(P^2 - 4 K R^4 (K R^2 - C) W) / Q ]
/// with P = 4C^3 - 2 C K^2 R^4, Q = 2 K^2 R^4 (K R^2 - C), W = C^3 + K C^2 R^2 - C K^2 R^4 - K^3 R^6.
std::optional<std::array<double, 2>> t2_extrema_eq26_printed(const LiftParameters& p);

/// The two extreme points of eta in t2, the zeros of deta_dt2_exact() (a quadratic in u = 1 + t2),
/// ascending: what Eq. (26) intends. Empty where the discriminant is negative or k = C.
std::optional<std::array<double, 2>> t2_extrema_of_eta(const LiftParameters& p);

/// xi = a' / a'' [-], Eq. (30): sqrt(1 / (1 - K R^2 / ((1 + t1) C))).
std::optional<double> xi_eq30(const LiftParameters& p);

/// d xi / d C [rad / (N m)], Eq. (31).
std::optional<double> dxi_dC_eq31(const LiftParameters& p);

/// Chamber wire-rope stiffness K [N/m] from the rope data, Eq. (32): K = E pi (d/2)^2 N / H.
/// E [Pa], d [m], N [-], H [m], all > 0 (throws std::invalid_argument otherwise).
double rope_stiffness_eq32(double E, double d, double N, double H);

/// Safety factor n = a0 / a [-] (Sec. 3.3).
double safety_factor(double a0, double a);

}  // namespace liftdyn
