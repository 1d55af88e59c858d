#include "liftdyn/shiplift/global_sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "support/progress_recorder.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(GlobalSensitivity, InputsTheCriticalDistanceIgnoresHaveZeroIndicesAndBlocksAreRankInvariant) {
  // a_cr (static) does not depend on t2; with Cs alone uncertain besides it, S1(Cs) = ST(Cs) = 1.
  const UncertaintyProblem problem =
      make_uncertainty_problem(test::goupitan(),
                               {{model_input_index("Cs"), numerics::Distribution::normal(4.77e9, 2e8)},
                                {model_input_index("t2"), numerics::Distribution::uniform(3.0, 5.0)}},
                               UncertaintyCriterion::kStatic, ModelVariant::kEq12, 4000, 5, 1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, 200);
  const auto blocks = run_sobol_blocks(problem, plan, 0, numerics::sobol_block_count(plan.samples), 2);
  const numerics::SobolResult r = numerics::sobol_indices(plan, blocks);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.first[1].estimate, 0.0);
  EXPECT_EQ(r.total[1].estimate, 0.0);
  EXPECT_NEAR(r.first[0].estimate, 1.0, 0.05);
  EXPECT_NEAR(r.total[0].estimate, 1.0, 0.01);
  // Two halves on different thread counts give the same sums as the whole.
  auto halves = run_sobol_blocks(problem, plan, 0, 100, 1);
  const auto rest = run_sobol_blocks(problem, plan, 100, numerics::sobol_block_count(plan.samples), 3);
  halves.insert(halves.end(), rest.begin(), rest.end());
  EXPECT_EQ(numerics::sobol_indices(plan, halves).first[0].upper, r.first[0].upper);
  EXPECT_THROW(run_sobol_blocks(problem, plan, 0, 1000, 1), std::invalid_argument);
}

TEST(GlobalSensitivity, ARoundingLevelVarianceIsNotResolvedAndGivesNoIndices) {
  // R over two parts in 1e14: a_cr moves by about 2e-16 of itself, below the criteria's accuracy
  // (1e-13 relative): the indices would be rounding noise, so there are none and the status says why.
  const double r = test::goupitan().R;
  const UncertaintyProblem problem = make_uncertainty_problem(
      test::goupitan(), {{model_input_index("R"), numerics::Distribution::uniform(r, r * (1.0 + 2e-14))}},
      UncertaintyCriterion::kStatic, ModelVariant::kEq12, 500, 5, 1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, 100);
  const numerics::SobolResult result = numerics::sobol_indices(
      plan, run_sobol_blocks(problem, plan, 0, numerics::sobol_block_count(plan.samples), 1));
  EXPECT_GT(result.variance, 0.0);  // rounding gives some spread
  EXPECT_FALSE(result.ok());
  EXPECT_TRUE(result.first.empty());
  EXPECT_EQ(result.status, numerics::SobolStatus::kVarianceNotResolved);
  EXPECT_NE(result.message.find("variance not resolved"), std::string::npos) << result.message;
  // Its table row: the input's name, no estimates or intervals, the result's message as each status.
  const std::vector<SobolIndexRow> rows = sobol_index_rows(problem, result);
  ASSERT_EQ(rows.size(), 1u);
  const std::vector<FieldValue> v = field_values(rows[0]);
  const std::vector<FieldValue> expected = {std::string("R"), {}, {}, {}, result.message, {}, {}, {},
                                            result.message};
  EXPECT_EQ(v, expected);
}

// With indices, a row's fields are the input's indices and intervals as sobol_indices() gave them.
TEST(GlobalSensitivity, IndexRowsReadTheIndicesOfEachInput) {
  const UncertaintyProblem problem =
      make_uncertainty_problem(test::goupitan(),
                               {{model_input_index("Cs"), numerics::Distribution::normal(4.77e9, 2e8)},
                                {model_input_index("K"), numerics::Distribution::uniform(2.9e7, 3.1e7)}},
                               UncertaintyCriterion::kStatic, ModelVariant::kEq12, 1000, 5, 1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, 100);
  const numerics::SobolResult r = numerics::sobol_indices(
      plan, run_sobol_blocks(problem, plan, 0, numerics::sobol_block_count(plan.samples), 1));
  ASSERT_TRUE(r.ok());
  const std::vector<SobolIndexRow> rows = sobol_index_rows(problem, r);
  ASSERT_EQ(rows.size(), 2u);
  auto get = [&](std::size_t i, const char* name) { return find_field<SobolIndexRow>(name).get(rows[i]); };
  EXPECT_EQ(get(1, "parameter"), FieldValue(std::string("K")));
  EXPECT_EQ(get(1, "S1"), FieldValue(r.first[1].estimate));
  EXPECT_EQ(get(1, "S1_ci95_lower"), field_number(r.first[1].lower));
  EXPECT_EQ(get(0, "ST"), FieldValue(r.total[0].estimate));
  EXPECT_EQ(get(0, "ST_ci95_upper"), field_number(r.total[0].upper));
  EXPECT_EQ(get(0, "ST_status"), FieldValue(r.total[0].status));
  EXPECT_EQ(field_table<SobolIndexRow>().size(), 9u);
  // The scalars: rows and exclusions, the mean and variance of a_cr, the message as status.
  auto scalar = [&](const char* name) { return find_field<numerics::SobolResult>(name).get(r); };
  EXPECT_EQ(scalar("rows"), FieldValue(static_cast<std::int64_t>(r.rows)));
  EXPECT_EQ(scalar("excluded_rows"), FieldValue(static_cast<std::int64_t>(r.excluded)));
  EXPECT_EQ(scalar("mean"), FieldValue(r.mean));
  EXPECT_EQ(scalar("variance"), FieldValue(r.variance));
  EXPECT_EQ(scalar("status"), FieldValue(std::string("ok")));
}

// Without indices the mean and variance are nothing (whatever the sums held) and the status is why.
TEST(GlobalSensitivity, AResultWithoutIndicesHasNoMeanOrVariance) {
  numerics::SobolResult r;
  r.rows = 1;
  r.mean = 18.0;
  r.variance = 0.5;
  r.status = numerics::SobolStatus::kTooFewRows;
  r.message = "no variance: fewer than 2 rows with a value";
  EXPECT_EQ(field_values(r), (std::vector<FieldValue>{std::int64_t{1}, std::int64_t{0}, FieldValue(),
                                                      FieldValue(), FieldValue(r.message)}));
}

TEST(GlobalSensitivity, EvaluationCountAndTheFailureOfAStudyWithoutRows) {
  const UncertaintyProblem problem =
      make_uncertainty_problem(test::goupitan(),
                               {{model_input_index("K"), numerics::Distribution::uniform(2.9e7, 3.1e7)},
                                {model_input_index("t2"), numerics::Distribution::uniform(3.0, 5.0)}},
                               UncertaintyCriterion::kStatic, ModelVariant::kEq12, 500, 5, 1.0);
  EXPECT_EQ(sobol_model_evaluations(problem), 500u * 4u);
  numerics::SobolResult none;
  EXPECT_EQ(sobol_failure(problem, none), "all 500 rows failed: no row has an a_cr at all of its 4 points");
  none.rows = 1;
  EXPECT_EQ(sobol_failure(problem, none), "");
}

TEST(GlobalSensitivity, ProgressCountsTheRowsAndChangesNoBit) {
  const UncertaintyProblem problem =
      make_uncertainty_problem(test::goupitan(),
                               {{model_input_index("Cs"), numerics::Distribution::normal(4.77e9, 2e8)},
                                {model_input_index("K"), numerics::Distribution::lognormal(3e7, 0.1)}},
                               UncertaintyCriterion::kEigen, ModelVariant::kEq12, 300, 5, 1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, 100);
  const std::uint64_t first = 10, end = numerics::sobol_block_count(plan.samples);
  const std::uint64_t rows = plan.samples - plan.samples * first / end;  // block b starts at row b N / B
  const auto plain = run_sobol_blocks(problem, plan, first, end, 2);
  test::ProgressRecorder recorder(rows);
  numerics::Progress progress = recorder.progress();
  const auto reported = run_sobol_blocks(problem, plan, first, end, 2, progress);
  recorder.expect_complete_run();
  // Every sum of every block, as the numbers the blocks travel between processes as.
  EXPECT_EQ(numerics::sobol_block_numbers(plain), numerics::sobol_block_numbers(reported));
  // A callback that throws stops the run with its exception.
  progress.report = [](std::uint64_t d, std::uint64_t) {
    if (d > 0) throw std::runtime_error("stop");
  };
  EXPECT_THROW(run_sobol_blocks(problem, plan, first, end, 2, progress), std::runtime_error);
}

}  // namespace
}  // namespace liftdyn
