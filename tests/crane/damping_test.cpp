// Tests of the piecewise-constant anti-sway commands of paper 2 (damping.hpp): adaptive, digital, shapers.
#include "liftdyn/crane/damping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "crane/crane_test_support.hpp"
#include "crane/paper2_tables.hpp"
#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::crane {
namespace {

using test::expect_throws_with;
using test::kExactTolerance;
using test::kResidualTolerance;
using test::pendulum;

// ---- adaptive, digital, shapers ------------------------------------------------------------------

TEST(Damping, ZeroResidualSwayWithExactLength) {
  for (const double L : paper2::kLengths) {
    for (const double V : paper2::kSpeeds) {
      const Pendulum p = pendulum(L);
      for (const double dv : {-V, V}) {
        const SwayState x0(0.0, 0.0, dv < 0 ? V : 0.0);
        for (const PiecewiseControl& c :
             {adaptive_damping(p, dv), digital_damping(p, dv), shaped_command(Shaper::kZv, p, dv),
              shaped_command(Shaper::kZvd, p, dv)}) {
          const SwayState x = terminal_state(p, c, x0);
          EXPECT_LT(std::abs(x[0]), kResidualTolerance);
          EXPECT_LT(std::abs(x[1]), kResidualTolerance);
          EXPECT_NEAR(x[2], x0[2] + dv, kExactTolerance);  // the velocity change is reached
        }
      }
    }
  }
}

TEST(Damping, DurationsOfEqs19And24) {
  const Pendulum p = pendulum(7.0);
  EXPECT_NEAR(total_duration(adaptive_damping(p, -1.0)), 2.0 * kPi * std::sqrt(7.0 / p.g), kExactTolerance);
  const PiecewiseControl digital = digital_damping(p, -1.05);
  ASSERT_EQ(digital.size(), 3u);
  const double t = 0.5 * kPi * std::sqrt(7.0 / p.g);
  for (const ControlStage& stage : digital) EXPECT_NEAR(stage.duration, t, kExactTolerance);
  // c1 = V / (2 t_I), c2 = 0, c3 = V / (2 t_III) (braking: decelerations).
  EXPECT_NEAR(digital[0].u, -1.05 / (2.0 * t), kExactTolerance);
  EXPECT_EQ(digital[1].u, 0.0);
  EXPECT_NEAR(digital[2].u, -1.05 / (2.0 * t), kExactTolerance);
}

TEST(Damping, ZvOnAQuarterPeriodRampIsDigitalDamping) {
  // damping.hpp's construction: the paper's three stages are the ZV shaper applied to a ramp of T_n/4.
  const Pendulum p = pendulum(8.0);
  const PiecewiseControl zv = shaped_command(Shaper::kZv, p, -1.3);
  const PiecewiseControl digital = digital_damping(p, -1.3);
  ASSERT_EQ(zv.size(), digital.size());
  for (std::size_t i = 0; i < zv.size(); ++i) {
    EXPECT_NEAR(zv[i].duration, digital[i].duration, kExactTolerance);
    EXPECT_NEAR(zv[i].u, digital[i].u, kExactTolerance);
  }
}

TEST(Damping, EiIsLessSensitiveThanZv) {
  // The point of ZVD and EI: smaller residual sway than ZV when the rope is 10 % off. EI leaves by
  // design a small residual at the nominal length (Singer & Seering's vibration tolerance).
  const Pendulum p = pendulum(7.0);
  for (const double error : {-0.1, 0.1}) {
    const Pendulum actual = pendulum(7.0 * (1.0 + error));
    const SwayState x0(0.0, 0.0, 1.05);
    const auto residual = [&](Shaper s) {
      return sway_amplitude(actual, terminal_state(actual, shaped_command(s, p, -1.05), x0));
    };
    EXPECT_LT(residual(Shaper::kZvd), residual(Shaper::kZv));
    EXPECT_LT(residual(Shaper::kEi), residual(Shaper::kZv));
  }
}

TEST(Damping, AccelerationLimitIsRespectedOrRefused) {
  const Pendulum p = pendulum(7.0);
  const double V = 1.05;
  const double u_max = 0.1;  // below V / T_n = 0.198 m/s^2
  const PiecewiseControl adaptive = adaptive_damping(p, -V, u_max);
  EXPECT_LE(peak_acceleration(adaptive), u_max);
  EXPECT_NEAR(total_duration(adaptive), 2.0 * p.period(), kExactTolerance);  // two periods
  for (const Shaper s : {Shaper::kZv, Shaper::kZvd, Shaper::kEi})
    EXPECT_LE(peak_acceleration(shaped_command(s, p, -V, u_max)), u_max * (1.0 + 1e-12));
  // Digital: t_I = V / (2 u_max) = 5.25 s > T_n / 2 = 2.65 s cannot be met by three stages.
  expect_throws_with([&] { digital_damping(p, -V, u_max); }, "|u| <= u_max = 0.1");
  // A milder limit lengthens stages I and III and keeps the sway at zero (K = 1 family of Eq. 20).
  const PiecewiseControl digital = digital_damping(p, -V, 0.3);
  EXPECT_LE(peak_acceleration(digital), 0.3 * (1.0 + 1e-12));
  const SwayState x = terminal_state(p, digital, SwayState(0.0, 0.0, V));
  EXPECT_LT(std::abs(x[0]) + std::abs(x[1]), kResidualTolerance);
  expect_throws_with([&] { adaptive_damping(p, -V, -1.0); }, "u_max must be finite and > 0, got -1");
}

TEST(DigitalStages, EqualStagesRecoverPiOverTwo) {
  const Pendulum p = pendulum(7.0);
  const double k = p.omega();
  const DigitalStages s = solve_digital_stages(p, 1.0, 1.2 / k, 1.2 / k);
  ASSERT_EQ(s.status, StageSolveStatus::kConverged) << enum_name(s.status);
  EXPECT_NEAR(k * s.t1, kPi / 2.0, kExactTolerance);
  EXPECT_NEAR(k * s.t2, kPi / 2.0, kExactTolerance);
  EXPECT_NEAR(k * s.t3, kPi / 2.0, kExactTolerance);
  EXPECT_LE(s.residual_norm, 1e-12);
}

TEST(DigitalStages, OtherRatioSolvesEq20AndDampsTheSway) {
  // For K = 2/3 the magnitude condition |sin(K x/2)| = K |sin(x/2)| becomes 3 |cos(x/6)| =
  // |4 cos^2(x/6) - 1| with the root cos(x/6) = 1/4: x = k t_I = 6 arccos(1/4) = 7.9087 rad.
  const Pendulum p = pendulum(7.0);
  const double k = p.omega();
  const double K = 2.0 / 3.0;
  const DigitalStages s = solve_digital_stages(p, K, 7.5 / k, 5.5 / k);
  ASSERT_EQ(s.status, StageSolveStatus::kConverged) << enum_name(s.status);
  EXPECT_LE(stage_equation_residual(k * s.t1, k * s.t2, K).norm(), 1e-12);
  EXPECT_NEAR(k * s.t1, 6.0 * std::acos(0.25), 1e-10);
  EXPECT_NEAR(s.t3, K * s.t1, kExactTolerance);
  // The stages, with accelerations dv/(2 t_I), 0, dv/(2 t_III), leave no sway: (20) is the
  // zero-residual condition of the dynamics (15)-(16).
  const double V = 1.05;
  const PiecewiseControl c{{s.t1, -V / (2.0 * s.t1)}, {s.t2, 0.0}, {s.t3, -V / (2.0 * s.t3)}};
  const SwayState x = terminal_state(p, c, SwayState(0.0, 0.0, V));
  EXPECT_LT(std::abs(x[0]), kResidualTolerance);
  EXPECT_LT(std::abs(x[1]), kResidualTolerance);
  EXPECT_NEAR(x[2], 0.0, kExactTolerance);
  expect_throws_with([&] { solve_digital_stages(p, 0.0, 1.0, 1.0); }, "K must be");
}

}  // namespace
}  // namespace liftdyn::crane
