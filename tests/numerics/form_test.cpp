#include "liftdyn/numerics/form.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "liftdyn/numerics/distributions.hpp"
#include "support/standard_limit_states.hpp"

namespace liftdyn::numerics {
namespace {

using testing::linear_limit_state;
using testing::two_point_limit_state;

TEST(Form, LinearLimitStateGivesTheExactBetaAndAlpha) {
  const StandardLimitState g = linear_limit_state(3.2, {1.0, -2.0, 0.5});
  const FormResult r = form(g);
  ASSERT_EQ(r.status, FormStatus::kConverged);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_NEAR(r.points[0].beta, 3.2, 1e-12);
  EXPECT_NEAR(r.pf(), normal_cdf(-3.2), 1e-15);
  const double norm = std::sqrt(1.0 + 4.0 + 0.25);
  EXPECT_NEAR(r.points[0].alpha[1], -2.0 / norm, 1e-14);
  double sum = 0.0;
  for (double a : r.points[0].alpha) sum += a * a;
  EXPECT_NEAR(sum, 1.0, 1e-14);
  // HL-RF reaches a linear surface in one step: g(0), then g and grad at the start, one trial, the new point.
  EXPECT_LE(r.evaluations, 8u);
}

/// Brute force: min over 20 000 directions of the root r(theta) of g(r e_theta) = 0 (bisection).
double brute_force_beta(const StandardLimitState& g) {
  double best = 1e300;
  for (int k = 0; k < 20000; ++k) {
    const double t = 2.0 * M_PI * k / 20000.0;
    auto at = [&](double r) { return g.value({r * std::cos(t), r * std::sin(t)}); };
    if (at(20.0) > 0.0) continue;
    double lo = 0.0, hi = 20.0;
    for (int i = 0; i < 100; ++i) (at(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    best = std::min(best, hi);
  }
  return best;
}

TEST(Form, NonlinearDesignPointMatchesBruteForceMinimisationOfTheRadius) {
  // g = 4 - u1 - 0.3 u2^2 + 0.2 u1 u2: curved, no closed form for beta.
  StandardLimitState g;
  g.dimension = 2;
  g.value = [](const std::vector<double>& u) { return 4.0 - u[0] - 0.3 * u[1] * u[1] + 0.2 * u[0] * u[1]; };
  g.value_and_gradient = [f = g.value](const std::vector<double>& u, std::vector<double>& d) {
    d[0] = -1.0 + 0.2 * u[1];
    d[1] = -0.6 * u[1] + 0.2 * u[0];
    return f(u);
  };
  const FormResult r = form(g);
  ASSERT_EQ(r.status, FormStatus::kConverged);
  EXPECT_NEAR(r.points[0].beta, brute_force_beta(g), 2e-3);  // grid of 2 pi / 20000 in angle
  EXPECT_NEAR(g.value(r.points[0].u), 0.0, 1e-8);
}

TEST(Form, MultiFormFindsBothDesignPointsOfASeriesSystem) {
  const StandardLimitState g = two_point_limit_state(3.0, 3.5, 3);
  const FormResult single = form(g);
  ASSERT_EQ(single.points.size(), 1u);
  // Converged to |g| <= 1e-9 |g(0)| = 1.05e-8 with |dg/du1| = 6.5 there: |u1 - 3| <= 1.6e-9.
  EXPECT_NEAR(single.points[0].beta, 3.0, 2e-9);
  FormOptions options;
  options.max_design_points = 4;
  const FormResult multi = form(g, options);
  ASSERT_EQ(multi.points.size(), 2u);
  EXPECT_NEAR(multi.points[0].u[0], 3.0, 1e-8);
  EXPECT_NEAR(multi.points[1].u[0], -3.5, 1e-8);
  EXPECT_NEAR(multi.pf() / (normal_cdf(-3.0) + normal_cdf(-3.5)), 1.0, 1e-8);
  EXPECT_NEAR(multi.beta(), -normal_quantile(normal_cdf(-3.0) + normal_cdf(-3.5)), 1e-8);
  // One design point only: the restarts find nothing new.
  EXPECT_EQ(form(linear_limit_state(3.0, {1.0, 1.0}), options).points.size(), 1u);
}

TEST(Form, FailingOriginGivesANegativeBeta) {
  const FormResult r = form(linear_limit_state(-1.0, {1.0, 0.0}));
  ASSERT_EQ(r.status, FormStatus::kConverged);
  EXPECT_NEAR(r.points[0].beta, -1.0, 1e-12);
  EXPECT_NEAR(r.pf(), normal_cdf(1.0), 1e-14);
}

TEST(Form, StatusesOfSearchesThatCannotSucceed) {
  // g = 0 at |u| = 1000: beyond what double resolves.
  EXPECT_EQ(form(linear_limit_state(1000.0, {1.0})).status, FormStatus::kNotReached);
  // A flat limit state: no direction.
  StandardLimitState flat;
  flat.dimension = 2;
  flat.value = [](const std::vector<double>&) { return 1.0; };
  flat.value_and_gradient = [](const std::vector<double>&, std::vector<double>& d) {
    d.assign(2, 0.0);
    return 1.0;
  };
  EXPECT_EQ(form(flat).status, FormStatus::kDegenerate);
  StandardLimitState nan = flat;
  nan.value_and_gradient = [](const std::vector<double>&, std::vector<double>& d) {
    d.assign(2, 1.0);
    return std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_EQ(form(nan).status, FormStatus::kDegenerate);
  // One iteration is not enough for a curved surface.
  FormOptions one;
  one.max_iterations = 1;
  EXPECT_EQ(form(testing::paraboloid_limit_state(3.0, 0.5, 3), one).status, FormStatus::kConverged);
  EXPECT_EQ(form(two_point_limit_state(3.0, 3.5, 2), one).status, FormStatus::kNotConverged);
}

TEST(Form, OptionsAreChecked) {
  FormOptions o;
  o.tolerance = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_design_points = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_THROW(form_search(linear_limit_state(1.0, {1.0}), {0.0, 0.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
