#pragma once
/// \file bounded_real.hpp
/// A double with a rigorous bound on its rounding error (running error analysis): BoundedReal holds the
/// computed value v of an expression and e >= |x - v|, x the value of the same expression in exact
/// arithmetic on the same double operands. Templated code written for `double` (the model assembly,
/// shiplift/model.hpp) runs unchanged on it and returns every entry with its bound, which is what a
/// certificate about the exact expression needs (shiplift/energy_verdict.hpp).
///
/// Each operation bounds the rounding of IEEE double round-to-nearest, |fl(z) - z| <= u |fl(z)| + eta / 2
/// (u = 2^-53, eta = 2^-1074 the smallest subnormal: underflow of a product or quotient), and carries the
/// operands' errors to first and second order exactly:
///   a +- b: e = e_a + e_b + u |v|
///   a * b:  e = |v_a| e_b + |v_b| e_a + e_a e_b + u |v| + eta
///   a / b:  e = (e_a + |a / b| e_b) / (|v_b| - e_b) + u |v| + eta   (infinite unless |v_b| > e_b)
/// and the bound itself, computed in double with at most eight roundings of positive terms, is widened by
/// the factor 1 + 16 u and eta (bound_up()), so it stays an upper bound. An exact zero (a constant 0, or a
/// product with one) keeps e = 0: certainly_zero() is then a proof. Overflow gives a non-finite value or
/// bound, which the user must treat as no bound.

#include <cmath>
#include <limits>

namespace liftdyn::numerics {

struct BoundedReal {
  double v = 0.0;  ///< Computed value.
  double e = 0.0;  ///< Upper bound on |exact - v|.

  BoundedReal() = default;
  /// An exact constant (e = 0); implicit so literals mix with bounded numbers as with Dual<N>.
  BoundedReal(double value) : v(value) {}  // NOLINT(google-explicit-constructor)
  BoundedReal(double value, double error) : v(value), e(error) {}

  /// The exact value is certainly not 0 (|v| > e, both finite).
  bool certainly_nonzero() const { return std::isfinite(e) && std::abs(v) > e; }
  /// The exact value is certainly > 0 (v > e).
  bool certainly_positive() const { return std::isfinite(e) && v > e; }
  /// The exact value is certainly 0 (v = e = 0).
  bool certainly_zero() const { return v == 0.0 && e == 0.0; }
};

/// Unit roundoff and smallest subnormal of double.
inline constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;
inline constexpr double kSmallestSubnormal = std::numeric_limits<double>::denorm_min();

/// A bound computed in double from at most `roundings` roundings of non-negative terms (each a relative
/// error of at most u), widened by 1 + 2 roundings u and eta to stay an upper bound of its exact value
/// (0 stays 0).
inline double bound_up(double bound, int roundings = 8) {
  return bound == 0.0 ? 0.0 : bound * (1.0 + 2.0 * roundings * kUnitRoundoff) + kSmallestSubnormal;
}

inline BoundedReal operator+(const BoundedReal& a, const BoundedReal& b) {
  const double v = a.v + b.v;
  return {v, bound_up(a.e + b.e + kUnitRoundoff * std::abs(v))};
}
inline BoundedReal operator-(const BoundedReal& a, const BoundedReal& b) {
  const double v = a.v - b.v;
  return {v, bound_up(a.e + b.e + kUnitRoundoff * std::abs(v))};
}
inline BoundedReal operator*(const BoundedReal& a, const BoundedReal& b) {
  if (a.certainly_zero() || b.certainly_zero()) return {0.0, 0.0};
  const double v = a.v * b.v;
  return {v, bound_up(std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + kUnitRoundoff * std::abs(v) +
                      kSmallestSubnormal)};
}
inline BoundedReal operator/(const BoundedReal& a, const BoundedReal& b) {
  const double v = a.v / b.v;
  const double denominator = (std::abs(b.v) - b.e) * (1.0 - 4.0 * kUnitRoundoff);
  if (!(denominator > 0.0)) return {v, std::numeric_limits<double>::infinity()};
  // |a / b| <= |v| (1 + u) + eta / 2: the exact quotient of the computed operands.
  const double quotient = std::abs(v) * (1.0 + 2.0 * kUnitRoundoff) + kSmallestSubnormal;
  return {v,
          bound_up((a.e + quotient * b.e) / denominator + kUnitRoundoff * std::abs(v) + kSmallestSubnormal)};
}
inline BoundedReal& operator+=(BoundedReal& a, const BoundedReal& b) { return a = a + b; }
inline BoundedReal& operator-=(BoundedReal& a, const BoundedReal& b) { return a = a - b; }
inline BoundedReal& operator*=(BoundedReal& a, const BoundedReal& b) { return a = a * b; }
inline BoundedReal& operator/=(BoundedReal& a, const BoundedReal& b) { return a = a / b; }

}  // namespace liftdyn::numerics
