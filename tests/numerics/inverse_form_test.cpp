#include "liftdyn/numerics/inverse_form.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "support/standard_limit_states.hpp"

namespace liftdyn::numerics {
namespace {

using testing::linear_limit_state;

/// A 2-D limit state from g and its gradient.
StandardLimitState two_d(std::function<double(double, double)> f,
                         std::function<void(double, double, std::vector<double>&)> df) {
  StandardLimitState g;
  g.dimension = 2;
  g.value = [f](const std::vector<double>& u) { return f(u[0], u[1]); };
  g.value_and_gradient = [f, df](const std::vector<double>& u, std::vector<double>& d) {
    df(u[0], u[1], d);
    return f(u[0], u[1]);
  };
  return g;
}

/// Brute force: min of g over 10^6 points of the circle of radius beta, then a golden-section polish
/// of the best bracket.
double brute_force_minimum_on_circle(const StandardLimitState& g, double beta) {
  const int n = 1000000;
  auto at = [&](double t) { return g.value({beta * std::cos(t), beta * std::sin(t)}); };
  int best = 0;
  for (int k = 1; k < n; ++k)
    if (at(2.0 * M_PI * k / n) < at(2.0 * M_PI * best / n)) best = k;
  double lo = 2.0 * M_PI * (best - 1) / n, hi = 2.0 * M_PI * (best + 1) / n;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100; ++i) {
    const double a = hi - r * (hi - lo), b = lo + r * (hi - lo);
    (at(a) < at(b) ? hi : lo) = at(a) < at(b) ? b : a;
  }
  return at(0.5 * (lo + hi));
}

TEST(InverseForm, LinearLimitStateGivesTheExactPerformanceMeasure) {
  // g = 3.2 - a.u / |a|: G_p = 3.2 - beta_t, at u = beta_t a / |a|.
  const StandardLimitState g = linear_limit_state(3.2, {1.0, -2.0, 0.5});
  for (double beta_t : {0.0, 1.0, 3.2, 4.5}) {
    const PerformanceMeasure p = performance_measure(g, beta_t);
    ASSERT_EQ(p.status, InverseFormStatus::kConverged) << beta_t;
    EXPECT_NEAR(p.g, 3.2 - beta_t, 1e-13) << beta_t;
    EXPECT_NEAR(p.u[1], -2.0 / std::sqrt(5.25) * beta_t, 1e-13);
  }
}

TEST(InverseForm, CurvedLimitStateMatchesBruteForceAndFormsBeta) {
  // g = 4 - u1 - 0.3 u2^2 + 0.2 u1 u2 (the curved case of form_test.cpp).
  const StandardLimitState g = two_d([](double a, double b) { return 4.0 - a - 0.3 * b * b + 0.2 * a * b; },
                                     [](double a, double b, std::vector<double>& d) {
                                       d[0] = -1.0 + 0.2 * b;
                                       d[1] = -0.6 * b + 0.2 * a;
                                     });
  for (double beta_t : {1.0, 2.5, 3.5}) {
    const PerformanceMeasure p = performance_measure(g, beta_t);
    ASSERT_TRUE(p.usable()) << enum_name(p.status);
    EXPECT_NEAR(std::hypot(p.u[0], p.u[1]), beta_t, 1e-12);
    EXPECT_NEAR(p.g, brute_force_minimum_on_circle(g, beta_t), 1e-9) << beta_t;
  }
  // G_p >= 0 exactly when beta >= beta_t: at FORM's beta the performance measure is 0.
  const FormResult f = form(g);
  ASSERT_EQ(f.status, FormStatus::kConverged);
  const double beta = f.points[0].beta;
  EXPECT_NEAR(performance_measure(g, beta).g, 0.0, 1e-8);
  EXPECT_GT(performance_measure(g, beta - 0.05).g, 0.0);
  EXPECT_LT(performance_measure(g, beta + 0.05).g, 0.0);
}

TEST(InverseForm, StepControlReachesTheMinimumWherePlainAmvCycles) {
  // Plain AMV (u <- -beta grad g / |grad g|) alternates between (0.47, 2.96), g = 6.02, and
  // (0.98, -2.83), g = 10.96, on this g; the arc-step control descends to the minimum -16.19.
  const StandardLimitState g = two_d(
      [](double a, double b) {
        return 3.0 - 0.4 * a - b - 0.94 * a * a + 0.73 * b * b - 0.05 * a * b + 0.44 * a * a * a;
      },
      [](double a, double b, std::vector<double>& d) {
        d[0] = -0.4 - 1.88 * a - 0.05 * b + 1.32 * a * a;
        d[1] = -1.0 + 1.46 * b - 0.05 * a;
      });
  const PerformanceMeasure p = performance_measure(g, 3.0);
  ASSERT_TRUE(p.usable()) << enum_name(p.status);
  EXPECT_NEAR(p.g, brute_force_minimum_on_circle(g, 3.0), 1e-9);
  EXPECT_LT(p.g, -16.0);
}

TEST(InverseForm, DegenerateAndBadArguments) {
  StandardLimitState flat = linear_limit_state(1.0, {1.0, 0.0});
  flat.value_and_gradient = [](const std::vector<double>&, std::vector<double>& d) {
    d.assign(2, 0.0);
    return 1.0;
  };
  EXPECT_EQ(performance_measure(flat, 2.0).status, InverseFormStatus::kDegenerate);
  EXPECT_FALSE(performance_measure(flat, 2.0).usable());
  const StandardLimitState g = linear_limit_state(1.0, {1.0, 0.0});
  EXPECT_THROW(performance_measure(g, -1.0), std::invalid_argument);
  EXPECT_THROW(performance_measure(g, std::nan("")), std::invalid_argument);
  InverseFormOptions o;
  o.max_iterations = 0;
  EXPECT_THROW(performance_measure(g, 1.0, o), std::invalid_argument);
  // Not converged within one step on the curved g above: the last iterate is reported.
  o.max_iterations = 1;
  const StandardLimitState curved =
      two_d([](double a, double b) { return 4.0 - a - 0.3 * b * b + 0.2 * a * b; },
            [](double a, double b, std::vector<double>& d) {
              d[0] = -1.0 + 0.2 * b;
              d[1] = -0.6 * b + 0.2 * a;
            });
  EXPECT_EQ(performance_measure(curved, 3.0, o).status, InverseFormStatus::kNotConverged);
}

}  // namespace
}  // namespace liftdyn::numerics
