#include "liftdyn/numerics/binomial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

/// P(B <= k) by summing the probabilities in long double (the independent route).
long double cdf_by_sum(std::uint64_t k, std::uint64_t n, long double p) {
  long double sum = 0.0L;
  for (std::uint64_t i = 0; i <= k && i <= n; ++i) {
    const long double log_term =
        std::lgamma(static_cast<long double>(n) + 1) - std::lgamma(static_cast<long double>(i) + 1) -
        std::lgamma(static_cast<long double>(n - i) + 1) + i * std::log(p) + (n - i) * std::log1p(-p);
    sum += std::exp(log_term);
  }
  return sum;
}

TEST(Binomial, CdfAgreesWithTheSumOfProbabilities) {
  for (const std::uint64_t n : {1u, 7u, 50u, 200u, 1000u}) {
    for (const double p : {0.01, 0.05, 0.3, 0.5, 0.95, 0.99}) {
      for (std::uint64_t k = 0; k < n; k += 1 + n / 17) {
        SCOPED_TRACE(testing::Message() << n << " " << p << " " << k);
        const double exact = static_cast<double>(cdf_by_sum(k, n, p));
        EXPECT_NEAR(binomial_cdf(k, n, p), exact, 1e-13 + 1e-12 * exact);
      }
      EXPECT_EQ(binomial_cdf(n, n, p), 1.0);
    }
  }
  // Closed forms: P(B <= 0) = (1 - p)^n, and I_x(1, 1) = x, I_x(a, 1) = x^a.
  EXPECT_NEAR(binomial_cdf(0, 200, 0.01), std::pow(0.99, 200), 4e-16 * 201 * std::pow(0.99, 200));
  EXPECT_NEAR(regularized_incomplete_beta(1.0, 1.0, 0.3), 0.3, 1e-15);
  EXPECT_NEAR(regularized_incomplete_beta(4.5, 1.0, 0.7), std::pow(0.7, 4.5), 1e-15);
  // Large n against the normal limit with continuity correction: n = 1e8, p = 0.5, k = mean + 1 sd.
  const double z = 1.0, n = 1e8, k = 0.5 * n + z * std::sqrt(0.25 * n);
  EXPECT_NEAR(binomial_cdf(static_cast<std::uint64_t>(k), 100000000u, 0.5),
              0.5 * std::erfc(-(z + 1e-4) / std::sqrt(2.0)), 2e-4);
  EXPECT_THROW(regularized_incomplete_beta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(binomial_cdf(1, 5, 1.5), std::invalid_argument);
}

TEST(Binomial, ClopperPearsonMatchesClosedFormsAndItsDefinition) {
  // k = 0: upper = 1 - (alpha/2)^(1/n); k = n: lower = (alpha/2)^(1/n).
  const BinomialInterval none = clopper_pearson(0, 10);
  EXPECT_EQ(*none.lower, 0.0);
  EXPECT_NEAR(*none.upper, 1.0 - std::pow(0.025, 0.1), 1e-14);
  const BinomialInterval all = clopper_pearson(10, 10);
  EXPECT_NEAR(*all.lower, std::pow(0.025, 0.1), 1e-14);
  EXPECT_EQ(*all.upper, 1.0);
  // Interior: the ends solve P(B >= k; lower) = 0.025 and P(B <= k; upper) = 0.025.
  const BinomialInterval i = clopper_pearson(43, 2000);
  EXPECT_NEAR(1.0 - static_cast<double>(cdf_by_sum(42, 2000, *i.lower)), 0.025, 1e-12);
  EXPECT_NEAR(static_cast<double>(cdf_by_sum(43, 2000, *i.upper)), 0.025, 1e-12);
  EXPECT_LT(*i.lower, 43.0 / 2000.0);
  EXPECT_GT(*i.upper, 43.0 / 2000.0);
  EXPECT_THROW(clopper_pearson(3, 2), std::invalid_argument);
  EXPECT_THROW(clopper_pearson(0, 0), std::invalid_argument);
}

TEST(Binomial, QuantileRanksAreTheExtremeRanksWithTheirTailBelowTheLevel) {
  for (const std::uint64_t n : {20u, 200u, 367u, 5000u}) {
    for (const double p : {0.01, 0.05, 0.5, 0.95, 0.99}) {
      SCOPED_TRACE(testing::Message() << n << " " << p);
      const QuantileRanks r = quantile_ranks(p, n);
      if (r.lower) {
        const std::uint64_t l = *r.lower;
        EXPECT_LE(cdf_by_sum(l - 1, n, p), 0.025L);
        if (l < n) {
          EXPECT_GT(cdf_by_sum(l, n, p), 0.025L);  // l + 1 would not do
        }
      } else {
        EXPECT_GT(std::pow(1.0 - p, static_cast<double>(n)), 0.025);  // even X_(1) is above too often
      }
      if (r.upper) {
        const std::uint64_t u = *r.upper;
        EXPECT_LE(1.0L - cdf_by_sum(u - 1, n, p), 0.025L + 1e-15L);
        if (u > 1) {
          EXPECT_GT(1.0L - cdf_by_sum(u - 2, n, p), 0.025L);  // u - 1 would not do
        }
      } else {
        EXPECT_GT(std::pow(p, static_cast<double>(n)), 0.025);
      }
    }
  }
  // The 1 % quantile has a lower rank from n = 368 on (0.99^367 = 0.02501 > 0.025 >= 0.99^368).
  EXPECT_FALSE(quantile_ranks(0.01, 367).lower);
  EXPECT_EQ(quantile_ranks(0.01, 368).lower.value_or(0), 1u);
  EXPECT_FALSE(quantile_ranks(0.99, 367).upper);
  EXPECT_EQ(quantile_ranks(0.99, 368).upper.value_or(0), 368u);
  // The median of 200: the classical ranks 86 and 115 (P(B <= 85) = 0.0200, P(B >= 115) = 0.0200).
  EXPECT_EQ(*quantile_ranks(0.5, 200).lower, 86u);
  EXPECT_EQ(*quantile_ranks(0.5, 200).upper, 115u);
  EXPECT_THROW(quantile_ranks(1.0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
