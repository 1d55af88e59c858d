// Tests of the generic shooting solver (shooting.hpp) on boundary-value problems with known solutions.
#include "liftdyn/numerics/shooting.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::numerics {
namespace {

using Vector1 = Eigen::Matrix<double, 1, 1>;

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

// The same problem with the exact Jacobian from the variational equation (y, y', dy/dp, dy'/dp):
// one flow per Newton step, and the same root.
TEST(Shooting, ExactJacobianNeedsOneFlowPerStep) {
  Rk45Options rk;
  rk.rtol = 1e-12;
  rk.atol = 1e-12;
  const auto rhs = [](double, const Eigen::Vector4d& x, Eigen::Vector4d& dx) {
    dx << x[1], 1.5 * x[0] * x[0], x[3], 3.0 * x[0] * x[2];
  };
  const auto evaluate = [&](const Vector1& p, Eigen::Vector2d& x0, Eigen::Vector2d& x1, Vector1& r,
                            Vector1& dr_dp) {
    x0 << 4.0, p[0];
    Eigen::Vector4d z(4.0, p[0], 0.0, 1.0);
    if (rk45_integrate(rhs, 0.0, 1.0, z, rk).failed()) return false;
    x1 = z.head<2>();
    r[0] = x1[0] - 1.0;
    dr_dp[0] = z[2];
    return true;
  };
  ShootingOptions options;
  options.residual_tolerance = 1e-10;
  const ShootingResult<2, 1> r = shoot_with_jacobian<2, 1>(evaluate, Vector1(-5.0), options);
  ASSERT_EQ(r.status, ShootingStatus::kConverged) << r.brief_report();
  EXPECT_NEAR(r.unknowns[0], -8.0, 1e-8);
  EXPECT_GT(r.iterations, 1);
  EXPECT_EQ(r.flow_evaluations, r.iterations + 1);  // no backtracking, no difference flows
  EXPECT_NE(r.jacobian(0, 0), 0.0);
  const auto failing = [](const Vector1&, Eigen::Vector2d&, Eigen::Vector2d&, Vector1&, Vector1&) {
    return false;
  };
  EXPECT_EQ((shoot_with_jacobian<2, 1>(failing, Vector1(0.0)).status), ShootingStatus::kFlowFailed);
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

}  // namespace
}  // namespace liftdyn::numerics
