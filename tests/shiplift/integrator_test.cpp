// Tests of the common integrator interface (include/liftdyn/integrator.hpp) on the ship lift: the three
// integrators agree, the undamped lift keeps its energy, RK45 meets the closed form of the test system.
#include "liftdyn/shiplift/integrator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>

#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/simulation.hpp"
#include "support/lti_test_systems.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

IntegratorOptions tight(IntegratorKind kind) {
  IntegratorOptions options;
  options.kind = kind;
  options.rk45.rtol = options.cvode.rtol = 1e-9;
  options.rk45.atol = options.cvode.atol = 1e-12;
  return options;
}

// Sampled trajectory of the lift at a0 (paper's disturbance) for 100 s, one sample per second.
std::vector<StateVector> lift_trajectory(const LiftParameters& p, IntegratorKind kind) {
  LtiProblem problem;
  problem.A = state_matrix(p, p.a0);
  problem.x0 = paper_initial_state();
  problem.t_end = 100.0;
  problem.output_step = 1.0;
  std::vector<StateVector> samples;
  const LtiResult result = integrate_lti(problem, tight(kind), [&](double, const StateVector& x) {
    samples.push_back(x);
    return true;
  });
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
  return samples;
}

TEST(Integrator, Rk45CvodeAndExactAgreeOnTheLiftTrajectory) {
  for (bool undamped : {false, true}) {
    const LiftParameters p = undamped ? test::goupitan().undamped() : test::goupitan();
    const auto exact = lift_trajectory(p, IntegratorKind::kExact);
    const auto rk45 = lift_trajectory(p, IntegratorKind::kRk45);
    const auto cvode = lift_trajectory(p, IntegratorKind::kCvode);
    ASSERT_EQ(exact.size(), 101u);
    ASSERT_EQ(rk45.size(), exact.size());
    ASSERT_EQ(cvode.size(), exact.size());
    // Scale of the response: its largest state component over the run.
    double scale = 0.0;
    for (const auto& x : exact) scale = std::max(scale, x.cwiseAbs().maxCoeff());
    double rk45_error = 0.0;
    double cvode_error = 0.0;
    for (std::size_t k = 0; k < exact.size(); ++k) {
      rk45_error = std::max(rk45_error, (rk45[k] - exact[k]).cwiseAbs().maxCoeff());
      cvode_error = std::max(cvode_error, (cvode[k] - exact[k]).cwiseAbs().maxCoeff());
    }
    // rtol 1e-9 per step, accumulated over ~10^4 steps (RK45) / ~10^5 steps (CVODE) of oscillation.
    constexpr double kRk45Agreement = 1e-6;
    constexpr double kCvodeAgreement = 1e-4;
    EXPECT_LT(rk45_error, kRk45Agreement * scale) << (undamped ? "undamped" : "damped");
    EXPECT_LT(cvode_error, kCvodeAgreement * scale) << (undamped ? "undamped" : "damped");
  }
}

TEST(Integrator, EnergyDriftIsBoundedOnTheUndampedLift) {
  // Undamped and stable at a0, A has purely imaginary eigenvalues, and the modal energy
  // H(x) = ||V^-1 x||^2 (V: eigenvectors of A) is an exact invariant of X' = A X. Its drift over 500 s
  // measures the integrator's artificial damping or growth.
  const LiftParameters p = test::goupitan().undamped();
  const StateMatrix A = state_matrix(p, p.a0);
  const Eigen::EigenSolver<StateMatrix> eigen(A);
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> v_inverse =
      eigen.eigenvectors().inverse();
  auto energy = [&](const StateVector& x) {
    return (v_inverse * x.cast<std::complex<double>>()).squaredNorm();
  };
  LtiProblem problem;
  problem.A = A;
  problem.x0 = paper_initial_state();
  problem.t_end = kPaperSimulationTime;
  problem.output_step = 10.0;
  const double h0 = energy(problem.x0);
  struct Case {
    IntegratorKind kind;
    double bound;  // relative drift allowed over 500 s
  };
  // Exact: rounding only. RK45 / CVODE at rtol 1e-9: each step errs by ~rtol, tens of thousands of steps.
  for (const Case c : {Case{IntegratorKind::kExact, 1e-9}, Case{IntegratorKind::kRk45, 1e-4},
                       Case{IntegratorKind::kCvode, 1e-3}}) {
    double drift = 0.0;
    const LtiResult result = integrate_lti(problem, tight(c.kind), [&](double, const StateVector& x) {
      drift = std::max(drift, std::abs(energy(x) - h0) / h0);
      return true;
    });
    ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
    EXPECT_LT(drift, c.bound) << enum_name(c.kind);
  }
}

TEST(Integrator, Rk45OnTheOscillatorsMatchesClosedForm) {
  LtiProblem problem;
  problem.A = test::oscillator_matrix();
  problem.x0 = test::oscillator_solution(0.0, test::oscillator_q0());
  problem.t_end = 20.0;
  problem.output_step = 0.25;
  double worst = 0.0;
  const LtiResult result =
      integrate_lti(problem, tight(IntegratorKind::kRk45), [&](double t, const StateVector& x) {
        worst =
            std::max(worst, (x - test::oscillator_solution(t, test::oscillator_q0())).cwiseAbs().maxCoeff());
        return true;
      });
  ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess);
  constexpr double kGlobalTolerance = 1e-6;  // dense output of order 4 at rtol 1e-9
  EXPECT_LT(worst, kGlobalTolerance);
}

TEST(Integrator, InvalidProblemThrowsWithCallerName) {
  LtiProblem problem;
  problem.t_end = 1.0;
  problem.output_step = -1.0;
  try {
    integrate_lti(problem, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("output_step must be finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liftdyn
