// Tests of the crane module against paper 2 (Bugaric & Vukovic 2002): the pendulum and trolley model
// (pendulum.hpp), the piecewise-constant anti-sway commands (damping.hpp), the optimal solution
// (optimal.hpp) with Tables 1-2, and the manoeuvre layer (manoeuvre.hpp).
#include "liftdyn/crane/pendulum.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "crane/paper2_tables.hpp"
#include "liftdyn/crane/damping.hpp"
#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/rk45.hpp"

namespace liftdyn::crane {
namespace {

// The tables print 7 decimals (rounding 5e-8 absolute, 6e-6 relative on the smallest entry 0.0036);
// the engine reproduces them within about 2e-5 relative (docs/reproduction.md). 1e-4 is the
// acceptance threshold of the crane module.
constexpr double kTableRelativeTolerance = 1e-4;
// Residual sway required of the exactly tuned methods [rad, rad/s].
constexpr double kResidualTolerance = 1e-9;
// Agreement of two exact evaluations of the same quantity (closed forms, matrix exponentials of
// O(1) matrices over O(1) times): a few hundred units of double rounding (2.2e-16).
constexpr double kExactTolerance = 1e-12;

Pendulum pendulum(double L) { return Pendulum{L}; }

void expect_throws_with(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one containing '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// ---- model -----------------------------------------------------------------------------------

TEST(Pendulum, FrequencyAndPeriod) {
  const Pendulum p = pendulum(7.0);
  EXPECT_NEAR(p.omega(), std::sqrt(9.80665 / 7.0), kExactTolerance);
  EXPECT_NEAR(p.period() * p.omega(), 2.0 * kPi, kExactTolerance);
}

TEST(Pendulum, RejectsBadLength) {
  expect_throws_with([] { pendulum(0.0).validate(); }, "Pendulum: L must be finite and > 0, got 0");
  expect_throws_with([] { pendulum(-2.5).validate(); }, "got -2.5");
  expect_throws_with([] { velocity_change(Task::kBrake, -1.0); },
                     "velocity_change: V must be finite and >= 0, got -1");
  expect_throws_with([] { parse_task("stop"); }, "'stop'");
}

TEST(Pendulum, ConstantAccelerationMatchesRk45) {
  const Pendulum p = pendulum(6.5);
  const SwayState x0(0.01, -0.02, 1.2);
  const double u = -0.3;
  Rk45Options options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  SwayState x = x0;
  const auto rhs = [&](double, const SwayState& y, SwayState& dy) {
    dy << y[1], -(p.g / p.L) * y[0] - u / p.L, u;  // Eq. (5)
  };
  ASSERT_EQ(rk45_integrate(rhs, 0.0, 3.7, x, options).status, IntegrationStatus::kSuccess);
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
  expect_throws_with([&] { bad.validate(); }, "TrolleyData: m1 must be finite and > 0, got 0");
}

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
  expect_throws_with([&] { digital_damping(p, -V, u_max); }, "digital_damping: |u| <= u_max = 0.1");
  // A milder limit lengthens stages I and III and keeps the sway at zero (K = 1 family of Eq. 20).
  const PiecewiseControl digital = digital_damping(p, -V, 0.3);
  EXPECT_LE(peak_acceleration(digital), 0.3 * (1.0 + 1e-12));
  const SwayState x = terminal_state(p, digital, SwayState(0.0, 0.0, V));
  EXPECT_LT(std::abs(x[0]) + std::abs(x[1]), kResidualTolerance);
  expect_throws_with([&] { adaptive_damping(p, -V, -1.0); },
                     "adaptive_damping: u_max must be finite and > 0, got -1");
}

TEST(DigitalStages, EqualStagesRecoverPiOverTwo) {
  const Pendulum p = pendulum(7.0);
  const double k = p.omega();
  const DigitalStages s = solve_digital_stages(p, 1.0, 1.2 / k, 1.2 / k);
  ASSERT_EQ(s.status, StageSolveStatus::kConverged) << stage_solve_status_name(s.status);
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
  ASSERT_EQ(s.status, StageSolveStatus::kConverged) << stage_solve_status_name(s.status);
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
  expect_throws_with([&] { solve_digital_stages(p, 0.0, 1.0, 1.0); }, "solve_digital_stages: K must be");
}

// ---- optimal: Tables 1 and 2 -----------------------------------------------------------------

double largest_table_deviation(const double (&table)[3][6][3], double T_factor, Task task) {
  double worst = 0.0;
  int compared = 0;
  for (int l = 0; l < 3; ++l) {
    const Pendulum p = pendulum(paper2::kLengths[l]);
    for (int v = 0; v < 3; ++v) {
      const double V = paper2::kSpeeds[v];
      const IntegrationConstants C = integration_constants(p, task, V, T_factor * p.period());
      for (int i = 0; i < 6; ++i) {
        // Acceleration (Eq. 6): the map psi -> -psi, u -> -u, v -> V - v turns the braking solution into
        // the accelerating one, so C1..C5 change sign and C6 becomes V - C6 (the paper says all six
        // change sign; that holds for C1..C5 only, see docs/crane.md).
        const double published =
            task == Task::kBrake ? table[l][i][v] : (i < 5 ? -table[l][i][v] : V - table[l][i][v]);
        worst = std::max(worst, std::abs(C[i] - published) / std::abs(published));
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 54);
  return worst;
}

TEST(OptimalClosedForm, Table1Reproduced) {
  const double worst = largest_table_deviation(paper2::kTable1, 1.0, Task::kBrake);
  RecordProperty("largest_relative_deviation_table1", std::to_string(worst));
  std::printf("Table 1: largest relative deviation %.3e\n", worst);
  EXPECT_LT(worst, kTableRelativeTolerance);
}

TEST(OptimalClosedForm, Table2Reproduced) {
  const double worst = largest_table_deviation(paper2::kTable2, 0.75, Task::kBrake);
  RecordProperty("largest_relative_deviation_table2", std::to_string(worst));
  std::printf("Table 2: largest relative deviation %.3e\n", worst);
  EXPECT_LT(worst, kTableRelativeTolerance);
}

TEST(OptimalClosedForm, AccelerationConstantsMirrorBraking) {
  EXPECT_LT(largest_table_deviation(paper2::kTable1, 1.0, Task::kAccelerate), kTableRelativeTolerance);
  EXPECT_LT(largest_table_deviation(paper2::kTable2, 0.75, Task::kAccelerate), kTableRelativeTolerance);
}

TEST(OptimalClosedForm, CorrectedEigenvalues) {
  // a, b are the real and imaginary parts of the eigenvalues of A (13): check against Eigen.
  const Pendulum p = pendulum(7.0);
  const ClosedFormCoefficients cf = closed_form_coefficients(p);
  const Eigen::Matrix<std::complex<double>, 6, 1> lambda = state_costate_matrix(p).eigenvalues();
  double best = INFINITY;
  for (int i = 0; i < 6; ++i) best = std::min(best, std::abs(lambda[i] - std::complex<double>(cf.a, cf.b)));
  EXPECT_LT(best, 1e-10);
  // The printed a, b (without the inner square root) would be (1 + g^2)^(1/4) = 3.14 times larger.
  EXPECT_NEAR(std::hypot(cf.a, cf.b), std::pow(std::sqrt(1.0 + p.g * p.g) / p.L, 0.5), kExactTolerance);
}

TEST(OptimalClosedForm, AgreesWithExactPropagator) {
  const Pendulum p = pendulum(7.0);
  for (const Task task : {Task::kBrake, Task::kAccelerate}) {
    const double T = 0.75 * p.period();
    const OptimalSolution exact = solve_optimal_exact(p, task, 1.05, T);
    ASSERT_TRUE(exact.well_conditioned);
    const IntegrationConstants C = integration_constants(p, task, 1.05, T);
    const ClosedFormCoefficients cf = closed_form_coefficients(p);
    for (int i = 0; i <= 20; ++i) {
      const double t = T * i / 20.0;
      const CostateVector X = optimal_state_at(exact, t);
      const Eigen::Vector4d closed = closed_form_basis(p, cf, t) * C;
      EXPECT_NEAR(closed[0], X[0], kExactTolerance);
      EXPECT_NEAR(closed[1], X[1], kExactTolerance);
      EXPECT_NEAR(closed[2], X[2], kExactTolerance);
      EXPECT_NEAR(closed[3], control_row(p) * X, kExactTolerance);
    }
  }
}

TEST(OptimalExact, ResidualAndCost) {
  for (const double L : paper2::kLengths) {
    const Pendulum p = pendulum(L);
    for (const double factor : {1.0, 0.75}) {
      const OptimalSolution s = solve_optimal_exact(p, Task::kBrake, 1.05, factor * p.period());
      const CostateVector end = optimal_state_at(s, s.T);
      EXPECT_LT(std::abs(end[0]), kResidualTolerance);
      EXPECT_LT(std::abs(end[1]), kResidualTolerance);
      EXPECT_LT(std::abs(end[2]), kResidualTolerance);
      // Van Loan cost against composite Simpson on the exact trajectory (2000 intervals, error < 1e-12).
      const int n = 2000;
      double sum = 0.0;
      const ControlRow c = control_row(p);
      for (int i = 0; i <= n; ++i) {
        const CostateVector X = optimal_state_at(s, s.T * i / n);
        const double u = c * X;
        sum += 0.5 * (X[0] * X[0] + X[1] * X[1] + u * u) * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
      }
      EXPECT_NEAR(optimal_cost(s), sum * s.T / (3.0 * n), 1e-11);
    }
  }
}

TEST(OptimalExact, IllConditionedShortAndLongTimes) {
  const Pendulum p = pendulum(7.0);
  EXPECT_TRUE(solve_optimal_exact(p, Task::kBrake, 1.0, 0.5).well_conditioned);
  const OptimalSolution s = solve_optimal_exact(p, Task::kBrake, 1.0, 0.05);
  EXPECT_FALSE(s.well_conditioned);
  EXPECT_GT(s.condition_number, kMaxBoundaryConditionNumber);
  EXPECT_TRUE(solve_optimal_exact(p, Task::kBrake, 1.0, 200.0).well_conditioned);
  EXPECT_FALSE(solve_optimal_exact(p, Task::kBrake, 1.0, 300.0).well_conditioned);  // exp(2 a T) growth
  expect_throws_with([&] { solve_optimal_exact(p, Task::kBrake, 1.0, 0.0); },
                     "solve_optimal_exact: T must be finite and > 0, got 0");
}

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

TEST(Manoeuvre, RobustnessCurveIsZeroAtTheExactLength) {
  for (const Method method :
       {Method::kAdaptive, Method::kDigital, Method::kOptimal, Method::kZv, Method::kZvd}) {
    const Manoeuvre m = plan_manoeuvre(request(method, 7.0, 1.05, 5.0));
    EXPECT_LT(residual_sway(m, 0.0), kResidualTolerance) << method_name(method);
    EXPECT_GT(residual_sway(m, 0.2), 1e-4) << method_name(method);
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
  Rk45Options options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  ASSERT_EQ(rk45_integrate(rhs, 0.0, m.T, z, options).status, IntegrationStatus::kSuccess);
  const SwayState end = terminal_state(m, actual);
  EXPECT_NEAR(end[0], z[6], 1e-10);
  EXPECT_NEAR(end[1], z[7], 1e-10);
}

TEST(Manoeuvre, BadRequestsNameTheValue) {
  expect_throws_with([] { plan_manoeuvre(request(Method::kAdaptive, -1.0, 1.0)); },
                     "L must be finite and > 0, got -1");
  expect_throws_with([] { plan_manoeuvre(request(Method::kAdaptive, 7.0, -0.5)); },
                     "V must be finite and >= 0, got -0.5");
  expect_throws_with([] { plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0)); }, "needs T");
  expect_throws_with([] { plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0, -3.0)); },
                     "T must be finite and > 0, got -3");
  expect_throws_with([] { parse_method("fast"); }, "unknown method 'fast'");
}

TEST(Manoeuvre, NumericalOutcomesAreStatuses) {
  // An ill-conditioned boundary-value problem (T too short or too long) and an infeasible bound are
  // outcomes of a valid request: statuses, as solve_optimal_exact() reports well_conditioned.
  for (const double T : {0.05, 300.0, 1e4, 1e12}) {
    const Manoeuvre m = plan_manoeuvre(request(Method::kOptimal, 7.0, 1.0, T));
    EXPECT_EQ(m.status, PlanStatus::kIllConditioned) << T;
    EXPECT_FALSE(m.optimal.well_conditioned);
    EXPECT_TRUE(m.optimal.initial.allFinite());
  }
  ManoeuvreRequest r = request(Method::kOptimal, 7.0, 1.05, 5.3);
  r.u_max = 0.05;
  const Manoeuvre m = plan_manoeuvre(r);
  EXPECT_EQ(m.status, PlanStatus::kInfeasible);
  EXPECT_GT(m.shortest_feasible_T, 5.3);
  EXPECT_EQ(plan_manoeuvre(request(Method::kOptimal, 7.0, 1.05, 5.3)).status, PlanStatus::kPlanned);
}

TEST(Manoeuvre, OverflowIsNeverUninitialised) {
  // Tiny L overflows exp(A T): the condition number is infinite (never read from an SVD of a
  // non-finite matrix, whose singular values Eigen leaves unset), the costates are 0, not garbage.
  const OptimalSolution s = solve_optimal_exact(pendulum(1e-300), Task::kBrake, 1.05, 5.0);
  EXPECT_EQ(s.condition_number, INFINITY);
  EXPECT_FALSE(s.well_conditioned);
  EXPECT_TRUE(s.initial.allFinite());
  EXPECT_EQ(plan_manoeuvre(request(Method::kOptimal, 1e-300, 1.05, 5.0)).status, PlanStatus::kIllConditioned);
  // A piecewise plan with an extreme V or L is planned, but its summary says it overflowed.
  EXPECT_FALSE(summarize(plan_manoeuvre(request(Method::kAdaptive, 7.0, 1e300)), TrolleyData{}).finite());
  EXPECT_FALSE(summarize(plan_manoeuvre(request(Method::kAdaptive, 1e-300, 1.05)), TrolleyData{}).finite());
  EXPECT_TRUE(summarize(plan_manoeuvre(request(Method::kAdaptive, 7.0, 1.05)), TrolleyData{}).finite());
}

}  // namespace
}  // namespace liftdyn::crane
