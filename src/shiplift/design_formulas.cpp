#include "liftdyn/shiplift/design_formulas.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "internal/argument_checks.hpp"
#include "liftdyn/constants.hpp"

namespace liftdyn {
namespace {

std::optional<double> real_sqrt(double radicand) {
  if (!std::isfinite(radicand) || radicand < 0.0) return std::nullopt;
  return std::sqrt(radicand);
}

}  // namespace

Eq19Terms eq19_terms(const LiftParameters& p) { return eq19_terms_of(model_inputs(p)); }

std::optional<double> a_cr_eq18(const LiftParameters& p) {
  const SquaredDistance<double> a2 = eq18_squared(model_inputs(p));
  if (a2.denominator == 0.0) return std::nullopt;
  return real_sqrt(a2.numerator / a2.denominator);
}

std::optional<double> a_prime_eq23(const LiftParameters& p) {
  const auto xi = xi_eq30(p);
  if (!xi) return std::nullopt;
  return *xi * a_dprime_eq29(p);
}

double a_dprime_eq29(const LiftParameters& p) { return std::sqrt(2.0 * p.Cs / p.K); }

std::optional<double> eta_eq24(const LiftParameters& p, double t2) {
  const double C = p.C, KR2 = p.K * p.R * p.R;
  const double numerator = C * (C * C - KR2 * KR2 * (t2 + 1.0)) + t2 * KR2 * KR2 * KR2;
  const double denominator = C * (C * C - KR2 * KR2 * (1.0 + t2) * (1.0 + t2));
  if (denominator == 0.0) return std::nullopt;
  return real_sqrt(numerator / denominator);
}

double deta_dt2_eq25(const LiftParameters& p, double t2) {
  const double C = p.C, K = p.K, R = p.R, KR2 = K * R * R;
  const double R4 = std::pow(R, 4), R6 = std::pow(R, 6), R8 = std::pow(R, 8);
  const double denominator = C * std::pow(C * C - K * K * R4 * (1.0 + t2) * (1.0 + t2), 2);
  const double first =
      std::pow(K, 4) * R8 * t2 * t2 * (KR2 - C) + 2.0 * C * K * K * R4 * t2 * (2.0 * C * C - K * K * R4);
  const double second = K * K * R4 * (C * C * C + C * C * R * R * K - C * K * K * R4 - K * K * K * R6);
  return (first + second) / denominator;
}

std::optional<std::array<double, 2>> t2_extrema_eq26_printed(const LiftParameters& p) {
  const double C = p.C, K = p.K, R = p.R, R4 = std::pow(R, 4), KR2 = K * R * R;
  const double P = 4.0 * C * C * C - 2.0 * C * K * K * R4;
  const double Q = 2.0 * K * K * R4 * (KR2 - C);
  const double W = C * C * C + K * C * C * R * R - C * K * K * R4 - K * K * K * std::pow(R, 6);
  const auto root = real_sqrt(P * P - 4.0 * K * R4 * (KR2 - C) * W);
  if (!root || Q == 0.0) return std::nullopt;
  const double value = P / Q + *root / Q;
  return std::array<double, 2>{value, -value};
}

namespace {

/// Numerator of d(eta^2)/dt2 as qa u^2 + qb u + qc, u = 1 + t2 (see deta_dt2_exact()).
std::array<double, 3> eta_derivative_quadratic(const LiftParameters& p) {
  const double k = p.K * p.R * p.R, C = p.C, k2 = k * k;
  return {k2 * k2 * (k - C), 2.0 * k2 * (C * C * C - k2 * k), k2 * C * C * (k - C)};
}

}  // namespace

std::optional<double> deta_dt2_exact(const LiftParameters& p, double t2) {
  const auto eta = eta_eq24(p, t2);
  if (!eta || *eta == 0.0) return std::nullopt;
  const auto [qa, qb, qc] = eta_derivative_quadratic(p);
  const double u = 1.0 + t2, k = p.K * p.R * p.R, C = p.C;
  const double d_eta_squared = (qa * u * u + qb * u + qc) / (C * std::pow(C * C - k * k * u * u, 2));
  return d_eta_squared / (2.0 * *eta);
}

std::optional<std::array<double, 2>> t2_extrema_of_eta(const LiftParameters& p) {
  const auto [qa, qb, qc] = eta_derivative_quadratic(p);
  if (qa == 0.0) return std::nullopt;
  const auto root = real_sqrt(qb * qb - 4.0 * qa * qc);
  if (!root) return std::nullopt;
  // Numerically stable pair (no cancellation between -qb and the root).
  const double q = -0.5 * (qb + std::copysign(*root, qb));
  const double u1 = q / qa;
  const double u2 = q != 0.0 ? qc / q : -u1;
  return std::array<double, 2>{std::min(u1, u2) - 1.0, std::max(u1, u2) - 1.0};
}

std::optional<double> xi_eq30(const LiftParameters& p) {
  const double ratio = p.K * p.R * p.R / ((1.0 + p.t1) * p.C);
  if (!(ratio < 1.0)) return std::nullopt;
  return std::sqrt(1.0 / (1.0 - ratio));
}

std::optional<double> dxi_dC_eq31(const LiftParameters& p) {
  const double KR2 = p.K * p.R * p.R, C = p.C, t1 = p.t1;
  const double ratio = KR2 / (C * (1.0 + t1));
  if (!(ratio < 1.0)) return std::nullopt;
  return -KR2 * std::pow(1.0 / (1.0 - ratio), 1.5) / (2.0 * C * C * (1.0 + t1));
}

double rope_stiffness_eq32(double E, double d, double N, double H) {
  for (const auto& [name, value] :
       {std::pair{"E", E}, std::pair{"d", d}, std::pair{"N", N}, std::pair{"H", H}}) {
    detail::require_positive(name, value);
  }
  return E * kPi * (0.5 * d) * (0.5 * d) * N / H;
}

double safety_factor(double a0, double a) { return a0 / a; }

}  // namespace liftdyn
