// Tests of the sampled time response (include/liftdyn/simulation.hpp).
#include "liftdyn/shiplift/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/model.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(Simulation, PaperInitialStateIsSectionFour) {
  const StateVector x0 = paper_initial_state();
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  EXPECT_DOUBLE_EQ(x0(position_index(Dof::kAlpha)), 0.24 * kDegree);
  EXPECT_DOUBLE_EQ(x0(position_index(Dof::kTheta)), 0.2 * kDegree);
  StateVector rest = x0;
  rest(position_index(Dof::kAlpha)) = 0.0;
  rest(position_index(Dof::kTheta)) = 0.0;
  EXPECT_EQ(rest, StateVector::Zero());
}

TEST(Simulation, InitialStatePlacesPositionsAndVelocities) {
  DofVector q = DofVector::Zero();
  DofVector v = DofVector::Zero();
  q(static_cast<int>(Dof::kY2)) = 0.5;
  v(static_cast<int>(Dof::kPhi1)) = -2.0;
  const StateVector x = initial_state(q, v);
  EXPECT_EQ(x(position_index(Dof::kY2)), 0.5);
  EXPECT_EQ(x(velocity_index(Dof::kPhi1)), -2.0);
  EXPECT_EQ(x.cwiseAbs().sum(), 2.5);
  // A trajectory row: t, then each position (not a velocity) under its degree of freedom's name.
  const std::vector<FieldValue> row = field_values(SimulationSample{1.5, x});
  ASSERT_EQ(row.size(), 1u + kNumDof);
  EXPECT_EQ(row[0], FieldValue(1.5));
  EXPECT_EQ(row[1 + static_cast<int>(Dof::kPhi1)], FieldValue(0.0));  // its velocity is -2
  EXPECT_EQ(row[1 + static_cast<int>(Dof::kY2)], FieldValue(0.5));
  EXPECT_STREQ(find_field<SimulationSample>("y2").unit, "m");
  EXPECT_STREQ(find_field<SimulationSample>("alpha").unit, "rad");
}

TEST(Simulation, SamplesEveryDtFromZeroToEnd) {
  const LiftParameters p = test::goupitan();
  SimulationOptions options;
  options.t_end = 20.0;
  options.dt = 0.1;
  for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kCvode, IntegratorKind::kExact}) {
    options.integrator.kind = kind;
    const Simulation s = simulate(state_matrix(p, p.a0), paper_initial_state(), options);
    ASSERT_EQ(s.summary.status, numerics::IntegrationStatus::kSuccess) << s.summary.message;
    ASSERT_EQ(s.t.size(), 201u);
    ASSERT_EQ(s.x.size(), 201u);
    EXPECT_EQ(s.t.front(), 0.0);
    EXPECT_DOUBLE_EQ(s.t[57], 5.7);
    EXPECT_EQ(s.t.back(), 20.0);
    EXPECT_EQ(s.x.front(), paper_initial_state());
  }
}

TEST(Simulation, DampedLiftAtA0Decays) {
  // Stable and damped at a0 (Table 1's n > 1): the pitch angle has shrunk after 500 s.
  const LiftParameters p = test::goupitan();
  SimulationOptions options;
  options.dt = 1.0;
  options.integrator.kind = IntegratorKind::kExact;
  const Simulation s = simulate(state_matrix(p, p.a0), paper_initial_state(), options);
  ASSERT_EQ(s.x.size(), 501u);
  const int alpha = position_index(Dof::kAlpha);
  EXPECT_LT(std::abs(s.x.back()(alpha)), 0.5 * std::abs(s.x.front()(alpha)));
}

// Issue 9 item 1: RK45 stalled at t = 428 s (one million steps) on GouPitan2 at a = 16 m, because the
// chamber heave y1 is zero in exact arithmetic there and its error weight asked to resolve rounding.
TEST(Simulation, EveryIntegratorCarriesADivergingLiftToTheEnd) {
  const LiftParameters p = test::goupitan();
  for (double a : {16.0, 10.0}) {
    const StateMatrix A = state_matrix(p, a);
    SimulationOptions options;
    options.dt = 1.0;
    options.integrator.kind = IntegratorKind::kExact;
    const Simulation exact = simulate(A, paper_initial_state(), options);
    ASSERT_EQ(exact.summary.status, numerics::IntegrationStatus::kSuccess) << exact.summary.message;
    ASSERT_EQ(exact.x.size(), 501u);
    const int alpha = position_index(Dof::kAlpha);
    EXPECT_GT(std::abs(exact.x.back()(alpha)), 1e10) << "a = " << a << " m must diverge";
    for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kCvode}) {
      options.integrator.kind = kind;
      const Simulation s = simulate(A, paper_initial_state(), options);
      ASSERT_EQ(s.summary.status, numerics::IntegrationStatus::kSuccess)
          << enum_name(kind) << " at a = " << a << ": " << s.summary.message;
      ASSERT_EQ(s.x.size(), 501u);
      EXPECT_TRUE(test::RelNear(s.x.back()(alpha), exact.x.back()(alpha), 1e-4)) << enum_name(kind);
    }
  }
}

TEST(Simulation, StopOnDivergenceEndsWhereThePitchNormDoubles) {
  const LiftParameters p = test::goupitan();
  SimulationOptions options;
  options.stop_on_divergence = true;
  const StateVector x0 = paper_initial_state();
  const double norm0 = std::hypot(x0(position_index(Dof::kAlpha)), x0(position_index(Dof::kTheta)));
  for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kCvode, IntegratorKind::kExact}) {
    options.integrator.kind = kind;
    const Simulation s = simulate(state_matrix(p, 16.0), x0, options);
    EXPECT_TRUE(s.stopped_on_divergence) << s.summary.message;
    EXPECT_EQ(s.summary.status, numerics::IntegrationStatus::kStopped);
    EXPECT_NEAR(s.summary.t_final, 26.7, 0.15) << enum_name(kind);
    EXPECT_NE(s.summary.message.find("stopped on divergence at t = "), std::string::npos);
    // Every row but the last (the exact propagator's stop step is a grid point) is below the threshold.
    for (std::size_t k = 0; k + 1 < s.x.size(); ++k)
      EXPECT_LT(std::hypot(s.x[k](position_index(Dof::kAlpha)), s.x[k](position_index(Dof::kTheta))),
                2.0 * norm0);
    // A stable design is not stopped.
    const Simulation stable = simulate(state_matrix(p, p.a0), x0, options);
    EXPECT_FALSE(stable.stopped_on_divergence);
    EXPECT_EQ(stable.summary.status, numerics::IntegrationStatus::kSuccess) << stable.summary.message;
  }
  // The rule needs a pitch disturbance to watch.
  DofVector q0 = DofVector::Zero();
  q0(static_cast<int>(Dof::kY1)) = 0.01;
  EXPECT_THROW(simulate(state_matrix(p, 16.0), initial_state(q0), options), std::invalid_argument);
  options.divergence_factor = 1.0;
  EXPECT_THROW(simulate(state_matrix(p, 16.0), x0, options), std::invalid_argument);
}

// Issue 10 item 2: the squared norm overflowed to inf >= inf, so the run counted as "stopped" (6 472 of
// 10 001 rows, exit 0), and alpha0 = 1e200 stopped at t = 0.
TEST(Simulation, AHugeButFiniteResponseIsNotStoppedAndAnOverflowIsSaidSo) {
  const LiftParameters p = test::goupitan();
  SimulationOptions options;
  options.t_end = 1000.0;
  options.integrator.kind = IntegratorKind::kExact;
  const Simulation undamped = simulate(state_matrix(p.undamped(), 1.0), paper_initial_state(), options);
  EXPECT_EQ(undamped.summary.status, numerics::IntegrationStatus::kSuccess) << undamped.summary.message;
  EXPECT_EQ(undamped.x.size(), 10001u);
  DofVector q0 = DofVector::Zero();
  q0(static_cast<int>(Dof::kAlpha)) = 1e200;
  for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kExact}) {
    options.integrator.kind = kind;
    options.t_end = 10.0;
    const Simulation big = simulate(state_matrix(p, 1.0), initial_state(q0), options);
    EXPECT_EQ(big.summary.status, numerics::IntegrationStatus::kSuccess) << big.summary.message;
    EXPECT_EQ(big.x.size(), 101u);
    options.t_end = 1000.0;
    const Simulation overflow = simulate(state_matrix(p, 1.0), initial_state(q0), options);
    EXPECT_EQ(overflow.summary.status, numerics::IntegrationStatus::kOverflow)
        << enum_name(kind) << ": " << overflow.summary.message;
    EXPECT_TRUE(overflow.summary.failed());
    EXPECT_GT(overflow.summary.t_final, 400.0);
    EXPECT_LT(overflow.x.size(), 10001u);
    for (const StateVector& x : overflow.x) EXPECT_TRUE(x.allFinite());
  }
}

TEST(Simulation, BadOptionsThrow) {
  SimulationOptions options;
  options.dt = 0.0;
  try {
    simulate(StateMatrix::Zero(), paper_initial_state(), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dt must be finite and > 0"), std::string::npos) << e.what();
  }
  // Grids too large to hold are refused with their size, before any allocation.
  options.dt = 1e-300;
  EXPECT_THROW(simulate(StateMatrix::Zero(), paper_initial_state(), options), std::invalid_argument);
  options.dt = 0.1;
  options.t_end = 1e12;
  EXPECT_THROW(simulate(StateMatrix::Zero(), paper_initial_state(), options), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
