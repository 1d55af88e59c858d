#include "liftdyn/shiplift/uncertainty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"
#include "support/progress_recorder.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

UncertaintyProblem problem_with(std::vector<UncertainInput> inputs, std::uint64_t samples,
                                double n_required = 1.9) {
  return make_uncertainty_problem(test::goupitan(), std::move(inputs), UncertaintyCriterion::kStatic,
                                  ModelVariant::kEq12, samples, 11, n_required);
}

UncertaintySummary run_all(const UncertaintyProblem& problem, int threads) {
  return summarize_uncertainty(problem,
                               run_uncertainty_chunks(problem, 0, uncertainty_chunk_count(problem), threads));
}

void expect_inside(const Estimate& e, double exact) {
  ASSERT_TRUE(e.value && e.lower && e.upper);
  EXPECT_LE(*e.lower, exact);
  EXPECT_GE(*e.upper, exact);
}

// The statistics table: mean, sd, each quantile by name, then the probabilities with their counts;
// an a_cr statistic rests on the found samples and has no count.
TEST(Uncertainty, StatisticsRowsNameEachEstimateAndItsSamples) {
  const UncertaintyProblem problem =
      problem_with({{model_input_index("Cs"), numerics::Distribution::uniform(4.0e9, 5.5e9)}}, 300);
  const UncertaintySummary s = run_all(problem, 1);
  const std::vector<UncertaintyStatistic> rows = uncertainty_statistics(s);
  std::vector<std::string> names;
  for (const UncertaintyStatistic& r : rows) names.push_back(r.statistic);
  const std::vector<std::string> expected = {"mean_a_cr", "sd_a_cr",    "q01_a_cr",
                                             "q05_a_cr",  "q50_a_cr",   "q95_a_cr",
                                             "q99_a_cr",  "p_unstable", "p_below_required"};
  ASSERT_EQ(names, expected);
  auto get = [&](std::size_t i, const char* name) {
    return find_field<UncertaintyStatistic>(name).get(rows[i]);
  };
  EXPECT_EQ(get(0, "value"), field_number(s.mean.value));
  EXPECT_EQ(get(0, "samples"), FieldValue(static_cast<std::int64_t>(s.found)));
  EXPECT_EQ(get(0, "count"), FieldValue());
  EXPECT_EQ(get(2, "ci95_lower"), FieldValue());  // q01 of 300 samples: no lower end, the status says why
  EXPECT_EQ(get(2, "status"), FieldValue(s.quantiles[0].a_cr.status));
  EXPECT_NE(s.quantiles[0].a_cr.status, "ok");
  EXPECT_EQ(get(8, "value"), field_number(s.p_below_required.value));
  EXPECT_EQ(get(8, "samples"), FieldValue(static_cast<std::int64_t>(s.decided)));
  EXPECT_EQ(get(8, "count"), FieldValue(static_cast<std::int64_t>(s.below_required)));
  EXPECT_EQ(get(7, "count"), FieldValue(static_cast<std::int64_t>(s.unstable_at_a0)));
  const HistogramBin& bin = s.histogram.front();
  EXPECT_EQ(field_values(bin),
            (std::vector<FieldValue>{bin.lower, bin.upper, static_cast<std::int64_t>(bin.count)}));
}

TEST(Uncertainty, MeanQuantilesAndProbabilitiesMatchClosedForms) {
  // Cs ~ U(lo, hi) alone: a_cr = c sqrt(Cs), so E[a_cr] = c (2/3) (hi^1.5 - lo^1.5) / (hi - lo) and the
  // q-quantile is c sqrt(lo + q (hi - lo)). a0 ~ N(mu, sd): P(a0 <= a_cr) is Phi((a_cr - mu) / sd) averaged.
  const double lo = 4.0e9, hi = 5.5e9;
  const UncertaintyProblem problem =
      problem_with({{model_input_index("Cs"), numerics::Distribution::uniform(lo, hi)}}, 200000);
  const UncertaintySummary s = run_all(problem, 2);
  ModelInputs<double> x = model_inputs(test::goupitan());
  x.Cs = 1.0;
  const double c = std::sqrt(static_critical_distance_squared(x));
  EXPECT_EQ(s.found, 200000u);
  expect_inside(s.mean, c * 2.0 / 3.0 * (std::pow(hi, 1.5) - std::pow(lo, 1.5)) / (hi - lo));
  for (const QuantileEstimate& q : s.quantiles) {
    SCOPED_TRACE(q.probability);
    expect_inside(q.a_cr, c * std::sqrt(lo + q.probability * (hi - lo)));
  }
  // a0 = 36.2 >> a_cr: never unstable; a0 / a_cr < 1.9 where a_cr > 36.2 / 1.9.
  EXPECT_EQ(s.unstable_at_a0, 0u);
  const double cs_threshold = std::pow(36.2 / 1.9 / c, 2);
  expect_inside(s.p_below_required, (hi - cs_threshold) / (hi - lo));
  std::uint64_t in_bins = s.outside_histogram;
  for (const HistogramBin& b : s.histogram) in_bins += b.count;
  EXPECT_EQ(in_bins, s.found);
  EXPECT_EQ(s.histogram.size(), 40u);
  // The tails: P(a_cr < edge) = ((edge / c)^2 - lo) / (hi - lo) for the uniform Cs, about 0.5 % each
  // (the bins span the 0.5 % and 99.5 % quantiles), within 5 binomial standard deviations.
  EXPECT_EQ(s.below_histogram + s.above_histogram, s.outside_histogram);
  const auto expect_tail = [&](std::uint64_t count, double p) {
    const double n = static_cast<double>(s.found), sd = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(static_cast<double>(count), n * p, 5.0 * sd + 1.0) << p;
  };
  expect_tail(s.below_histogram, (std::pow(s.histogram.front().lower / c, 2) - lo) / (hi - lo));
  expect_tail(s.above_histogram, (hi - std::pow(s.histogram.back().upper / c, 2)) / (hi - lo));
  EXPECT_GT(s.below_histogram, 0u);
  EXPECT_GT(s.above_histogram, 0u);
}

TEST(Uncertainty, ProbabilityOfInstabilityForAnUncertainA0) {
  const double a_cr = static_critical_distance(model_inputs(test::goupitan())).a_cr;
  const double mu = a_cr + 0.5, sd = 1.0;
  const UncertaintySummary s =
      run_all(problem_with({{model_input_index("a0"), numerics::Distribution::normal(mu, sd)}}, 100000), 1);
  expect_inside(s.p_unstable, numerics::normal_cdf((a_cr - mu) / sd));
  EXPECT_EQ(s.decided, 100000u);
}

TEST(Uncertainty, BitIdenticalForAnyThreadsAndChunkRanges) {
  const auto inputs = std::vector<UncertainInput>{
      {model_input_index("K"), numerics::Distribution::lognormal(3e7, 0.1)},
      {model_input_index("C"), numerics::Distribution::normal(1.5e9, 1.5e8)},
      {model_input_index("t1"), numerics::Distribution::triangular(1.0, 2.0, 3.0)}};
  const UncertaintyProblem problem = problem_with(inputs, 5 * kMaxUncertaintyChunks + 123);
  ASSERT_EQ(uncertainty_chunk_count(problem), kMaxUncertaintyChunks);
  const UncertaintySummary one = run_all(problem, 1);
  UncertaintyPartial split = run_uncertainty_chunks(problem, 0, 1000, 2);
  split.merge(run_uncertainty_chunks(problem, 1000, 1001, 1));
  split.merge(run_uncertainty_chunks(problem, 1001, kMaxUncertaintyChunks, 3));
  const UncertaintySummary other = summarize_uncertainty(problem, split);
  EXPECT_EQ(*one.mean.value, *other.mean.value);
  EXPECT_EQ(*one.sd.value, *other.sd.value);
  EXPECT_EQ(*one.sd.upper, *other.sd.upper);  // the bootstrap too
  EXPECT_EQ(*one.mean.lower, *other.mean.lower);
  EXPECT_EQ(*one.quantiles[1].a_cr.value, *other.quantiles[1].a_cr.value);
  EXPECT_EQ(*one.quantiles[1].a_cr.upper, *other.quantiles[1].a_cr.upper);
  // The chunks tile the samples: [c N / C, (c + 1) N / C).
  EXPECT_EQ(uncertainty_chunk_samples(problem, 0).first, 0u);
  EXPECT_EQ(uncertainty_chunk_samples(problem, kMaxUncertaintyChunks - 1).second, problem.samples);
  EXPECT_EQ(uncertainty_chunk_samples(problem, 7).second, uncertainty_chunk_samples(problem, 8).first);
  EXPECT_EQ(one.below_required, other.below_required);
  // A sample's inputs depend on (seed, index) only.
  EXPECT_EQ(sample_inputs(problem, 77).K, sample_inputs(problem, 77).K);
  EXPECT_NE(sample_inputs(problem, 77).K, sample_inputs(problem, 78).K);
  EXPECT_THROW(split.merge(run_uncertainty_chunks(problem, 0, 1, 1)), std::invalid_argument);
}

TEST(Uncertainty, QuantileEndsWithoutARankAreEmptyAndSaySoNeverClamped) {
  // 200 samples: X_(1) exceeds the 1 % quantile with probability 0.99^200 = 0.13 > 0.025, so no order
  // statistic is a 97.5 % lower bound for it (and none an upper bound for the 99 % quantile).
  const UncertaintySummary s = run_all(
      problem_with({{model_input_index("Cs"), numerics::Distribution::uniform(4.0e9, 5.5e9)}}, 200), 1);
  const Estimate& q01 = s.quantiles.front().a_cr;
  const Estimate& q99 = s.quantiles.back().a_cr;
  ASSERT_TRUE(q01.value && q01.upper && q99.value && q99.lower);
  EXPECT_FALSE(q01.lower);
  EXPECT_FALSE(q99.upper);
  EXPECT_NE(q01.status.find("too few samples for the lower end (needs 368 found)"), std::string::npos)
      << q01.status;
  EXPECT_NE(q99.status.find("too few samples for the upper end (needs 368 found)"), std::string::npos)
      << q99.status;
  // The median's ends are X_(86) and X_(115) rounded out to their bins: they bracket the point value.
  const Estimate& q50 = s.quantiles[2].a_cr;
  EXPECT_EQ(q50.status, "ok");
  EXPECT_LT(*q50.lower, *q50.value);
  EXPECT_GT(*q50.upper, *q50.value);
}

TEST(Uncertainty, FailedSamplesAreCountedByReasonWithTheFirstOneDescribed) {
  // A nominal lift with t2 = 0 and only K uncertain: every sample fails with the same reason.
  LiftParameters nominal = test::goupitan();
  nominal.t2 = 0.0;
  const UncertaintyProblem problem = make_uncertainty_problem(
      nominal, {{model_input_index("K"), numerics::Distribution::lognormal(3e7, 0.05)}},
      UncertaintyCriterion::kStatic, ModelVariant::kEq12, 50, 3, 1.0);
  const UncertaintySummary s = run_all(problem, 2);
  EXPECT_EQ(s.failed, 50u);
  EXPECT_EQ(s.failures[static_cast<int>(SampleFailure::kDegenerate)], 50u);
  EXPECT_EQ(s.first_failed, 0u);
  EXPECT_EQ(s.decided, 0u);
  EXPECT_FALSE(s.mean.value);
  EXPECT_EQ(s.mean.status, "no sample has an a_cr");
  const std::string why = describe_sample_failure(problem, s.first_failed);
  EXPECT_NE(why.find("sample 0: t1 = 0 or t2 = 0"), std::string::npos) << why;
  EXPECT_EQ(uncertainty_failure_message(problem, s), "50 of 50 samples failed (t1 = 0 or t2 = 0: 50; first " +
                                                         why + "); they are excluded from every estimate");
  // The counts' fields: the outcomes, the failures by reason (each its own kind), then the samples
  // outside the histogram, below it and above it.
  auto get = [&](const char* name) { return find_field<UncertaintySummary>(name).get(s); };
  EXPECT_EQ(get("outcomes.failed"), FieldValue(std::int64_t{50}));
  EXPECT_EQ(get("outcomes.found"), FieldValue(std::int64_t{0}));
  EXPECT_EQ(get("failures.t1_or_t2_zero"), FieldValue(std::int64_t{50}));
  UncertaintySummary counts;
  for (int k = 0; k < kSampleFailureKinds; ++k) counts.failures[k] = 10u + static_cast<std::uint64_t>(k);
  counts.outside_histogram = 7;
  counts.below_histogram = 3;
  counts.above_histogram = 4;
  const std::vector<FieldValue> values = field_values(counts);
  ASSERT_EQ(values.size(), 11u);
  const std::vector<FieldValue> by_kind(values.begin() + 4, values.begin() + 8);
  EXPECT_EQ(by_kind, (std::vector<FieldValue>{std::int64_t{10}, std::int64_t{11}, std::int64_t{12},
                                              std::int64_t{13}}));
  EXPECT_EQ(get("outside_histogram"), FieldValue(std::int64_t{0}));
  EXPECT_EQ(std::vector<FieldValue>(values.begin() + 8, values.end()),
            (std::vector<FieldValue>{std::int64_t{7}, std::int64_t{3}, std::int64_t{4}}));
}

TEST(Uncertainty, NoFailureMessageWithoutAFailedSample) {
  const UncertaintyProblem problem =
      problem_with({{model_input_index("Cs"), numerics::Distribution::uniform(4.0e9, 5.5e9)}}, 100);
  EXPECT_EQ(uncertainty_failure_message(problem, run_all(problem, 1)), "");
}

TEST(Uncertainty, RejectsBadProblems) {
  const UncertainInput k{model_input_index("K"), numerics::Distribution::normal(3e7, 1e6)};
  EXPECT_THROW(problem_with({k, k}, 10), std::invalid_argument);
  EXPECT_THROW(problem_with({k}, 0), std::invalid_argument);
  EXPECT_THROW(problem_with({k}, 10, -1.0), std::invalid_argument);
  EXPECT_THROW(parse_enum<UncertaintyCriterion>("time"), std::invalid_argument);
  // Truncation to the valid range: a normal K far into the negative keeps every sample > 0.
  const UncertaintyProblem p =
      problem_with({{model_input_index("K"), numerics::Distribution::normal(1e6, 5e6)}}, 2000);
  for (std::uint64_t j = 0; j < 2000; ++j) ASSERT_GT(sample_inputs(p, j).K, 0.0);
}

TEST(Uncertainty, ProgressCountsTheSamplesAndChangesNoBitWhateverTheCriterion) {
  const auto inputs =
      std::vector<UncertainInput>{{model_input_index("K"), numerics::Distribution::lognormal(3e7, 0.1)},
                                  {model_input_index("gamma3"), numerics::Distribution::uniform(1e4, 1e6)}};
  for (const auto criterion :
       {UncertaintyCriterion::kStatic, UncertaintyCriterion::kEigen, UncertaintyCriterion::kEq18}) {
    SCOPED_TRACE(enum_name(criterion));
    const UncertaintyProblem problem =
        make_uncertainty_problem(test::goupitan(), inputs, criterion, ModelVariant::kEq12, 3000, 4, 1.5);
    const std::uint64_t first = 100, end = uncertainty_chunk_count(problem);
    const UncertaintyPartial plain = run_uncertainty_chunks(problem, first, end, 2);
    test::ProgressRecorder recorder(problem.samples - uncertainty_chunk_samples(problem, first).first);
    const UncertaintyPartial reported = run_uncertainty_chunks(problem, first, end, 2, recorder.progress());
    recorder.expect_complete_run();
    EXPECT_EQ(plain.histogram, reported.histogram);
    ASSERT_EQ(plain.chunks.size(), reported.chunks.size());
    for (std::size_t c = 0; c < plain.chunks.size(); ++c) {
      ASSERT_EQ(std::memcmp(&plain.chunks[c], &reported.chunks[c], sizeof(UncertaintyChunkSums)), 0) << c;
    }
  }
}

struct Stop {};

TEST(Uncertainty, AProgressCallbackThatThrowsStopsTheRun) {
  const UncertaintyProblem problem = problem_with(
      {{model_input_index("K"), numerics::Distribution::lognormal(3e7, 0.1)}}, 100 * kMaxUncertaintyChunks);
  numerics::Progress progress;
  progress.interval = std::chrono::nanoseconds(0);
  std::uint64_t last = 0;
  progress.report = [&](std::uint64_t d, std::uint64_t) {
    last = d;
    if (d > 0) throw Stop{};
  };
  EXPECT_THROW(run_uncertainty_chunks(problem, 0, kMaxUncertaintyChunks, 2, progress), Stop);
  EXPECT_GT(last, 0u);
  EXPECT_LT(last, problem.samples / 2);
}

}  // namespace
}  // namespace liftdyn
