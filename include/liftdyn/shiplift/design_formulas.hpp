#pragma once
/// \file design_formulas.hpp
/// The closed-form design formulas of paper 1 exactly as printed: Eqs. (18), (19), (23), (24),
/// (25), (26), (29), (30), (31), (32) and the safety factor n = a0 / a. Each returns an empty
/// optional where the printed formula has no real value (negative radicand, zero denominator).
/// They are the paper's formulas, not the engine's criterion: see critical_distance.hpp.

#include <array>
#include <optional>

#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {

/// The auxiliary quantities A1, A2 (Eqs. 19.1-19.2) and B1, B2, B3 (Eqs. 19.3-19.5).
struct Eq19Terms {
  double A1 = 0.0;  ///< [(J3 + 2Js) 10gh/L^2 + Cs] [K R^2 (1 + t2) + (1 + t1) C]
  double A2 = 0.0;  ///< (Cs - Js 10gh/L^2) [K R^2 (1 + t2) + (1 + t1) C]
  double B1 = 0.0;  ///< (1 + t1) C - t2 K R^2
  double B2 =
      0.0;  ///< K^2 R^2 (t2^2 - 1) - t2 K C (1 + t1) - (1 + t2) t2^2 K^3 R^4 / [K R^2 (1 + t2) + (1 + t1) C]
  double B3 = 0.0;  ///< t2^2 K^2 R^4 (3 Js + J3) 10gh/L^2
};
Eq19Terms eq19_terms(const LiftParameters& p);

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
