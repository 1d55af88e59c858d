#include "liftdyn/numerics/normal_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace liftdyn::numerics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NormalTransform, NormalAndLognormalAreTheirClosedFormsInBothTails) {
  const Distribution n = Distribution::normal(3.0e7, 1.5e6), l = Distribution::lognormal(2.0, 0.3);
  for (double u : {-8.0, -3.0, -0.5, 0.0, 0.5, 3.0, 8.0, 12.0}) {
    EXPECT_NEAR(from_standard_normal(n, u), 3.0e7 + 1.5e6 * u, 1e-12 * 3.0e7 * (1 + std::abs(u))) << u;
    EXPECT_NEAR(from_standard_normal(l, u) / (2.0 * std::exp(0.3 * u)), 1.0, 1e-12) << u;
    EXPECT_NEAR(to_standard_normal(n, 3.0e7 + 1.5e6 * u), u, 1e-9 * (1 + std::abs(u))) << u;
  }
}

TEST(NormalTransform, TruncationMapsOntoTheConditionalDistribution) {
  // Half-normal: x = Phi^-1(1/2 + Phi(u)/2); in the upper tail x = -Phi^-1(Phi(-u)/2).
  const Distribution half = Distribution::normal(0.0, 1.0).truncated(0.0, kInf);
  for (double u : {-3.0, -1.0, 0.0, 1.0})
    EXPECT_NEAR(from_standard_normal(half, u), normal_quantile(0.5 + 0.5 * normal_cdf(u)), 1e-12);
  for (double u : {2.0, 6.0, 9.0})
    EXPECT_NEAR(from_standard_normal(half, u), -normal_quantile(0.5 * normal_cdf(-u)), 1e-12 * u);
  // Two-sided truncation of the spec's h: every u maps inside [2.2, 2.8].
  const Distribution h = Distribution::normal(2.5, 0.1).truncated(2.2, 2.8);
  for (double u : {-40.0, -5.0, 0.0, 5.0, 40.0}) {
    const double x = from_standard_normal(h, u);
    EXPECT_GE(x, 2.2);
    EXPECT_LE(x, 2.8);
  }
  EXPECT_NEAR(from_standard_normal(h, 0.0), 2.5, 1e-14);
}

TEST(NormalTransform, UpperTailFunctionsOfTheDistributionsKeepTheirDigits) {
  // 1 - F(x) would be 0 here; S(x) and S^-1 keep the relative accuracy.
  const Distribution n = Distribution::normal(1.0, 2.0), l = Distribution::lognormal(2.0, 0.5);
  EXPECT_NEAR(n.survival(1.0 + 2.0 * 10.0) / 7.619853024160527e-24, 1.0, 1e-13);
  EXPECT_NEAR(n.upper_quantile(7.619853024160527e-24), 21.0, 1e-12);
  EXPECT_NEAR(l.survival(2.0 * std::exp(0.5 * 10.0)) / 7.619853024160527e-24, 1.0, 1e-13);
  const Distribution t = Distribution::triangular(1.6, 2.0, 2.4), u = Distribution::uniform(3.5, 4.5);
  for (double x : {1.7, 2.0, 2.3}) {
    EXPECT_NEAR(t.survival(x), 1.0 - t.cdf(x), 1e-15);
    EXPECT_NEAR(t.upper_quantile(t.survival(x)), x, 1e-14);
  }
  EXPECT_NEAR(u.upper_quantile(0.25), 4.25, 1e-15);
  EXPECT_NEAR(t.density(2.0), 2.0 / 0.8, 1e-14);
  EXPECT_EQ(t.density(2.5), 0.0);
  EXPECT_NEAR(n.density(1.0), 1.0 / (2.0 * std::sqrt(2.0 * M_PI)), 1e-16);
}

TEST(NormalTransform, RoundTripsAndDerivativeMatchesCentralDifferences) {
  const Distribution cases[] = {Distribution::normal(2.5, 0.1).truncated(2.2, 2.8),
                                Distribution::lognormal(1.5e9, 0.1), Distribution::uniform(2.0587, 2.0794),
                                Distribution::triangular(1.6, 2.0, 2.4), Distribution::normal(36.2, 0.025)};
  for (const Distribution& d : cases) {
    for (double u : {-6.0, -2.5, -0.3, 0.0, 0.7, 2.5, 6.0}) {
      EXPECT_NEAR(to_standard_normal(d, from_standard_normal(d, u)), u, 2e-7 * (1 + std::abs(u)))
          << d.describe() << " " << u;
      const double h = 1e-5;
      const double fd = (from_standard_normal(d, u + h) - from_standard_normal(d, u - h)) / (2 * h);
      const double exact = from_standard_normal_derivative(d, u);
      // fd carries the rounding of x, eps |x| / h <= 1e-10 for these x.
      EXPECT_NEAR(exact, fd, 1e-5 * std::abs(fd) + 1e-10) << d.describe() << " " << u;
    }
  }
}

TEST(NormalTransform, HostileArgumentsStayFinite) {
  const Distribution d = Distribution::lognormal(3e7, 0.05);
  for (double u : {-1e300, -38.5, 38.5, 1e300}) {
    EXPECT_TRUE(std::isfinite(from_standard_normal(d, u))) << u;
    EXPECT_TRUE(std::isfinite(from_standard_normal_derivative(d, u))) << u;
  }
  EXPECT_TRUE(std::isfinite(to_standard_normal(d, 0.0)));
  EXPECT_TRUE(std::isfinite(to_standard_normal(d, 1e308)));
  EXPECT_LE(std::abs(to_standard_normal(d, 1e308)), 38.5);
}

}  // namespace
}  // namespace liftdyn::numerics
