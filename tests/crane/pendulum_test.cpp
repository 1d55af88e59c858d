// Tests of the pendulum and trolley model of paper 2 (pendulum.hpp).
#include "liftdyn/crane/pendulum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "crane/crane_test_support.hpp"
#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::crane {
namespace {

using test::expect_throws_with;
using test::kExactTolerance;
using test::pendulum;

// ---- model -----------------------------------------------------------------------------------

TEST(Pendulum, FrequencyAndPeriod) {
  const Pendulum p = pendulum(7.0);
  EXPECT_NEAR(p.omega(), std::sqrt(9.80665 / 7.0), kExactTolerance);
  EXPECT_NEAR(p.period() * p.omega(), 2.0 * kPi, kExactTolerance);
}

TEST(Pendulum, RejectsBadLength) {
  expect_throws_with([] { pendulum(0.0).validate(); }, "L must be finite and > 0, got 0");
  expect_throws_with([] { pendulum(-2.5).validate(); }, "got -2.5");
  expect_throws_with([] { velocity_change(Task::kBrake, -1.0); }, "V must be finite and >= 0, got -1");
  expect_throws_with([] { parse_enum<crane::Task>("stop"); }, "'stop'");
}

TEST(Pendulum, ConstantAccelerationMatchesRk45) {
  const Pendulum p = pendulum(6.5);
  const SwayState x0(0.01, -0.02, 1.2);
  const double u = -0.3;
  numerics::Rk45Options options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  SwayState x = x0;
  const auto rhs = [&](double, const SwayState& y, SwayState& dy) {
    dy << y[1], -(p.g / p.L) * y[0] - u / p.L, u;  // Eq. (5)
  };
  ASSERT_EQ(numerics::rk45_integrate(rhs, 0.0, 3.7, x, options).status,
            numerics::IntegrationStatus::kSuccess);
  // Integrator tolerance 1e-12 relative over about 10 steps per period: global error about 1e-11.
  EXPECT_LT((x - propagate_constant_acceleration(p, x0, u, 3.7)).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Pendulum, StageCostMatchesQuadrature) {
  const Pendulum p = pendulum(7.0);
  const SwayState x0(0.02, 0.01, 0.5);
  const double u = 0.4, t = 2.9;
  // Composite Simpson with 2000 intervals: error about (t/2000)^4 |f''''| / 180, below 1e-14.
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const SwayState x = propagate_constant_acceleration(p, x0, u, t * i / n);
    const double f = 0.5 * (x[0] * x[0] + x[1] * x[1] + u * u);
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  EXPECT_NEAR(constant_acceleration_cost(p, x0, u, t), sum * t / (3.0 * n), kExactTolerance);
}

TEST(Trolley, ResistanceOfEq1OpposesMotion) {
  const TrolleyData trolley;
  // Eq. (1) with the data of Sec. 3: g (m1 + m2)(2 f + mu d) beta / D_w.
  const double F_w = 9.80665 * 27500.0 * (2.0 * 0.05e-2 + 0.012 * 0.1) * 2.3 / 0.4;
  EXPECT_NEAR(motion_resistance(trolley), F_w, 1e-9 * F_w);
  EXPECT_GT(F_w, 3000.0);  // about 3.41 kN
  EXPECT_EQ(resistance_force(trolley, 0.7), F_w);
  EXPECT_EQ(resistance_force(trolley, -0.7), -F_w);
  EXPECT_EQ(resistance_force(trolley, 0.0), 0.0);
  EXPECT_EQ(resistance_force(trolley, -1e-17), 0.0);  // rest up to rounding
}

TEST(Trolley, DriveForceOfEq2) {
  const TrolleyData trolley;
  const Pendulum p = pendulum(7.0);
  const SwayState x(0.03, -0.05, 1.0);
  const double u = -0.2;
  const double psi_ddot = -(p.g / p.L) * x[0] - u / p.L;
  const double expected = (12500.0 + 2.0 * 253.5 + 15000.0) * u + 12500.0 * 7.0 * psi_ddot -
                          12500.0 * 7.0 * x[0] * x[1] * x[1] + motion_resistance(trolley);
  EXPECT_NEAR(drive_force(trolley, p, x, u), expected, 1e-9 * std::abs(expected));
  TrolleyData bad;
  bad.m1 = 0.0;
  expect_throws_with([&] { bad.validate(); }, "m1 must be finite and > 0, got 0");
}

}  // namespace
}  // namespace liftdyn::crane
