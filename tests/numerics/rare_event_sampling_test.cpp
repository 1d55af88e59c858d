#include "liftdyn/numerics/rare_event_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "support/standard_limit_states.hpp"

namespace liftdyn::numerics {
namespace {

using testing::linear_limit_state;

RareEventOptions options(std::uint64_t samples, std::uint64_t seed, int threads = 1) {
  RareEventOptions o;
  o.samples = samples;
  o.seed = seed;
  o.threads = threads;
  return o;
}

bool covers(const SamplingEstimate& e, double exact) {
  return e.lower && e.upper && *e.lower <= exact && exact <= *e.upper;
}

/// The fewest covering runs of `runs` consistent with coverage 0.95: the 0.1 % quantile of
/// Binomial(runs, 0.95) (a band test that fails 1 time in 1000 for a correct interval).
std::uint64_t least_covering(std::uint64_t runs) {
  std::uint64_t k = 0;
  while (binomial_cdf(k, runs, 0.95) < 1e-3) ++k;
  return k;
}

TEST(RareEventSampling, EachMethodAgreesWithAnExactPfOfAbout1e3) {
  const StandardLimitState g = linear_limit_state(3.0, {1.0, 1.0, -0.5});
  const double exact = normal_cdf(-3.0);
  const SamplingEstimate mc = monte_carlo(g, options(400000, 1));
  ASSERT_TRUE(mc.pf);
  EXPECT_TRUE(covers(mc, exact)) << *mc.pf;
  EXPECT_NEAR(*mc.cov, std::sqrt((1 - exact) / (400000 * exact)), 0.1 * *mc.cov);
  const auto point = form(g).points[0].u;
  const SamplingEstimate is = importance_sampling(g, {point}, options(2000, 1));
  EXPECT_TRUE(covers(is, exact)) << *is.pf;
  EXPECT_LT(*is.cov, 0.05);  // centred at the design point: ~1.3 / sqrt(N) for a half-space
  const SamplingEstimate ss = subset_simulation(g, options(2000, 1));
  EXPECT_TRUE(covers(ss, exact)) << *ss.pf;
  EXPECT_GE(ss.levels, 3);
  EXPECT_EQ(ss.thresholds.size(), static_cast<std::size_t>(ss.levels - 1));
}

TEST(RareEventSampling, SubsetAndImportanceResolveAnExactPfOf1e6) {
  const StandardLimitState g = linear_limit_state(4.753424, {2.0, -1.0, 1.0, 0.5});
  const double exact = normal_cdf(-4.753424);  // 1.0e-6
  const SamplingEstimate ss = subset_simulation(g, options(5000, 3));
  ASSERT_TRUE(ss.pf);
  EXPECT_TRUE(covers(ss, exact)) << *ss.pf << " [" << *ss.lower << ", " << *ss.upper << "]";
  EXPECT_LT(*ss.cov, 0.3);
  const SamplingEstimate is = importance_sampling(g, {form(g).points[0].u}, options(5000, 3));
  EXPECT_TRUE(covers(is, exact));
}

TEST(RareEventSampling, IntervalsCoverAtTheirNominalRateOver200Seeds) {
  const StandardLimitState g = linear_limit_state(2.5, {1.0, -1.0});
  const double exact = normal_cdf(-2.5);  // 6.2e-3
  const auto point = form(g).points[0].u;
  const std::uint64_t runs = 200, least = least_covering(runs);
  std::uint64_t mc = 0, is = 0, ss = 0;
  for (std::uint64_t seed = 0; seed < runs; ++seed) {
    mc += covers(monte_carlo(g, options(4000, seed)), exact);
    is += covers(importance_sampling(g, {point}, options(200, seed)), exact);
    ss += covers(subset_simulation(g, options(500, seed)), exact);
  }
  std::printf("coverage over %llu seeds (least consistent with 95 %%: %llu): MC %llu, IS %llu, subset %llu\n",
              static_cast<unsigned long long>(runs), static_cast<unsigned long long>(least),
              static_cast<unsigned long long>(mc), static_cast<unsigned long long>(is),
              static_cast<unsigned long long>(ss));
  EXPECT_GE(mc, least);
  EXPECT_GE(is, least);
  EXPECT_GE(ss, least);
}

TEST(RareEventSampling, ResultsAreBitIdenticalForAnyThreadCount) {
  const StandardLimitState g = linear_limit_state(3.0, {1.0, 2.0});
  const auto point = form(g).points[0].u;
  for (int threads : {2, 3}) {
    const SamplingEstimate a = monte_carlo(g, options(3000, 9, 1)),
                           b = monte_carlo(g, options(3000, 9, threads));
    EXPECT_EQ(a.failures, b.failures);
    const SamplingEstimate c = importance_sampling(g, {point}, options(3000, 9, 1));
    const SamplingEstimate d = importance_sampling(g, {point}, options(3000, 9, threads));
    EXPECT_EQ(*c.pf, *d.pf);
    EXPECT_EQ(*c.cov, *d.cov);
    const SamplingEstimate e = subset_simulation(g, options(1000, 9, 1));
    const SamplingEstimate f = subset_simulation(g, options(1000, 9, threads));
    EXPECT_EQ(*e.pf, *f.pf);
    EXPECT_EQ(*e.cov, *f.cov);
    EXPECT_EQ(e.evaluations, f.evaluations);
  }
}

TEST(RareEventSampling, NoFailingSampleIsBelowResolutionNeverZero) {
  const StandardLimitState g = linear_limit_state(10.0, {1.0});
  const SamplingEstimate mc = monte_carlo(g, options(1000, 1));
  EXPECT_EQ(mc.status, SamplingStatus::kBelowResolution);
  EXPECT_FALSE(mc.pf);
  ASSERT_TRUE(mc.upper);
  EXPECT_NEAR(*mc.upper, 1.0 - std::pow(0.025, 1.0 / 1000), 1e-9);  // Clopper-Pearson, k = 0
  RareEventOptions few = options(100, 1);
  few.max_levels = 3;
  const SamplingEstimate ss = subset_simulation(g, few);
  EXPECT_EQ(ss.status, SamplingStatus::kBelowResolution);
  EXPECT_FALSE(ss.pf);
  EXPECT_EQ(ss.levels, 3);
}

TEST(RareEventSampling, EverySampleFailing) {
  const StandardLimitState g = linear_limit_state(-40.0, {1.0});
  const SamplingEstimate mc = monte_carlo(g, options(100, 1));
  EXPECT_EQ(mc.status, SamplingStatus::kAllFail);
  EXPECT_EQ(*mc.pf, 1.0);
  const SamplingEstimate ss = subset_simulation(g, options(100, 1));
  EXPECT_EQ(ss.status, SamplingStatus::kAllFail);
  EXPECT_EQ(ss.levels, 1);
}

TEST(RareEventSampling, TargetCovAddsRoundsUntilMet) {
  const StandardLimitState g = linear_limit_state(2.0, {1.0});
  RareEventOptions o = options(1000, 4);
  o.target_cov = 0.02;
  const SamplingEstimate mc = monte_carlo(g, o);
  EXPECT_LE(*mc.cov, 0.02);
  EXPECT_GT(mc.evaluations, 1000u);
  EXPECT_EQ(mc.evaluations % 1000, 0u);
  o.target_cov = 0.05;
  const SamplingEstimate ss = subset_simulation(g, o);
  EXPECT_LE(*ss.cov, 0.05);
  o.target_cov = 1e-6;  // unreachable within the budget: stops there
  o.max_samples = 5000;
  EXPECT_LE(monte_carlo(g, o).evaluations, 5000u);
}

TEST(RareEventSampling, BadOptionsNameTheField) {
  const StandardLimitState g = linear_limit_state(2.0, {1.0});
  try {
    subset_simulation(g, options(105, 1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multiple of 10"), std::string::npos) << e.what();
  }
  RareEventOptions o = options(100, 1);
  o.target_cov = -1;
  EXPECT_THROW(monte_carlo(g, o), std::invalid_argument);
  EXPECT_THROW(monte_carlo(g, options(0, 1)), std::invalid_argument);
  EXPECT_THROW(importance_sampling(g, {}, options(10, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
