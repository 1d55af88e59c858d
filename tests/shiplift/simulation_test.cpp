// Tests of the sampled time response (include/liftdyn/simulation.hpp).
#include "liftdyn/shiplift/simulation.hpp"

#include <gtest/gtest.h>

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

TEST(Simulation, BadOptionsThrow) {
  SimulationOptions options;
  options.dt = 0.0;
  try {
    simulate(StateMatrix::Zero(), paper_initial_state(), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulate: dt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liftdyn
