// Tests of the exact propagator x(t + h) = exp(A h) x(t) (include/liftdyn/exact_propagator.hpp) that only
// it has: the last shorter step, the overflow of exp(A h), its options. The contract shared with the
// other integrators is the typed suite of integrator_test.cpp.
#include "liftdyn/shiplift/exact_propagator.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "support/lti_test_systems.hpp"

namespace liftdyn {
namespace {

// exp(A h) is exact up to rounding: a few hundred ulps over thousands of steps.
constexpr double kRoundingTolerance = 1e-10;

TEST(ExactPropagator, LastShorterStepReachesEndTime) {
  LtiProblem problem = test::oscillator_problem(1.05, 0.0);
  ExactPropagatorOptions options;
  options.step = 0.1;  // ten full steps and one of 0.05 s
  const LtiResult result = propagate_exact(problem, options);
  ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess);
  EXPECT_EQ(result.summary.steps, 11);
  EXPECT_EQ(result.summary.rhs_evaluations, 0);  // no A x: only the products exp(A h) x
  EXPECT_LT((result.x_final - test::oscillator_solution(1.05, test::oscillator_q0())).cwiseAbs().maxCoeff(),
            kRoundingTolerance);
}

TEST(ExactPropagator, OverflowOfThePropagatorIsReported) {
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
