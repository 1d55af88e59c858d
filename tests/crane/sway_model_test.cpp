// Tests of sway_model.hpp: the linear model is Eq. (3); the nonlinear one is (S1); amplitudes agree to
// second order; the drive force of the linear constant-length model is pendulum.hpp's drive_force().
#include "liftdyn/crane/sway_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace liftdyn::crane {
namespace {

TEST(SwayModel, LinearIsEquationThree) {
  const Pendulum p{7.0};
  const SwayModel model = SwayModel::linear(p);
  EXPECT_TRUE(model.is_paper_model());
  EXPECT_DOUBLE_EQ(sway_acceleration(model, 1.0, 0.03, 0.1, -0.2), -(p.g / p.L) * 0.03 + 0.2 / p.L);
}

TEST(SwayModel, NonlinearAndHoistingTerms) {
  SwayModel model = SwayModel::linear(Pendulum{7.0});
  model.nonlinear = true;
  model.length = LengthProfile::constant_speed(7.0, -0.5);
  EXPECT_FALSE(model.is_paper_model());
  const double t = 2.0, psi = 0.5, w = 0.2, u = -0.3;
  const double L = 6.0;
  EXPECT_NEAR(sway_acceleration(model, t, psi, w, u),
              -(model.g * std::sin(psi) + u * std::cos(psi) + 2.0 * -0.5 * w) / L, 1e-15);
}

TEST(SwayModel, AmplitudesAgreeToSecondOrder) {
  SwayModel linear = SwayModel::linear(Pendulum{7.0});
  SwayModel nonlinear = linear;
  nonlinear.nonlinear = true;
  for (const double a : {0.1, 0.01}) {
    const double l = sway_amplitude(linear, 0.0, 0.6 * a, 0.8 * a * std::sqrt(linear.g / 7.0));
    const double n = sway_amplitude(nonlinear, 0.0, 0.6 * a, 0.8 * a * std::sqrt(linear.g / 7.0));
    EXPECT_NEAR(l, a, 1e-15);
    EXPECT_NEAR(n / l - 1.0, 0.0, 0.05 * a * a);
  }
  // A pure displacement: the nonlinear amplitude is the angle itself.
  EXPECT_NEAR(sway_amplitude(nonlinear, 0.0, 0.5, 0.0), 0.5, 1e-15);
}

TEST(SwayModel, DriveForceReducesToPaperTwo) {
  const Pendulum p{7.0};
  const TrolleyData trolley;
  const SwayState x(0.04, -0.1, 0.8);
  EXPECT_NEAR(drive_force(trolley, SwayModel::linear(p), 0.0, x, -0.2), drive_force(trolley, p, x, -0.2),
              1e-9);
}

}  // namespace
}  // namespace liftdyn::crane
