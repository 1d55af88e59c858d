// Tests of the exact propagator x(t + h) = exp(A h) x(t) (include/liftdyn/exact_propagator.hpp).
#include "liftdyn/shiplift/exact_propagator.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "support/lti_test_systems.hpp"

namespace liftdyn {
namespace {

// exp(A h) is exact up to rounding: a few hundred ulps over thousands of steps.
constexpr double kRoundingTolerance = 1e-10;

TEST(ExactPropagator, MatchesClosedFormOnEveryGridPoint) {
  const LtiProblem problem = test::oscillator_problem(100.0, 0.05);
  long samples = 0;
  double worst = 0.0;
  const LtiResult result = propagate_exact(problem, {}, [&](double t, const StateVector& x) {
    worst = std::max(worst, (x - test::oscillator_solution(t, test::oscillator_q0())).cwiseAbs().maxCoeff());
    ++samples;
    return true;
  });
  ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
  EXPECT_EQ(samples, 2001);  // t = 0, 0.05, ..., 100
  EXPECT_DOUBLE_EQ(result.summary.t_final, 100.0);
  EXPECT_EQ(result.summary.rhs_evaluations, 0);
  EXPECT_LT(worst, kRoundingTolerance);
}

TEST(ExactPropagator, LastShorterStepReachesEndTime) {
  LtiProblem problem = test::oscillator_problem(1.05, 0.0);
  ExactPropagatorOptions options;
  options.step = 0.1;  // ten full steps and one of 0.05 s
  const LtiResult result = propagate_exact(problem, options);
  ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess);
  EXPECT_EQ(result.summary.steps, 11);
  EXPECT_LT((result.x_final - test::oscillator_solution(1.05, test::oscillator_q0())).cwiseAbs().maxCoeff(),
            kRoundingTolerance);
}

TEST(ExactPropagator, StopsAtThreshold) {
  const LtiProblem problem = test::cosh_threshold_problem();
  ExactPropagatorOptions options;
  options.step = 0.01;
  const LtiResult result = propagate_exact(problem, options);
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kStopped) << result.summary.message;
  // The first step end past the crossing: within one step after acosh(10).
  EXPECT_GE(result.summary.t_final, std::acosh(10.0));
  EXPECT_LE(result.summary.t_final, std::acosh(10.0) + options.step);
}

TEST(ExactPropagator, NonFiniteStateIsReported) {
  LtiProblem problem = test::oscillator_problem(1.0, 0.0);
  problem.x0(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(propagate_exact(problem, {}).summary.status, numerics::IntegrationStatus::kNonFiniteState);
  // exp(A h) overflows for a huge unstable rate.
  LtiProblem overflow = test::oscillator_problem(10.0, 0.0);
  overflow.A(0, 0) = 1e4;
  const LtiResult result = propagate_exact(overflow, {});
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kOverflow) << result.summary.message;
}

TEST(ExactPropagator, CallerMistakesThrow) {
  ExactPropagatorOptions bad;
  bad.step = 0.0;
  EXPECT_THROW(propagate_exact(test::oscillator_problem(1.0, 0.0), bad), std::invalid_argument);
  try {
    propagate_exact(test::oscillator_problem(-1.0, 0.0), {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t_end must be finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liftdyn
