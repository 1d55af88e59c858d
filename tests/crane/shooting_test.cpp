// Tests of the generic shooting solver (shooting.hpp) and of the optimal braking problem of paper 2
// solved by shooting with liftdyn's RK45, against the exact matrix-exponential solution and the
// closed form of Eqs. (25)-(28).
#include "liftdyn/crane/shooting.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/rk45.hpp"

namespace liftdyn::crane {
namespace {

using Vector1 = Eigen::Matrix<double, 1, 1>;

// RK45 at rtol 1e-11 gives terminal states to about 1e-10 after one period; the BVP's costates are
// then accurate to cond * 1e-10 / |Phi| (cond about 100 here), so 1e-7 absolute on O(1) values.
constexpr double kShootingTolerance = 1e-7;

// y'' = 1.5 y^2, y(0) = 4, y(1) = 1 has the solution y = 4 / (1 + x)^2, y'(0) = -8 (a classic
// nonlinear BVP with a second solution near y'(0) = -35.9).
TEST(Shooting, NonlinearBoundaryValueProblem) {
  Rk45Options rk;
  rk.rtol = 1e-12;
  rk.atol = 1e-12;
  const auto rhs = [](double, const Eigen::Vector2d& x, Eigen::Vector2d& dx) {
    dx << x[1], 1.5 * x[0] * x[0];
  };
  const auto flow = [&](const Eigen::Vector2d& x0, Eigen::Vector2d& x1) {
    x1 = x0;
    return !rk45_integrate(rhs, 0.0, 1.0, x1, rk).failed();
  };
  const auto initial = [](const Vector1& p) { return Eigen::Vector2d(4.0, p[0]); };
  const auto residual = [](const Eigen::Vector2d& x1) { return Vector1(x1[0] - 1.0); };
  ShootingOptions options;
  options.residual_tolerance = 1e-10;
  const ShootingResult<2, 1> r = shoot<2, 1>(flow, initial, residual, Vector1(-5.0), options);
  ASSERT_EQ(r.status, ShootingStatus::kConverged) << r.brief_report();
  EXPECT_NEAR(r.unknowns[0], -8.0, 1e-8);
  EXPECT_LE(r.residual_norm, 1e-10);
  EXPECT_GT(r.iterations, 1);  // nonlinear: more than one Newton step
  EXPECT_EQ(r.brief_report().find("shooting: converged after"), 0u) << r.brief_report();
  EXPECT_NE(r.brief_report().find("|r| = "), std::string::npos);
}

TEST(Shooting, ReportsFailures) {
  const auto initial = [](const Vector1& p) { return Eigen::Vector2d(0.0, p[0]); };
  const auto residual = [](const Eigen::Vector2d& x1) { return Vector1(x1[0] - 1.0); };
  // A flow that ignores the unknown: the Jacobian is zero.
  const auto constant_flow = [](const Eigen::Vector2d&, Eigen::Vector2d& x1) {
    x1.setZero();
    return true;
  };
  EXPECT_EQ((shoot<2, 1>(constant_flow, initial, residual, Vector1(0.0)).status),
            ShootingStatus::kSingularJacobian);
  const auto failing_flow = [](const Eigen::Vector2d&, Eigen::Vector2d&) { return false; };
  EXPECT_EQ((shoot<2, 1>(failing_flow, initial, residual, Vector1(0.0)).status), ShootingStatus::kFlowFailed);
  const auto linear_flow = [](const Eigen::Vector2d& x0, Eigen::Vector2d& x1) {
    x1 << x0[0] + x0[1], x0[1];
    return true;
  };
  ShootingOptions none;
  none.max_iterations = 0;
  EXPECT_EQ((shoot<2, 1>(linear_flow, initial, residual, Vector1(0.0), none).status),
            ShootingStatus::kMaxIterations);
  const ShootingResult<2, 1> ok = shoot<2, 1>(linear_flow, initial, residual, Vector1(0.0));
  EXPECT_EQ(ok.status, ShootingStatus::kConverged);
  EXPECT_EQ(ok.iterations, 1);        // linear: one Newton step
  EXPECT_EQ(ok.flow_evaluations, 3);  // residual, one difference, the new iterate
}

TEST(OptimalShooting, AgreesWithExactAndClosedForm) {
  for (const double L : {6.0, 7.0, 8.0}) {
    const Pendulum p{L};
    for (const Task task : {Task::kBrake, Task::kAccelerate}) {
      for (const double factor : {1.0, 0.75}) {
        const double T = factor * p.period();
        const OptimalShooting shot = solve_optimal_shooting(p, task, 1.05, T);
        ASSERT_EQ(shot.report.status, ShootingStatus::kConverged) << shot.report.brief_report();
        EXPECT_LE(shot.report.residual_norm, ShootingOptions{}.residual_tolerance);
        const OptimalSolution exact = solve_optimal_exact(p, task, 1.05, T);
        EXPECT_LT((shot.solution.initial - exact.initial).cwiseAbs().maxCoeff(), kShootingTolerance);
        // The finite-difference Jacobian is Phi_{y lambda}(T): same conditioning as the exact solve.
        EXPECT_NEAR(shot.solution.condition_number, exact.condition_number, 1e-4 * exact.condition_number);
        EXPECT_NEAR(optimal_cost(shot.solution), optimal_cost(exact), kShootingTolerance);
        const IntegrationConstants C = integration_constants(p, task, 1.05, T);
        const ClosedFormCoefficients cf = closed_form_coefficients(p);
        for (int i = 0; i <= 10; ++i) {
          const double t = T * i / 10.0;
          const CostateVector X = optimal_state_at(shot.solution, t);
          const Eigen::Vector4d closed = closed_form_basis(p, cf, t) * C;
          EXPECT_NEAR(X[0], closed[0], kShootingTolerance);
          EXPECT_NEAR(X[1], closed[1], kShootingTolerance);
          EXPECT_NEAR(X[2], closed[2], kShootingTolerance);
          EXPECT_NEAR(control_row(p) * X, closed[3], kShootingTolerance);
        }
      }
    }
  }
}

TEST(OptimalShooting, CostNotAboveAdaptiveAndDigital) {
  const Pendulum p{7.0};
  const SwayState x0(0.0, 0.0, 1.05);
  const double adaptive = control_cost(p, adaptive_damping(p, -1.05), x0);
  const double digital = control_cost(p, digital_damping(p, -1.05), x0);
  const double opt1 = optimal_cost(solve_optimal_shooting(p, Task::kBrake, 1.05, p.period()).solution);
  const double opt2 = optimal_cost(solve_optimal_shooting(p, Task::kBrake, 1.05, 0.75 * p.period()).solution);
  EXPECT_LE(opt1, adaptive);
  EXPECT_LE(opt2, digital);
  // The paper's finding: adaptive damping is practically optimal, digital is not.
  EXPECT_LT((adaptive - opt1) / opt1, 0.01);
  EXPECT_GT((digital - opt2) / opt2, 0.1);
}

}  // namespace
}  // namespace liftdyn::crane
