// Coverage of every 95 % interval that `uncertainty` prints: many seeds at a small N against a large
// reference run, on the example spec (data/uncertainty_example.csv) and a heavy-tailed spec (C and t1
// truncated near 0), and of the Sobol intervals on both. Each statistic's coverage must lie within the
// binomial band (3.29 standard deviations, 99.9 %) of its level: 0.95 for the bootstrap intervals,
// and the exact coverage the ranks or the Clopper-Pearson ends give for the distribution-free ones.
// A Sobol index may have no interval (its status says the rows are too few for its tails): its
// printed intervals must then miss in at most the band of 5 % of the seeds, and where it has one in at
// least half of the seeds, those must cover at the level.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/shiplift/global_sensitivity.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

constexpr std::uint64_t kSmall = 200;
constexpr int kSeeds = 400;
constexpr double kNRequired = 1.9;
// The Sobol seeds: 400 (the bands below are +-3.3 % of the seeds at 95 %); 100 under the sanitizers,
// whose 10x slower model calls would make the two Sobol cases a few minutes.
#ifdef LIFTDYN_SANITIZE_BUILD
constexpr int kSobolSeeds = 100;
#else
constexpr int kSobolSeeds = 400;
#endif

std::vector<UncertainInput> example_spec() {
  return read_uncertainty_spec(std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv");
}

/// The example spec with C ~ N(1.5e9, 1.5e9) on [1e8, inf) and t1 ~ N(2, 2) on [1e-3, inf): a_cr has
/// a long right tail (kurtosis about 6) from the small C.
std::vector<UncertainInput> heavy_spec() {
  std::vector<UncertainInput> inputs = example_spec();
  for (UncertainInput& in : inputs) {
    if (in.input == model_input_index("C"))
      in.distribution = numerics::Distribution::normal(1.5e9, 1.5e9).truncated(1e8, INFINITY);
    if (in.input == model_input_index("t1"))
      in.distribution = numerics::Distribution::normal(2.0, 2.0).truncated(1e-3, INFINITY);
  }
  return inputs;
}

UncertaintySummary run(const std::vector<UncertainInput>& inputs, std::uint64_t samples, std::uint64_t seed,
                       int threads = 1) {
  const UncertaintyProblem problem =
      make_uncertainty_problem(test::goupitan(), inputs, UncertaintyCriterion::kStatic, ModelVariant::kEq12,
                               samples, seed, kNRequired);
  return summarize_uncertainty(problem,
                               run_uncertainty_chunks(problem, 0, uncertainty_chunk_count(problem), threads));
}

bool covers(const Estimate& e, double truth) {
  return (!e.lower || *e.lower <= truth) && (!e.upper || truth <= *e.upper);
}

/// hits of `seeds` trials within 3.29 binomial standard deviations of the level.
void expect_within_band(const char* what, int hits, double level) {
  const double expected = level * kSeeds, sd = std::sqrt(kSeeds * level * (1.0 - level));
  std::cout << what << ": " << hits << " of " << kSeeds << " cover (level " << level << ")\n";
  EXPECT_NEAR(hits, expected, 3.29 * sd + 1.0)
      << what << ": " << hits << " of " << kSeeds << " cover, level " << level;
}

/// Exact coverage of the order-statistic interval of quantile p from n values (continuous a_cr).
double quantile_coverage(double p, std::uint64_t n) {
  const numerics::QuantileRanks r = numerics::quantile_ranks(p, n);
  const double below_lower = r.lower ? numerics::binomial_cdf(*r.lower - 1, n, p) : 0.0;
  const double to_upper = r.upper ? numerics::binomial_cdf(*r.upper - 1, n, p) : 1.0;
  return to_upper - below_lower;
}

/// Exact coverage of the Clopper-Pearson interval at proportion p from n trials.
double proportion_coverage(double p, std::uint64_t n) {
  double c = 0.0;
  for (std::uint64_t k = 0; k <= n; ++k) {
    const numerics::BinomialInterval i = numerics::clopper_pearson(k, n);
    if (*i.lower <= p && p <= *i.upper)
      c += numerics::binomial_cdf(k, n, p) - (k > 0 ? numerics::binomial_cdf(k - 1, n, p) : 0.0);
  }
  return c;
}

void check_coverage(const std::vector<UncertainInput>& inputs) {
  const UncertaintySummary ref = run(inputs, 2'000'000, 987654321, 2);
  ASSERT_EQ(ref.found, ref.samples);
  int mean = 0, sd = 0, below = 0, quantile[5] = {};
  for (int s = 0; s < kSeeds; ++s) {
    const UncertaintySummary r = run(inputs, kSmall, 1000 + s);
    ASSERT_EQ(r.found, kSmall);
    ASSERT_EQ(r.mean.status, "ok");
    mean += covers(r.mean, *ref.mean.value);
    sd += covers(r.sd, *ref.sd.value);
    below += covers(r.p_below_required, *ref.p_below_required.value);
    for (int q = 0; q < 5; ++q) quantile[q] += covers(r.quantiles[q].a_cr, *ref.quantiles[q].a_cr.value);
  }
  expect_within_band("mean", mean, 0.95);
  expect_within_band("sd", sd, 0.95);
  expect_within_band("p_below_required", below, proportion_coverage(*ref.p_below_required.value, kSmall));
  for (int q = 0; q < 5; ++q) {
    const double p = ref.quantiles[q].probability;
    expect_within_band(("q" + std::to_string(p)).c_str(), quantile[q], quantile_coverage(p, kSmall));
  }
}

numerics::SobolResult sobol(const std::vector<UncertainInput>& inputs, std::uint64_t rows, std::uint64_t seed,
                            int bootstrap) {
  const UncertaintyProblem problem = make_uncertainty_problem(
      test::goupitan(), inputs, UncertaintyCriterion::kStatic, ModelVariant::kEq12, rows, seed, kNRequired);
  const numerics::SobolPlan plan = sobol_plan(problem, bootstrap);
  return numerics::sobol_indices(plan,
                                 run_sobol_blocks(problem, plan, 0, numerics::sobol_block_count(rows), 1));
}

/// Sobol bootstrap-t intervals at N = 200 rows against a run of 2e5 rows, for every index that is not
/// exactly 0 (inputs a_cr does not depend on have S1 = ST = 0 in every row and replicate). Returns, per
/// index (S1 then ST of each input), the seeds where an interval was printed.
std::vector<int> check_sobol_coverage(const std::vector<UncertainInput>& inputs) {
  const numerics::SobolResult ref = sobol(inputs, 200'000, 987654321, 10);
  EXPECT_TRUE(ref.ok());
  const std::size_t k = inputs.size();
  std::vector<int> printed(2 * k, 0), covered(2 * k, 0);
  for (int s = 0; s < kSobolSeeds; ++s) {
    const numerics::SobolResult r = sobol(inputs, kSmall, 1000 + s, 1000);
    EXPECT_TRUE(r.ok());
    for (std::size_t j = 0; j < 2 * k; ++j) {
      const numerics::SobolIndex& e = j < k ? r.first[j] : r.total[j - k];
      const double truth = j < k ? ref.first[j].estimate : ref.total[j - k].estimate;
      EXPECT_EQ(e.lower.has_value(), e.status == "ok") << e.status;
      if (!e.lower) continue;
      ++printed[j];
      covered[j] += *e.lower <= truth && truth <= *e.upper;
    }
  }
  const double band = 3.29 * std::sqrt(kSobolSeeds * 0.05 * 0.95) + 1.0;
  for (std::size_t j = 0; j < 2 * k; ++j) {
    const std::size_t i = j % k;
    if (ref.total[i].estimate == 0.0) continue;
    const std::string name = std::string(j < k ? "S1 " : "ST ") + model_input_name(inputs[i].input);
    std::cout << name << ": printed in " << printed[j] << " of " << kSobolSeeds << " seeds, " << covered[j]
              << " cover\n";
    EXPECT_LE(printed[j] - covered[j], 0.05 * kSobolSeeds + band) << name << ": printed intervals that miss";
    if (2 * printed[j] < kSobolSeeds) continue;
    const double expected = 0.95 * printed[j], sd = std::sqrt(printed[j] * 0.95 * 0.05);
    EXPECT_NEAR(covered[j], expected, 3.29 * sd + 1.0) << name << ": " << covered[j] << " of " << printed[j];
  }
  return printed;
}

TEST(UncertaintyCoverage, ExampleSpecEveryIntervalCoversAtItsLevel) { check_coverage(example_spec()); }

TEST(UncertaintyCoverage, HeavyTailedSpecEveryIntervalCoversAtItsLevel) { check_coverage(heavy_spec()); }

TEST(UncertaintyCoverage, SobolIntervalsOfTheExampleSpecCoverAtTheNominalLevel) {
  const std::vector<int> printed = check_sobol_coverage(example_spec());
  // Light tails: an interval in (nearly) every seed.
  for (const int p : printed) EXPECT_GE(p, 0.95 * kSobolSeeds);
}

TEST(UncertaintyCoverage, SobolIntervalsOfTheHeavyTailedSpecCoverOrSayTheRowsAreTooFew) {
  const std::vector<UncertainInput> inputs = heavy_spec();
  const std::vector<int> printed = check_sobol_coverage(inputs);
  // ST of R and t1 carry most of their variance in rows rarer than 1 in 200 (docs/uncertainty.md):
  // at N = 200 their tail diagnostic withholds the interval in most seeds.
  const std::size_t k = inputs.size();
  for (std::size_t i = 0; i < k; ++i) {
    const std::string name = model_input_name(inputs[i].input);
    if (name == "R" || name == "t1") {
      EXPECT_LT(printed[k + i], kSobolSeeds / 10) << "ST " << name;
    }
  }
}

}  // namespace
}  // namespace liftdyn
