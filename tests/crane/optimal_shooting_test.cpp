// Tests of the optimal braking problem of paper 2 solved by shooting with liftdyn's RK45
// (solve_optimal_shooting of optimal.hpp), against the exact matrix-exponential solution and the
// closed form of Eqs. (25)-(28).
#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"

namespace liftdyn::crane {
namespace {

using numerics::ShootingOptions;
using numerics::ShootingStatus;

// RK45 at rtol 1e-11 gives terminal states to about 1e-10 after one period; the BVP's costates are
// then accurate to cond * 1e-10 / |Phi| (cond about 100 here), so 1e-7 absolute on O(1) values.
constexpr double kShootingTolerance = 1e-7;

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
