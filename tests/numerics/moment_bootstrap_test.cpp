#include "liftdyn/numerics/moment_bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/distributions.hpp"

namespace liftdyn::numerics {
namespace {

/// n standard normal values of seed s, one per block.
std::vector<MomentSums> normal_blocks(std::uint64_t s, int n, double shift) {
  const CounterRng rng(s);
  std::vector<MomentSums> blocks(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    blocks[static_cast<std::size_t>(j)].add(normal_quantile(rng.uniform(j, 0)) + shift);
  return blocks;
}

TEST(MomentBootstrap, PointEstimatesAreTheSampleMeanAndSd) {
  const std::vector<double> x = {1.0, 2.0, 4.0, 8.0, 16.0};
  std::vector<MomentSums> blocks(2);
  for (std::size_t i = 0; i < x.size(); ++i) blocks[i % 2].add(x[i] - 5.0);
  const MomentIntervals r = moment_intervals(blocks, 5.0, CounterRng(1), 3, 200);
  EXPECT_DOUBLE_EQ(*r.mean.value, 6.2);
  EXPECT_NEAR(*r.sd.value, std::sqrt((27.04 + 17.64 + 4.84 + 3.24 + 96.04) / 4.0), 1e-12);
  // Five values are too few for a bootstrap: the intervals are empty and say so.
  EXPECT_FALSE(r.mean.lower || r.mean.upper || r.sd.lower || r.sd.upper);
  EXPECT_NE(r.status.find("too few samples"), std::string::npos) << r.status;
  EXPECT_THROW(moment_intervals(blocks, 0.0, CounterRng(1), 3, 10), std::invalid_argument);
}

TEST(MomentBootstrap, NormalSamplesAreCoveredAtTheNominalLevel) {
  // 300 samples of 60 N(0, 1) values (shifted by the reference 3): each interval covers mu = 3 and
  // sigma = 1 in 95 % of the samples; 3 binomial standard deviations of 300 trials are 0.038.
  int mean_hits = 0, sd_hits = 0;
  const int samples = 300;
  for (int s = 0; s < samples; ++s) {
    const MomentIntervals r = moment_intervals(normal_blocks(s, 60, 0.2), 2.8, CounterRng(s), 9, 400);
    ASSERT_EQ(r.status, "ok");
    mean_hits += *r.mean.lower <= 3.0 && 3.0 <= *r.mean.upper;
    sd_hits += *r.sd.lower <= 1.0 && 1.0 <= *r.sd.upper;
  }
  EXPECT_NEAR(mean_hits / double(samples), 0.95, 0.038);
  EXPECT_NEAR(sd_hits / double(samples), 0.95, 0.038);
}

TEST(MomentBootstrap, AHeavyTailWidensTheSdIntervalBeyondTheNormalTheoryOne) {
  // Exponential values (kurtosis 9): the large-sample normal-theory interval of s, s (1 +- 1.96 /
  // sqrt(2 (n - 1))), ignores the kurtosis; the studentized bootstrap's is about sqrt((9 - 1) / 2) = 2
  // times wider.
  const CounterRng rng(7);
  std::vector<MomentSums> blocks(400);
  for (std::size_t j = 0; j < blocks.size(); ++j) blocks[j].add(-std::log(rng.uniform(j, 0)));
  const MomentIntervals r = moment_intervals(blocks, 0.0, CounterRng(7), 1, 1000);
  const double normal_theory = 2.0 * 1.96 / std::sqrt(2.0 * 399.0) * *r.sd.value;
  EXPECT_GT(*r.sd.upper - *r.sd.lower, 1.5 * normal_theory);
  // Bit-identical on a second call (the replicates are a pure function of the sums and the seed).
  const MomentIntervals again = moment_intervals(blocks, 0.0, CounterRng(7), 1, 1000);
  EXPECT_EQ(*again.sd.upper, *r.sd.upper);
  EXPECT_EQ(*again.mean.lower, *r.mean.lower);
}

TEST(MomentBootstrap, EqualValuesHaveNoInterval) {
  std::vector<MomentSums> blocks(30);
  for (auto& b : blocks) b.add(0.5);
  const MomentIntervals r = moment_intervals(blocks, 1.0, CounterRng(1), 1, 100);
  EXPECT_DOUBLE_EQ(*r.mean.value, 1.5);
  EXPECT_EQ(*r.sd.value, 0.0);
  EXPECT_FALSE(r.sd.lower);
  EXPECT_EQ(r.status, "no spread: every value is equal");
}

}  // namespace
}  // namespace liftdyn::numerics
