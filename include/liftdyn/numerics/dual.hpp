#pragma once
/// \file dual.hpp
/// Forward-mode automatic differentiation: a dual number v + sum_k d_k eps_k carrying the value and N
/// first partial derivatives exactly (to rounding). Templated code written for `double` (the model
/// assembly, shiplift/model.hpp) runs unchanged on Dual<N> and returns the Jacobian beside the value.

#include <array>
#include <cmath>
#include <complex>

namespace liftdyn::numerics {

template <int N>
struct Dual {
  double v = 0.0;             ///< Value.
  std::array<double, N> d{};  ///< Partial derivatives d v / d x_k, k = 0..N-1.

  Dual() = default;
  /// A constant (every partial derivative zero); implicit so literals mix with duals.
  Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor)
  /// The independent variable x_k = value (d x_k / d x_k = 1).
  static Dual variable(double value, int k) {
    Dual x(value);
    x.d[static_cast<std::size_t>(k)] = 1.0;
    return x;
  }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int k = 0; k < N; ++k) d[k] += o.d[k];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int k = 0; k < N; ++k) d[k] -= o.d[k];
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    for (int k = 0; k < N; ++k) d[k] = d[k] * o.v + v * o.d[k];
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    v *= inv;
    for (int k = 0; k < N; ++k) d[k] = (d[k] - v * o.d[k]) * inv;
    return *this;
  }
};

template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator+(double a, Dual<N> b) {
  return b + a;
}
template <int N>
Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a) {
  a.v = -a.v;
  for (double& x : a.d) x = -x;
  return a;
}
template <int N>
Dual<N> operator-(double a, const Dual<N>& b) {
  return -b + a;
}
template <int N>
Dual<N> operator*(Dual<N> a, double b) {
  a.v *= b;
  for (double& x : a.d) x *= b;
  return a;
}
template <int N>
Dual<N> operator*(double a, Dual<N> b) {
  return b * a;
}
template <int N>
Dual<N> operator/(Dual<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual<N> operator/(double a, const Dual<N>& b) {
  return Dual<N>(a) / b;
}

/// sqrt with d sqrt(x) = dx / (2 sqrt(x)); x must be > 0 for a finite derivative.
template <int N>
Dual<N> sqrt(Dual<N> x) {
  const double s = std::sqrt(x.v);
  const double scale = 0.5 / s;
  x.v = s;
  for (double& y : x.d) y *= scale;
  return x;
}

/// The value part, for pivoting and comparisons (the derivative part never decides a branch).
template <int N>
double value_of(const Dual<N>& x) {
  return x.v;
}
inline double value_of(double x) { return x; }
inline long double value_of(long double x) { return x; }
/// The real part: a complex-step evaluation pivots on it, so the imaginary part stays analytic.
inline double value_of(const std::complex<double>& x) { return x.real(); }

/// True when every part is exactly 0: the value and, of a Dual, every derivative (of a complex number
/// both parts). A value of 0 with a non-zero derivative is not zero.
template <int N>
bool is_zero(const Dual<N>& x) {
  if (x.v != 0.0) return false;
  for (double y : x.d) {
    if (y != 0.0) return false;
  }
  return true;
}
inline bool is_zero(double x) { return x == 0.0; }
inline bool is_zero(long double x) { return x == 0.0L; }
inline bool is_zero(const std::complex<double>& x) { return x == 0.0; }

}  // namespace liftdyn::numerics
