#pragma once
/// \file standard_limit_states.hpp
/// Limit states in standard normal space with known failure probabilities, for the FORM, SORM and
/// sampling tests.

#include <cmath>
#include <vector>

#include "liftdyn/numerics/form.hpp"

namespace liftdyn::testing {

/// g = beta - a . u / |a|: Pf = Phi(-beta) exactly, design point beta a / |a|.
inline numerics::StandardLimitState linear_limit_state(double beta, std::vector<double> a) {
  double norm = 0.0;
  for (double x : a) norm += x * x;
  norm = std::sqrt(norm);
  for (double& x : a) x /= norm;
  numerics::StandardLimitState g;
  g.dimension = static_cast<int>(a.size());
  g.value = [beta, a](const std::vector<double>& u) {
    double s = beta;
    for (std::size_t i = 0; i < a.size(); ++i) s -= a[i] * u[i];
    return s;
  };
  g.value_and_gradient = [g_value = g.value, a](const std::vector<double>& u, std::vector<double>& grad) {
    for (std::size_t i = 0; i < a.size(); ++i) grad[i] = -a[i];
    return g_value(u);
  };
  return g;
}

/// The paraboloid g = beta - u_n + kappa / 2 sum_{i<n} u_i^2 (all n - 1 curvatures kappa at the design
/// point (0, ..., 0, beta)).
inline numerics::StandardLimitState paraboloid_limit_state(double beta, double kappa, int n) {
  numerics::StandardLimitState g;
  g.dimension = n;
  g.value = [beta, kappa, n](const std::vector<double>& u) {
    double s = beta - u[static_cast<std::size_t>(n - 1)];
    for (int i = 0; i + 1 < n; ++i)
      s += 0.5 * kappa * u[static_cast<std::size_t>(i)] * u[static_cast<std::size_t>(i)];
    return s;
  };
  g.value_and_gradient = [g_value = g.value, kappa, n](const std::vector<double>& u,
                                                       std::vector<double>& grad) {
    for (int i = 0; i + 1 < n; ++i)
      grad[static_cast<std::size_t>(i)] = kappa * u[static_cast<std::size_t>(i)];
    grad[static_cast<std::size_t>(n - 1)] = -1.0;
    return g_value(u);
  };
  return g;
}

/// Exact Pf of paraboloid_limit_state() for n = 3: sum u_1^2 + u_2^2 = Q ~ chi^2_2 (density e^{-q/2}/2),
/// Pf = int_0^inf Phi(-(beta + kappa q / 2)) e^{-q/2} / 2 dq by composite Simpson on [0, 200].
inline double paraboloid_pf_3d(double beta, double kappa) {
  const int m = 200000;
  const double top = 200.0, h = top / m;
  auto f = [&](double q) {
    return 0.5 * std::erfc((beta + 0.5 * kappa * q) / std::sqrt(2.0)) * 0.5 * std::exp(-0.5 * q);
  };
  double s = f(0.0) + f(top);
  for (int i = 1; i < m; ++i) s += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return s * h / 3.0;
}

/// Two design points on the u_1 axis: g = (b1 - u_1)(b2 + u_1) in n dimensions (g independent of
/// u_2..u_n), failure for u_1 >= b1 or u_1 <= -b2: Pf = Phi(-b1) + Phi(-b2) exactly.
inline numerics::StandardLimitState two_point_limit_state(double b1, double b2, int n) {
  numerics::StandardLimitState g;
  g.dimension = n;
  g.value = [b1, b2](const std::vector<double>& u) { return (b1 - u[0]) * (b2 + u[0]); };
  g.value_and_gradient = [g_value = g.value, b1, b2](const std::vector<double>& u,
                                                     std::vector<double>& grad) {
    std::fill(grad.begin(), grad.end(), 0.0);
    grad[0] = b1 - b2 - 2.0 * u[0];
    return g_value(u);
  };
  return g;
}

}  // namespace liftdyn::testing
