#include "liftdyn/numerics/distributions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/counter_rng.hpp"

namespace liftdyn::numerics {
namespace {

TEST(NormalQuantile, KnownValuesAndRoundTrip) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-16);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);
  for (double p : {1e-300, 1e-12, 0.001, 0.02, 0.3, 0.7, 0.98, 0.999999}) {
    const double z = normal_quantile(p);
    const double back = p < 0.5 ? normal_cdf(z) : 1.0 - 0.5 * std::erfc(z / std::sqrt(2.0));
    EXPECT_NEAR(back / p, 1.0, p < 0.5 ? 1e-13 : 1e-9) << p;
  }
  EXPECT_THROW(normal_quantile(0.0), std::invalid_argument);
  EXPECT_THROW(normal_quantile(1.0), std::invalid_argument);
}

/// Sample mean of n draws with the counter generator.
double sample_mean(const Distribution& d, int n) {
  const CounterRng rng(7);
  double sum = 0.0;
  for (int j = 0; j < n; ++j) sum += d.sample(rng.uniform(static_cast<std::uint64_t>(j), 0));
  return sum / n;
}

TEST(Distribution, SampleMeansMatchTheClosedForms) {
  const int n = 100000;
  EXPECT_NEAR(sample_mean(Distribution::normal(3.0, 0.5), n), 3.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sample_mean(Distribution::lognormal(2.0, 0.1), n), 2.0 * std::exp(0.005),
              5 * 0.21 / std::sqrt(n));
  EXPECT_NEAR(sample_mean(Distribution::uniform(1.0, 3.0), n), 2.0, 5 * 0.58 / std::sqrt(n));
  EXPECT_NEAR(sample_mean(Distribution::triangular(0.0, 1.0, 4.0), n), 5.0 / 3.0, 5 * 0.85 / std::sqrt(n));
  EXPECT_DOUBLE_EQ(Distribution::triangular(0.0, 1.0, 4.0).untruncated_mean(), 5.0 / 3.0);
}

TEST(Distribution, TruncationKeepsSamplesInsideAndMatchesTheHalfNormalMean) {
  const Distribution half = Distribution::normal(0.0, 1.0).truncated(0.0, INFINITY);
  const CounterRng rng(1);
  for (int j = 0; j < 1000; ++j) EXPECT_GE(half.sample(rng.uniform(static_cast<std::uint64_t>(j), 1)), 0.0);
  // E[|Z|] = sqrt(2 / pi).
  EXPECT_NEAR(sample_mean(half, 100000), std::sqrt(2.0 / M_PI), 5 * 0.6 / std::sqrt(100000.0));
  EXPECT_THROW(Distribution::uniform(0.0, 1.0).truncated(2.0, 3.0), std::invalid_argument);
}

TEST(Distribution, TriangularQuantileInvertsItsCdf) {
  const Distribution t = Distribution::triangular(1.0, 2.0, 5.0);
  for (double u : {0.01, 0.2, 0.25, 0.5, 0.9}) EXPECT_NEAR(t.cdf(t.sample(u)), u, 1e-14);
}

TEST(Distribution, ScaledIsTheDistributionOfTheScaledVariable) {
  // P(f X <= f x) = P(X <= x): every quantile scales, the CDF at the scaled point is unchanged.
  const double f = 0.37;
  for (const Distribution& d :
       {Distribution::normal(3.0, 0.5).truncated(2.2, 4.1), Distribution::lognormal(3e7, 0.05),
        Distribution::uniform(2.0, 2.1), Distribution::triangular(1.6, 2.0, 2.4)}) {
    const Distribution s = d.scaled(f);
    EXPECT_EQ(s.kind(), d.kind());
    EXPECT_NEAR(s.lower(), f * d.lower(), 1e-15 * std::abs(f * d.lower()));
    EXPECT_NEAR(s.untruncated_mean(), f * d.untruncated_mean(), 1e-14 * f * d.untruncated_mean());
    for (double u : {1e-9, 0.01, 0.3, 0.5, 0.8, 1.0 - 1e-9}) {
      EXPECT_NEAR(s.sample(u) / (f * d.sample(u)), 1.0, 1e-13) << d.describe() << " " << u;
      EXPECT_NEAR(s.cdf(f * d.sample(u)), d.cdf(d.sample(u)), 1e-14) << d.describe();
      // The density where the tails do not amplify the rounding of x (d ln f / d ln x ~ 100 at u = 1e-9).
      if (u > 1e-3 && u < 1.0 - 1e-3) {
        EXPECT_NEAR(s.density(f * d.sample(u)) * f, d.density(d.sample(u)), 1e-12 * d.density(d.sample(u)));
      }
    }
  }
  EXPECT_THROW(Distribution::normal(1.0, 1.0).scaled(0.0), std::invalid_argument);
  EXPECT_THROW(Distribution::normal(1.0, 1.0).scaled(-1.0), std::invalid_argument);
}

TEST(Distribution, RejectsBadParametersNamingThem) {
  try {
    Distribution::normal(1.0, -2.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sd must be finite and > 0, got -2"), std::string::npos);
  }
  EXPECT_THROW(Distribution::lognormal(-1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(Distribution::uniform(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Distribution::triangular(0.0, 3.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
