// Tests of time_optimal.hpp: the bang-bang time-optimal braking obeys the bound, leaves no sway and
// changes the speed exactly; no shorter T is feasible (the dual bound, computed independently of the
// primal construction, and the bounded optimal solver both say infeasible just below T_min).
#include "liftdyn/crane/time_optimal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "liftdyn/crane/damping.hpp"
#include "liftdyn/crane/optimal_control.hpp"

namespace liftdyn::crane {
namespace {

struct Case {
  double L, V, u_max;
};
// Short (one pulse), about one period (V / u_max near T_n) and several periods of braking.
constexpr Case kCases[] = {{7.0, 1.05, 0.5},   {7.0, 1.05, 0.3}, {6.0, 1.3333, 0.2},
                           {8.0, 0.8333, 0.1}, {7.0, 4.0, 0.3},  {7.0, 0.05, 0.5}};

TEST(TimeOptimal, ObeysTheBoundWithZeroResidualSway) {
  for (const Case& c : kCases) {
    const Pendulum p{c.L};
    for (const Task task : {Task::kBrake, Task::kAccelerate}) {
      const TimeOptimal fastest = time_optimal(p, task, c.V, c.u_max);
      ASSERT_TRUE(fastest.found()) << c.L << " " << c.V << " " << c.u_max;
      EXPECT_EQ(fastest.status, TimeOptimalStatus::kFound);
      EXPECT_EQ(fastest.message, "");
      EXPECT_NEAR(total_duration(fastest.stages), fastest.T_min, 1e-12 * fastest.T_min);
      EXPECT_LE(peak_acceleration(fastest.stages), c.u_max * (1.0 + 1e-15));
      const VelocityChange bc = velocity_change(task, c.V);
      const SwayState end = terminal_state(p, fastest.stages, SwayState(0.0, 0.0, bc.v_start));
      EXPECT_LT(std::abs(end[0]), 1e-12) << c.V << " " << c.u_max;
      EXPECT_LT(std::abs(end[1]), 1e-12);
      EXPECT_NEAR(end[2], bc.v_end, 1e-12);
      EXPECT_EQ(fastest.switching.size(), 2u * fastest.pulses);
      // Bang-bang: every stage at +-u_max.
      for (const ControlStage& s : fastest.stages) EXPECT_NEAR(std::abs(s.u), c.u_max, 1e-15);
      // At least the time the speed change alone needs.
      EXPECT_GE(fastest.T_min, c.V / c.u_max * (1.0 - 1e-12));
    }
  }
}

TEST(TimeOptimal, NoShorterFeasibleTime) {
  for (const Case& c : kCases) {
    const Pendulum p{c.L};
    const double T = time_optimal(p, Task::kBrake, c.V, c.u_max).T_min;
    // The dual minimum peak |u| is above the bound just below T_min and at most the bound at T_min.
    EXPECT_GT(minimum_peak_acceleration(p, c.V, T * (1.0 - 1e-4)).u_min, c.u_max) << c.V << " " << c.u_max;
    EXPECT_LE(minimum_peak_acceleration(p, c.V, T).u_min, c.u_max * (1.0 + 1e-8));
    EXPECT_NEAR(shortest_feasible_time(p, c.V, c.u_max), T, 1e-8 * T);
    // The bounded optimal solver refuses just below T_min and names T_min.
    OptimalControlProblem problem{SwayModel::linear(p), Task::kBrake, c.V, T * (1.0 - 1e-3), c.u_max};
    const OptimalControl below = solve_optimal_control(problem, linear_start(problem));
    EXPECT_EQ(below.status, OptimalControlStatus::kInfeasible);
    EXPECT_NEAR(below.shortest_feasible_T, T, 1e-8 * T);
  }
}

TEST(TimeOptimal, WholePeriodsNeedNoPulse) {
  // V / u_max = 2 T_n: two periods of constant deceleration (adaptive damping with n = 2) are optimal.
  const Pendulum p{7.0};
  const double u_max = 1.05 / (2.0 * p.period());
  const TimeOptimal fastest = time_optimal(p, Task::kBrake, 1.05, u_max);
  EXPECT_NEAR(fastest.T_min, 2.0 * p.period(), 1e-9);
  EXPECT_EQ(fastest.pulses, 0);
}

TEST(TimeOptimal, ShortManoeuvreScalesWithTheCubeRootOfV) {
  // One pulse, y^3 = c for small c = k V / (2 u_max): T -> (4/k) (k V / (2 u_max))^(1/3).
  const Pendulum p{7.0};
  const double k = p.omega();
  const double V = 1e-6;
  const double u_max = 1.0;
  const double T = time_optimal(p, Task::kBrake, V, u_max).T_min;
  EXPECT_NEAR(T, 4.0 / k * std::cbrt(k * V / (2.0 * u_max)), 1e-3 * T);
}

TEST(TimeOptimal, NotLongerThanTheFixedTimeMethodsUnderTheSameBound) {
  const Pendulum p{7.0};
  for (const double u_max : {0.1, 0.2, 0.4, 1.0}) {
    const double T = time_optimal(p, Task::kBrake, 1.05, u_max).T_min;
    EXPECT_LE(T, total_duration(adaptive_damping(p, -1.05, u_max)) * (1.0 + 1e-12));
    EXPECT_LE(T, total_duration(shaped_command(Shaper::kZv, p, -1.05, u_max)) * (1.0 + 1e-12));
  }
}

TEST(TimeOptimal, EntriesAreTheTimeAndThePulses) {
  const TimeOptimal t = time_optimal(Pendulum{7.0}, Task::kBrake, 1.05, 0.3);
  ASSERT_TRUE(t.found());
  EXPECT_EQ(field_values(t), (std::vector<FieldValue>{t.T_min, std::int64_t{t.pulses}, t.pulse_width}));
  EXPECT_STREQ(find_field<TimeOptimal>("pulse_width").unit, "s");
}

TEST(TimeOptimal, RejectsBadArguments) {
  const Pendulum p{7.0};
  EXPECT_THROW(time_optimal(p, Task::kBrake, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(time_optimal(p, Task::kBrake, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(minimum_peak_acceleration(p, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(minimum_peak_acceleration(p, 1.0, 1e12), std::invalid_argument);
  EXPECT_EQ(time_optimal(p, Task::kBrake, 0.0, 1.0).T_min, 0.0);
}

// A manoeuvre shorter than 1e-9 of the period is refused in the user's terms (V, u_max, L), not with
// the root finder's bracket text.
TEST(TimeOptimal, TooShortAManoeuvreIsRefusedNamingVAndL) {
  for (const auto& [L, V] : {std::pair{7.0, 1e-300}, std::pair{1e300, 1.05}}) {
    try {
      (void)shortest_feasible_time(Pendulum{L}, V, 0.3);
      ADD_FAILURE() << "no error for L = " << L << ", V = " << V;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find("root bracket"), std::string::npos) << what;
      EXPECT_NE(what.find("too short a manoeuvre to resolve"), std::string::npos) << what;
      EXPECT_NE(what.find("u_max = 0.3 m/s^2"), std::string::npos) << what;
    }
  }
  // Just above the limit it is still solved: V / u_max = 1e-8 periods.
  const Pendulum p{7.0};
  EXPECT_GT(shortest_feasible_time(p, 1e-8 * p.period() * 0.3, 0.3), 0.0);
}

}  // namespace
}  // namespace liftdyn::crane
