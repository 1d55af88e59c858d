// Tests of the LTI problem description (include/liftdyn/shiplift/lti_problem.hpp).
#include "liftdyn/shiplift/lti_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace liftdyn {
namespace {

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

TEST(LtiProblem, StopNormNeitherOverflowsNorStopsOnAnInfiniteThreshold) {
  LtiProblem problem;
  StateVector x = StateVector::Zero();
  x(3) = 1e200;
  x(5) = -1e200;
  EXPECT_DOUBLE_EQ(problem.stop_norm(x), std::sqrt(2.0) * 1e200);
  EXPECT_FALSE(problem.stop_reached(x));
  x(7) = std::numeric_limits<double>::max();
  x(8) = std::numeric_limits<double>::max();
  EXPECT_EQ(problem.stop_norm(x), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(problem.stop_reached(x)) << "an infinite threshold never stops a run";
  problem.stop_threshold = 1e300;
  EXPECT_TRUE(problem.stop_reached(x));
  EXPECT_EQ(problem.stop_norm(StateVector::Zero()), 0.0);
}

TEST(LtiProblem, StopOnGrowthScalesTheInitialNormAndRefusesAZeroStart) {
  LtiProblem problem;
  problem.x0(0) = 3.0;
  problem.x0(1) = 4.0;
  StateVector weights = StateVector::Zero();
  weights(0) = 1.0;
  EXPECT_DOUBLE_EQ(problem.stop_on_growth(weights, 10.0, "alpha"), 3.0);
  EXPECT_DOUBLE_EQ(problem.stop_threshold, 30.0);
  EXPECT_EQ(problem.stop_weights, weights);
  weights(0) = 0.0;
  try {
    problem.stop_on_growth(weights, 10.0, "the pitch norm");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("watches the pitch norm, which must be finite and > 0 at t = 0, got 0"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace liftdyn
