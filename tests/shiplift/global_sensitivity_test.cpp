#include "liftdyn/shiplift/global_sensitivity.hpp"

#include <gtest/gtest.h>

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
  ASSERT_TRUE(r.ok);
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

}  // namespace
}  // namespace liftdyn
