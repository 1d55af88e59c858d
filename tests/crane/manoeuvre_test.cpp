// Tests of the manoeuvre layer of the crane module (manoeuvre.hpp).
#include "liftdyn/crane/manoeuvre.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

// ---- manoeuvres ------------------------------------------------------------------------------

ManoeuvreRequest request(Method method, double L, double V, std::optional<double> T = {}) {
  ManoeuvreRequest r;
  r.method = method;
  r.pendulum.L = L;
  r.V = V;
  r.T = T;
  return r;
}

TEST(Manoeuvre, OptimalIsCheapestAtTheSameTime) {
  for (const double L : paper2::kLengths) {
    const Pendulum p = pendulum(L);
    const ManoeuvreSummary adaptive =
        summarize(plan_manoeuvre(request(Method::kAdaptive, L, 1.05)), TrolleyData{});
    const ManoeuvreSummary digital =
        summarize(plan_manoeuvre(request(Method::kDigital, L, 1.05)), TrolleyData{});
    const ManoeuvreSummary opt1 =
        summarize(plan_manoeuvre(request(Method::kOptimal, L, 1.05, p.period())), TrolleyData{});
    const ManoeuvreSummary opt2 =
        summarize(plan_manoeuvre(request(Method::kOptimal, L, 1.05, 0.75 * p.period())), TrolleyData{});
    EXPECT_NEAR(adaptive.T, opt1.T, kExactTolerance);
    EXPECT_NEAR(digital.T, opt2.T, kExactTolerance);
    EXPECT_LE(opt1.cost, adaptive.cost);
    EXPECT_LE(opt2.cost, digital.cost);
    for (const ManoeuvreSummary& s : {adaptive, digital, opt1, opt2}) {
      EXPECT_LT(std::abs(s.residual_psi), kResidualTolerance);
      EXPECT_LT(std::abs(s.residual_psi_dot), kResidualTolerance);
    }
  }
}

TEST(Manoeuvre, TrajectorySamplesAndPeaks) {
  const Manoeuvre m = plan_manoeuvre(request(Method::kAdaptive, 7.0, 1.05));
  const std::vector<MotionPoint> points = sample_manoeuvre(m, TrolleyData{}, 0.01);
  ASSERT_GE(points.size(), 2u);
  EXPECT_EQ(points.front().t, 0.0);
  EXPECT_EQ(points.back().t, m.T);
  EXPECT_NEAR(points.front().v, 1.05, kExactTolerance);
  EXPECT_NEAR(points.back().v, 0.0, kExactTolerance);
  // Eq. (17): psi = V (cos kt - 1) / (g T) has the peak 2 V / (g T) at kt = pi (a sampled point).
  const ManoeuvreSummary s = summarize(m, TrolleyData{});
  EXPECT_NEAR(s.psi_max, 2.0 * 1.05 / (9.80665 * m.T), 1e-12);
  EXPECT_NEAR(s.u_peak, 1.05 / m.T, kExactTolerance);
  EXPECT_GT(s.F_max, motion_resistance(TrolleyData{}));
}

// The trajectory's, the stages' and the summary's fields read their members, in output order.
TEST(Manoeuvre, FieldsOfPointsStagesAndSummary) {
  const Manoeuvre m = plan_manoeuvre(request(Method::kAdaptive, 7.0, 1.05));
  const MotionPoint q = sample_manoeuvre(m, TrolleyData{}, 0.5)[3];
  EXPECT_EQ(field_values(q), (std::vector<FieldValue>{q.t, q.psi, q.psi_dot, q.v, q.u, q.F_d}));
  const ControlStage& stage = m.stages.front();
  EXPECT_EQ(field_values(stage), (std::vector<FieldValue>{stage.duration, stage.u}));
  const ManoeuvreSummary s = summarize(m, TrolleyData{});
  EXPECT_EQ(field_values(s), (std::vector<FieldValue>{s.T, s.cost, s.psi_max, s.u_peak, s.residual_psi,
                                                      s.residual_psi_dot, s.F_max}));
  EXPECT_STREQ(find_field<ManoeuvreSummary>("residual_psi_dot").unit, "rad/s");
  EXPECT_STREQ(find_field<MotionPoint>("F_d").unit, "N");
  EXPECT_STREQ(find_field<ControlStage>("u").unit, "m/s^2");
}

TEST(Manoeuvre, RobustnessCurveIsZeroAtTheExactLength) {
  for (const Method method :
       {Method::kAdaptive, Method::kDigital, Method::kOptimal, Method::kZv, Method::kZvd}) {
    const Manoeuvre m = plan_manoeuvre(request(method, 7.0, 1.05, 5.0));
    EXPECT_LT(residual_sway(m, 0.0), kResidualTolerance) << enum_name(method);
    EXPECT_GT(residual_sway(m, 0.2), 1e-4) << enum_name(method);
  }
}

TEST(Manoeuvre, OptimalRobustnessMatchesIntegration) {
  // The coupled 8x8 exponential against RK45 on the actual pendulum driven by the planned u(t).
  const Manoeuvre m = plan_manoeuvre(request(Method::kOptimal, 7.0, 1.05, 5.0));
  const Pendulum actual = pendulum(7.0 * 1.15);
  Eigen::Matrix<double, 8, 1> z;
  z << m.optimal.initial, 0.0, 0.0;
  const CostateMatrix A = state_costate_matrix(m.request.pendulum);
  const ControlRow c = control_row(m.request.pendulum);
  const auto rhs = [&](double, const Eigen::Matrix<double, 8, 1>& x, Eigen::Matrix<double, 8, 1>& dx) {
    dx.head<6>() = A * x.head<6>();
    dx[6] = x[7];
    dx[7] = -(actual.g / actual.L) * x[6] - c.dot(x.head<6>()) / actual.L;
  };
  numerics::Rk45Options options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  ASSERT_EQ(numerics::rk45_integrate(rhs, 0.0, m.T, z, options).status,
            numerics::IntegrationStatus::kSuccess);
  const SwayState end = terminal_state(m, actual);
  EXPECT_NEAR(end[0], z[6], 1e-10);
  EXPECT_NEAR(end[1], z[7], 1e-10);
}

// The bounded optimal plan shoots from the plan's own exact solution, and from the exact solution at
// the model's L(0) when a hoisting model starts at another length than the plan's pendulum:
// solve_optimal_control() refuses a start of another length, so passing the plan's one there throws.
TEST(Manoeuvre, BoundedOptimalStartsFromTheExactSolutionOfItsInitialLength) {
  for (const double L0 : {7.0, 7.5}) {
    ManoeuvreRequest r = request(Method::kOptimal, 7.0, 1.05, 0.75 * pendulum(7.0).period());
    r.u_max = 0.4;
    SwayModel model = SwayModel::linear(pendulum(7.0));
    model.length = LengthProfile::constant_speed(L0, -0.05);
    r.model = model;
    const Manoeuvre m = plan_manoeuvre(r);
    ASSERT_EQ(m.status, PlanStatus::kPlanned) << L0;
    ASSERT_TRUE(m.controlled.has_value());
    const OptimalControlProblem problem{model, Task::kBrake, 1.05, m.T, 0.4};
    const OptimalControl direct = solve_optimal_control(problem, linear_start(problem));
    EXPECT_EQ(m.controlled->lambda0, direct.lambda0) << L0;
    EXPECT_EQ(m.controlled->cost, direct.cost) << L0;
    if (L0 != 7.0) {
      EXPECT_THROW(solve_optimal_control(problem, m.optimal), std::invalid_argument);
    }
  }
}

TEST(Manoeuvre, BadRequestsNameTheValue) {
  expect_throws_with([] { plan_manoeuvre(request(Method::kAdaptive, -1.0, 1.0)); },
                     "L must be finite and > 0, got -1");
  expect_throws_with([] { plan_manoeuvre(request(Method::kAdaptive, 7.0, -0.5)); },
                     "V must be finite and >= 0, got -0.5");
  expect_throws_with([] { plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0)); }, "needs T");
  expect_throws_with([] { plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0, -3.0)); },
                     "T must be finite and > 0, got -3");
  expect_throws_with([] { parse_enum<crane::Method>("fast"); }, "unknown method 'fast'");
}

TEST(Manoeuvre, NumericalOutcomesAreStatuses) {
  // An ill-conditioned boundary-value problem (T too short or too long) and an infeasible bound are
  // outcomes of a valid request: statuses, as solve_optimal_exact() reports its conditioning.
  for (const double T : {0.05, 300.0, 1e4, 1e12}) {
    const Manoeuvre m = plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0, T));
    EXPECT_EQ(m.status, PlanStatus::kIllConditioned) << T;
    EXPECT_FALSE(m.optimal.well_conditioned());
    EXPECT_TRUE(m.optimal.initial.allFinite());
  }
  ManoeuvreRequest r = request(Method::kOptimal, 7.0, 1.05, 5.3);
  r.u_max = 0.05;
  const Manoeuvre m = plan_manoeuvre(r);
  EXPECT_EQ(m.status, PlanStatus::kInfeasible);
  EXPECT_GT(m.shortest_feasible_T, 5.3);
  EXPECT_EQ(plan_manoeuvre(request(Method::kOptimal, 7.0, 1.05, 5.3)).status, PlanStatus::kPlanned);
}

TEST(Manoeuvre, RequirePlannedNamesTheRequestAndTheReason) {
  EXPECT_NO_THROW(require_planned(plan_manoeuvre(request(Method::kOptimal, 7.0, 1.05, 5.3))));
  expect_throws_with(
      [] { require_planned(plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0, 300.0))); },
      "T = 300 s is too long for L = 7 m: the optimal boundary-value problem is ill-conditioned");
  expect_throws_with([] { require_planned(plan_manoeuvre(request(Method::kOptimal, 1e-300, 1.05, 5.0))); },
                     "overflows for L = 1e-300 m and T = 5 s");
  ManoeuvreRequest r = request(Method::kOptimal, 7.0, 1.05, 5.3);
  r.u_max = 0.05;
  expect_throws_with([&] { require_planned(plan_manoeuvre(r)); },
                     "u_max = 0.05 m/s^2 cannot be met in T = 5.3 s (L = 7 m, V = 1.05 m/s)");
}

TEST(Manoeuvre, OverflowIsNeverUninitialised) {
  // Tiny L overflows exp(A T): the condition number is infinite (never read from an SVD of a
  // non-finite matrix, whose singular values Eigen leaves unset), the costates are 0, not garbage.
  const OptimalSolution s = solve_optimal_exact(Pendulum{1e-300}, Task::kBrake, 1.05, 5.0);
  EXPECT_EQ(s.condition_number, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(s.well_conditioned());
  EXPECT_TRUE(s.initial.allFinite());
  EXPECT_EQ(plan_manoeuvre(request(Method::kOptimal, 1e-300, 1.05, 5.0)).status, PlanStatus::kIllConditioned);
  // A piecewise plan with an extreme V or L is planned, but its summary says it overflowed.
  EXPECT_FALSE(summarize(plan_manoeuvre(request(Method::kAdaptive, 7.0, 1e300)), TrolleyData{}).finite());
  EXPECT_FALSE(summarize(plan_manoeuvre(request(Method::kAdaptive, 1e-300, 1.05)), TrolleyData{}).finite());
  EXPECT_TRUE(summarize(plan_manoeuvre(request(Method::kAdaptive, 7.0, 1.05)), TrolleyData{}).finite());
}

TEST(Manoeuvre, CheckedSummaryNamesLAndVInEachSpelling) {
  const Manoeuvre extreme = plan_manoeuvre(request(Method::kAdaptive, 7.0, 1e300));
  test::expect_throws_with([&] { (void)checked_summary(extreme, TrolleyData{}, OptionSpelling::kKeyword); },
                           "L 7 m with V 1e+300 m/s is out of range: the manoeuvre's cost or peaks overflow");
  test::expect_throws_with([&] { (void)checked_summary(extreme, TrolleyData{}, OptionSpelling::kFlag); },
                           "--L 7 m with --V 1e+300 m/s is out of range");
  const Manoeuvre m = plan_manoeuvre(request(Method::kAdaptive, 7.0, 1.05));
  EXPECT_EQ(checked_summary(m, TrolleyData{}, OptionSpelling::kFlag).cost, summarize(m, TrolleyData{}).cost);
}

}  // namespace
}  // namespace liftdyn::crane
