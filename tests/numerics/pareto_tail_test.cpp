#include "liftdyn/numerics/pareto_tail.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/counter_rng.hpp"

namespace liftdyn::numerics {
namespace {

/// n draws of the generalized Pareto distribution with shape k, scale 1, by its inverse CDF
/// x = ((1 - u)^-k - 1) / k (-ln(1 - u) at k = 0).
std::vector<double> gpd_sample(double k, std::size_t n, std::uint64_t seed) {
  const CounterRng rng(seed);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double u = rng.uniform(j, 0);
    x[j] = k == 0.0 ? -std::log1p(-u) : (std::pow(1.0 - u, -k) - 1.0) / k;
  }
  return x;
}

TEST(ParetoTail, RecoversTheShapeOfGeneralizedParetoSamples) {
  // The tail of a GPD is a GPD of the same shape, so the fit recovers k: with n = 1e4 the tail holds
  // 300 values, and k's standard error is about (1 + k) / sqrt(300) (Zhang & Stephens 2009, Table 2).
  for (const double k : {-0.4, 0.0, 0.3, 0.7, 1.2}) {
    SCOPED_TRACE(k);
    const double se = (1.0 + k) / std::sqrt(300.0);
    EXPECT_NEAR(pareto_tail_shape(gpd_sample(k, 10000, 17)), k, 4.0 * se);
  }
}

TEST(ParetoTail, BothTailsTakeTheHeavierOne) {
  // A light right tail (exponential, k = 0) and a heavy left one (k = 0.8, negated).
  std::vector<double> x = gpd_sample(0.0, 5000, 3);
  for (const double v : gpd_sample(0.8, 5000, 4)) x.push_back(-v);
  EXPECT_NEAR(pareto_tail_shape(x), 0.0, 0.2);
  EXPECT_NEAR(pareto_tail_shape_both(x), 0.8, 0.2);
}

TEST(ParetoTail, TailLengthThresholdAndTheSmallestSample) {
  EXPECT_EQ(pareto_tail_length(200), 40u);   // min(40, 42.4)
  EXPECT_EQ(pareto_tail_length(1000), 95u);  // ceil(min(200, 94.9))
  // kMinimumParetoValues is the first n whose tail is long enough for a fit.
  EXPECT_EQ(pareto_tail_length(kMinimumParetoValues), kMinimumParetoTail);
  EXPECT_LT(pareto_tail_length(kMinimumParetoValues - 1), kMinimumParetoTail);
  EXPECT_EQ(kMinimumParetoValues, 21u);
  EXPECT_NEAR(pareto_shape_threshold(200), 1.0 - 1.0 / std::log10(200.0), 1e-15);
  EXPECT_NEAR(pareto_shape_threshold(100), 0.5, 1e-15);
  EXPECT_THROW(pareto_tail_shape(std::vector<double>(20, 1.0)), std::invalid_argument);
  // Ties in the tail: no tail to fit.
  EXPECT_EQ(pareto_tail_shape(std::vector<double>(50, 1.0)), -INFINITY);
}

}  // namespace
}  // namespace liftdyn::numerics
