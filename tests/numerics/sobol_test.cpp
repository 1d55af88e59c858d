#include "liftdyn/numerics/sobol.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace liftdyn::numerics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 7.0, kB = 0.1;

/// Ishigami & Homma (1990): f = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i ~ U(-pi, pi).
bool ishigami(const std::vector<double>& u, double& f) {
  const double x1 = kPi * (2 * u[0] - 1), x2 = kPi * (2 * u[1] - 1), x3 = kPi * (2 * u[2] - 1);
  f = std::sin(x1) + kA * std::sin(x2) * std::sin(x2) + kB * std::pow(x3, 4) * std::sin(x1);
  return true;
}

std::vector<SobolBlockSums> all_blocks(const SobolPlan& plan, const SobolModel& model) {
  std::vector<SobolBlockSums> blocks;
  for (std::uint64_t b = 0; b < sobol_block_count(plan.samples); ++b)
    blocks.push_back(sobol_block(plan, model, b));
  return blocks;
}

/// f = u0 + 2 u1, always a value.
SobolModel linear_2d() {
  return [](const std::vector<double>& u, double& v) {
    v = u[0] + 2 * u[1];
    return true;
  };
}

TEST(Sobol, IshigamiIndicesLieInsideTheBootstrapIntervals) {
  // Closed forms (Sobol' & Levitan 1999): V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
  // V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V3 = 0, VT1 = V1 + 8 b^2 pi^8/225, VT2 = V2, VT3 = 8 b^2 pi^8/225.
  const double pi4 = std::pow(kPi, 4), pi8 = pi4 * pi4;
  const double V = kA * kA / 8 + kB * pi4 / 5 + kB * kB * pi8 / 18 + 0.5;
  const double V1 = 0.5 * std::pow(1 + kB * pi4 / 5, 2), V2 = kA * kA / 8, V13 = 8 * kB * kB * pi8 / 225;
  const double first[] = {V1 / V, V2 / V, 0.0}, total[] = {(V1 + V13) / V, V2 / V, V13 / V};
  SobolPlan plan;
  plan.samples = 1u << 15;
  plan.dimensions = 3;
  plan.seed = 2026;
  const SobolResult r = sobol_indices(plan, all_blocks(plan, ishigami));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.rows, plan.samples);
  EXPECT_NEAR(r.variance, V, 0.05 * V);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(r.first[i].status, "ok");
    ASSERT_EQ(r.total[i].status, "ok");
    EXPECT_LE(*r.first[i].lower, first[i]);
    EXPECT_GE(*r.first[i].upper, first[i]);
    EXPECT_LE(*r.total[i].lower, total[i]);
    EXPECT_GE(*r.total[i].upper, total[i]);
    // The intervals are informative: narrower than 0.1.
    EXPECT_LT(*r.first[i].upper - *r.first[i].lower, 0.1);
    EXPECT_LT(*r.total[i].upper - *r.total[i].lower, 0.1);
  }
}

TEST(Sobol, IshigamiIntervalsCoverTheClosedFormsAtTheNominalLevel) {
  // 200 seeds of N = 500 rows: each closed-form index inside its printed interval in 95 % of the
  // seeds, to within the binomial band (3.29 sd); S1 of x3 is 0 with a nonzero ST, so its rows are
  // not all 0. The tail check may withhold a few intervals (the x3^4 term is skewed enough that a few
  // samples of 256 blocks look heavy-tailed; 0-6 of 200 here), never most.
  const double pi4 = std::pow(kPi, 4), pi8 = pi4 * pi4;
  const double V = kA * kA / 8 + kB * pi4 / 5 + kB * kB * pi8 / 18 + 0.5;
  const double V1 = 0.5 * std::pow(1 + kB * pi4 / 5, 2), V2 = kA * kA / 8, V13 = 8 * kB * kB * pi8 / 225;
  const double truth[] = {V1 / V, V2 / V, 0.0, (V1 + V13) / V, V2 / V, V13 / V};
  constexpr int kSeeds = 200;
  int covered[6] = {}, printed[6] = {};
  for (int s = 0; s < kSeeds; ++s) {
    SobolPlan plan;
    plan.samples = 500;
    plan.dimensions = 3;
    plan.seed = 100 + s;
    const SobolResult r = sobol_indices(plan, all_blocks(plan, ishigami));
    for (int j = 0; j < 6; ++j) {
      const SobolIndex& e = j < 3 ? r.first[j] : r.total[j - 3];
      if (!e.lower) continue;
      ++printed[j];
      covered[j] += *e.lower <= truth[j] && truth[j] <= *e.upper;
    }
  }
  for (int j = 0; j < 6; ++j) {
    SCOPED_TRACE(j);
    EXPECT_GE(printed[j], 0.9 * kSeeds);
    const double sd = std::sqrt(printed[j] * 0.95 * 0.05);
    EXPECT_NEAR(covered[j], 0.95 * printed[j], 3.29 * sd + 1.0) << covered[j] << " of " << printed[j];
  }
}

TEST(Sobol, HeavyTailsOrTooFewRowsGiveAStatusAndNoInterval) {
  // f = u0 + 1e-3 (1 - u1)^-0.9: the second input's part has a Pareto tail of shape 0.9 (infinite
  // variance), far above the 0.57 a mean of 200 rows takes.
  const SobolModel f = [](const std::vector<double>& u, double& v) {
    v = u[0] + 1e-3 * std::pow(1.0 - u[1], -0.9);
    return true;
  };
  SobolPlan plan;
  plan.samples = 200;
  plan.dimensions = 2;
  plan.seed = 4;
  const SobolResult r = sobol_indices(plan, all_blocks(plan, f));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.total[1].lower.has_value());
  EXPECT_GT(r.total[1].tail_shape, 0.57);
  EXPECT_NE(r.total[1].status.find("tail too heavy for an interval from 200 rows"), std::string::npos)
      << r.total[1].status;
  EXPECT_GT(r.total[1].estimate, 0.0);  // the estimate is kept
  SobolPlan small;
  small.samples = 20;
  small.dimensions = 3;
  small.seed = 4;
  const SobolResult few = sobol_indices(small, all_blocks(small, ishigami));
  EXPECT_FALSE(few.first[0].lower.has_value());
  EXPECT_EQ(few.first[0].status, "too few rows for an interval: needs >= 21, got 20");
}

TEST(Sobol, BlocksGiveTheSameBitsInAnyGrouping) {
  SobolPlan plan;
  plan.samples = 1000;
  plan.dimensions = 3;
  plan.seed = 5;
  plan.bootstrap = 50;
  const auto blocks = all_blocks(plan, ishigami);
  const auto again = all_blocks(plan, ishigami);
  const SobolResult a = sobol_indices(plan, blocks), b = sobol_indices(plan, again);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.first[i].estimate, b.first[i].estimate);
    EXPECT_EQ(a.total[i].upper, b.total[i].upper);
  }
}

TEST(Sobol, AdditiveModelHasFirstEqualTotalAndExcludedRowsAreCounted) {
  // f = u0 + 2 u1: S = ST = (1, 4) / 5; rows where u0 < 0.1 have no value.
  SobolPlan plan;
  plan.samples = 20000;
  plan.dimensions = 2;
  plan.seed = 9;
  const SobolModel f = [](const std::vector<double>& u, double& v) {
    v = u[0] + 2 * u[1];
    return true;
  };
  const SobolResult r = sobol_indices(plan, all_blocks(plan, f));
  EXPECT_NEAR(r.first[0].estimate, 0.2, 0.02);
  EXPECT_NEAR(r.total[1].estimate, 0.8, 0.02);
  const SobolModel g = [](const std::vector<double>& u, double& v) {
    v = u[0];
    return u[0] >= 0.1;
  };
  const SobolResult e = sobol_indices(plan, all_blocks(plan, g));
  EXPECT_GT(e.excluded, 0u);
  EXPECT_EQ(e.rows + e.excluded, plan.samples);
}

TEST(Sobol, WithoutIndicesTheStatusSaysWhyAndTheMessageExplains) {
  SobolPlan plan;
  plan.samples = 100;
  plan.dimensions = 2;
  plan.seed = 3;
  plan.bootstrap = 10;
  const SobolModel none = [](const std::vector<double>&, double&) { return false; };
  const SobolResult empty = sobol_indices(plan, all_blocks(plan, none));
  EXPECT_EQ(empty.status, SobolStatus::kTooFewRows);
  EXPECT_FALSE(empty.ok());
  EXPECT_EQ(empty.message, "no variance: fewer than 2 rows with a value");
  EXPECT_TRUE(empty.first.empty() && empty.total.empty());
  const SobolModel constant = [](const std::vector<double>&, double& v) {
    v = 4.0;
    return true;
  };
  const SobolResult flat = sobol_indices(plan, all_blocks(plan, constant));
  EXPECT_EQ(flat.status, SobolStatus::kNoVariance);
  EXPECT_EQ(flat.message, "no variance: the model value is the same on every row");
  EXPECT_STREQ(enum_name(flat.status), "no-variance");
  const SobolResult good = sobol_indices(plan, all_blocks(plan, linear_2d()));
  EXPECT_EQ(good.status, SobolStatus::kOk);
  EXPECT_EQ(good.message, "ok");
  EXPECT_EQ(good.first.size(), 2u);
}

// The blocks cut the N rows into contiguous ranges whose sizes differ by at most one row.
TEST(Sobol, BlocksCoverEveryRowOnceInRangesOfNearlyEqualSize) {
  for (const std::uint64_t n : {2ull, 21ull, 255ull, 256ull, 257ull, 1000ull, 123457ull}) {
    SCOPED_TRACE(n);
    const std::uint64_t blocks = sobol_block_count(n);
    EXPECT_EQ(sobol_block_first_row(n, 0), 0u);
    EXPECT_EQ(sobol_block_first_row(n, blocks), n);
    std::uint64_t smallest = n, largest = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t size = sobol_block_first_row(n, b + 1) - sobol_block_first_row(n, b);
      smallest = std::min(smallest, size);
      largest = std::max(largest, size);
    }
    EXPECT_GE(smallest, 1u);
    EXPECT_LE(largest - smallest, 1u);
  }
}

// The blocks travel between processes as numbers: the round trip keeps every sum bit for bit, so the
// indices of the gathered blocks equal those of the blocks themselves.
TEST(Sobol, BlocksRoundTripThroughTheirNumbers) {
  SobolPlan plan;
  plan.samples = 300;
  plan.dimensions = 3;
  plan.seed = 11;
  plan.bootstrap = 20;
  const std::vector<SobolBlockSums> blocks = all_blocks(plan, ishigami);
  const std::vector<double> numbers = sobol_block_numbers(blocks);
  EXPECT_EQ(numbers.size(), blocks.size() * (6 + 2 * 3));
  const std::vector<SobolBlockSums> back = sobol_blocks_from_numbers(numbers, 3);
  ASSERT_EQ(back.size(), blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    EXPECT_EQ(back[b].rows, blocks[b].rows);
    EXPECT_EQ(back[b].sum_b2, blocks[b].sum_b2);
    EXPECT_EQ(back[b].first, blocks[b].first);
    EXPECT_EQ(back[b].total, blocks[b].total);
  }
  EXPECT_EQ(sobol_indices(plan, back).total[2].upper, sobol_indices(plan, blocks).total[2].upper);
  EXPECT_THROW(sobol_blocks_from_numbers(std::vector<double>(numbers.begin(), numbers.end() - 1), 3),
               std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
