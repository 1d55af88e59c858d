// Tests of the LTI problem description (include/liftdyn/lti_problem.hpp) and the shared integration
// summary (include/liftdyn/integration_summary.hpp).
#include "liftdyn/lti_problem.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace liftdyn {
namespace {

TEST(LtiProblem, GridCoversZeroToEndTime) {
  EXPECT_EQ(grid_size(500.0, 0.1), 5001);  // 500 / 0.1 rounds to 4999.999...; the slack keeps t_end
  EXPECT_EQ(grid_time(5000, 500.0, 0.1), 500.0);
  EXPECT_EQ(grid_size(1.05, 0.1), 11);  // t = 0 .. 1.0; t_end = 1.05 is not on the grid
  EXPECT_DOUBLE_EQ(grid_time(10, 1.05, 0.1), 1.0);
  EXPECT_EQ(grid_size(0.0, 0.1), 1);
}

TEST(LtiProblem, StopNormUsesTheWeights) {
  LtiProblem problem;
  problem.stop_weights = StateVector::Zero();
  problem.stop_weights(1) = 4.0;
  StateVector x = StateVector::Ones();
  x(1) = 3.0;
  EXPECT_DOUBLE_EQ(problem.stop_norm(x), 6.0);  // sqrt(4 * 3^2)
}

TEST(LtiProblem, ValidateNamesCallerAndField) {
  LtiProblem problem;
  problem.t_end = 1.0;
  EXPECT_NO_THROW(problem.validate("f"));
  problem.stop_threshold = 0.0;
  try {
    problem.validate("my_integrator");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("my_integrator: stop_threshold must be > 0, got 0"),
              std::string::npos)
        << e.what();
  }
  problem.stop_threshold = 1.0;
  problem.A(3, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(problem.validate("f"), std::invalid_argument);
  problem.A.setZero();
  problem.stop_weights(0) = -1.0;
  EXPECT_THROW(problem.validate("f"), std::invalid_argument);
}

TEST(IntegrationSummary, FailedMeansTheIntegratorCouldNotGoOn) {
  IntegrationSummary summary;
  EXPECT_FALSE(summary.failed());
  summary.status = IntegrationStatus::kStopped;
  EXPECT_FALSE(summary.failed());
  for (IntegrationStatus status : {IntegrationStatus::kStepSizeUnderflow, IntegrationStatus::kMaxSteps,
                                   IntegrationStatus::kNonFiniteState, IntegrationStatus::kSolverFailure}) {
    summary.status = status;
    EXPECT_TRUE(summary.failed()) << integration_status_name(status);
  }
  EXPECT_STREQ(integration_status_name(IntegrationStatus::kSolverFailure), "solver-failure");
  EXPECT_STREQ(integration_status_name(IntegrationStatus::kMaxSteps), "max-steps");
}

}  // namespace
}  // namespace liftdyn
