// Tests of the CVODE wrapper (include/liftdyn/cvode_integrator.hpp) that only CVODE has: its linear
// solver, its flags, max_steps over the whole run. The contract shared with the other integrators
// (observer, non-finite start, step limit, threshold, accuracy, tolerance, order) is the typed suite
// of integrator_test.cpp, run for Adams and BDF.
#include "liftdyn/shiplift/cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "liftdyn/numerics/rk45.hpp"
#include "liftdyn/shiplift/exact_propagator.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/simulation.hpp"
#include "support/lti_test_systems.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

// The Adams configuration (cvode_integrator.hpp): fixed-point iteration, no linear solver, about two
// evaluations of A x per step. One 500 s run of GouPitan2 at a0 from the paper's disturbance (the run
// of BM_Run500s) against the exact propagator on the 1 s grid of the divergence rule.
TEST(Cvode, AdamsLiftRunSolvesNoLinearSystemAndMatchesTheExactPropagator) {
  const LiftParameters p = test::goupitan();
  LtiProblem problem;
  problem.A = state_matrix(p, p.a0);
  problem.x0 = paper_initial_state();  // |x0| = 4.2e-3 (0.24 deg)
  problem.t_end = kPaperSimulationTime;
  problem.output_step = 1.0;
  std::vector<StateVector> exact;
  const LtiResult reference = propagate_exact(problem, {}, [&](double, const StateVector& x) {
    exact.push_back(x);
    return true;
  });
  ASSERT_EQ(reference.summary.status, numerics::IntegrationStatus::kSuccess) << reference.summary.message;
  std::size_t k = 0;
  double worst = 0.0;
  const LtiResult run = cvode_integrate(problem, CvodeOptions{}, [&](double, const StateVector& x) {
    if (k < exact.size()) worst = std::max(worst, (x - exact[k]).cwiseAbs().maxCoeff());
    ++k;
    return true;
  });
  ASSERT_EQ(run.summary.status, numerics::IntegrationStatus::kSuccess) << run.summary.message;
  EXPECT_EQ(k, exact.size());
  EXPECT_EQ(run.summary.linear_solver_setups, 0);
  // Measured 1.93 evaluations per step and 13 635 steps: h |lambda_max| ~ 0.66 (18.1 rad/s), the
  // stability limit of the Adams corrector's fixed-point iteration, not the tolerances.
  EXPECT_LT(static_cast<double>(run.summary.rhs_evaluations), 2.1 * static_cast<double>(run.summary.steps));
  EXPECT_LT(run.summary.steps, 16'000);
  // Measured 3.1e-7 (RK45 at the same rtol 1e-6, atol 1e-9: 1.3e-7).
  constexpr double kGridError = 1e-6;
  EXPECT_LT(worst, kGridError);
  EXPECT_LT((run.x_final - reference.x_final).cwiseAbs().maxCoeff(), kGridError);
}

TEST(Cvode, BdfSolvesNewtonSystemsWithTheDenseSolver) {
  CvodeOptions options;
  options.method = CvodeMethod::kBdf;
  const LtiResult result = cvode_integrate(test::oscillator_problem(30.0, 0.5), options);
  ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
  EXPECT_GT(result.summary.linear_solver_setups, 0);
  EXPECT_LT(result.summary.linear_solver_setups, result.summary.steps);  // I - gamma A is reused
}

// The step limit's status, silence and counts are in the conformance suite (integrator_test.cpp); the
// message names CVODE's own flag.
TEST(Cvode, TooFewStepsNamesCvodesFlag) {
  CvodeOptions options;
  options.max_steps = 5;
  const LtiResult result = cvode_integrate(test::oscillator_problem(100.0, 0.0), options);
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kMaxSteps);
  EXPECT_NE(result.summary.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << result.summary.message;
}

TEST(Cvode, TooMuchAccuracyIsASolverFailure) {
  CvodeOptions options;
  options.rtol = 0.0;
  options.atol = 1e-300;  // below what double precision can deliver: CV_TOO_MUCH_ACC
  testing::internal::CaptureStderr();
  const LtiResult result = cvode_integrate(test::oscillator_problem(10.0, 0.0), options);
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kSolverFailure) << result.summary.message;
  EXPECT_NE(result.summary.message.find("CVODE"), std::string::npos);
}

// max_steps bounds the whole run, as for RK45 (StepControl), not each output interval: the 1 s grid of
// GouPitan2 needs about 27 Adams steps an interval, so 100 steps end the run after a few seconds.
TEST(Cvode, MaxStepsBoundsTheWholeRunNotEachOutputInterval) {
  const LiftParameters p = test::goupitan();
  LtiProblem problem;
  problem.A = state_matrix(p, p.a0);
  problem.x0 = paper_initial_state();
  problem.t_end = kPaperSimulationTime;
  problem.output_step = 1.0;
  CvodeOptions options;
  options.max_steps = 100;
  const LtiResult run = cvode_integrate(problem, options, [](double, const StateVector&) { return true; });
  EXPECT_EQ(run.summary.status, numerics::IntegrationStatus::kMaxSteps) << run.summary.message;
  EXPECT_LE(run.summary.steps, 100);
  EXPECT_LT(run.summary.t_final, 20.0);
}

TEST(Cvode, OptionsAndNamesAreChecked) {
  CvodeOptions bad;
  bad.atol = -1.0;
  try {
    bad.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("atol"), std::string::npos) << e.what();
  }
  // "No limit" is infinity, as for Rk45Options; 0 is no longer a hidden "no limit".
  EXPECT_EQ(CvodeOptions{}.max_step, std::numeric_limits<double>::infinity());
  EXPECT_EQ(CvodeOptions{}.max_step, numerics::Rk45Options{}.max_step);
  bad = CvodeOptions{};
  bad.max_step = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_EQ(parse_enum<CvodeMethod>("adams"), CvodeMethod::kAdams);
  EXPECT_STREQ(enum_name(CvodeMethod::kBdf), "bdf");
  EXPECT_THROW(parse_enum<CvodeMethod>("rk4"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
