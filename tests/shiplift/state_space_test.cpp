#include "liftdyn/shiplift/state_space.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <stdexcept>

#include "liftdyn/constants.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

constexpr int ix(Dof d) { return static_cast<int>(d); }

/// Relative tolerance of sums of terms of size ~1e10 formed in different orders.
constexpr double kRoundingTolerance = 1e-10;

/// Every input and output, the model and a state and load drawn from `seed`.
struct Case {
  LiftParameters p;
  double a;
  ModelVariant variant;
  StateSpaceModel model;
  StateVector X;
  Eigen::VectorXd u;
};

Case make_case(ModelVariant variant, unsigned seed) {
  Case c{test::goupitan(), 25.0, variant, {}, {}, {}};
  c.model = state_space(c.p, c.a, every_load_input(), every_response_output(), variant);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < kNumStates; ++i) c.X(i) = 1e-3 * unit(rng);
  c.u.resize(static_cast<Eigen::Index>(every_load_input().size()));
  c.u << 0.5 * unit(rng), 1e7 * unit(rng), 1e6 * unit(rng), 1e6 * unit(rng);  // m/s^2, N m, N m, N m
  return c;
}

double output(const Case& c, const StateVector& X, const Eigen::VectorXd& u, ResponseOutput which) {
  const auto k = static_cast<Eigen::Index>(which);  // every output, in table order
  return (c.model.C.row(k) * X + c.model.D.row(k) * u)(0, 0);
}

double input(const Case& c, LoadInput which) { return c.u(static_cast<Eigen::Index>(which)); }

/// The pitching moment of the ropes on the chamber, -dV/dalpha of Eq. (11.1) without the water:
/// (a/2)(F1 - F2), plus (a/2)(Fcw1 - Fcw2) where the counterweight ropes see the pitch (appendix-a).
double rope_pitch_moment(const Case& c, const StateVector& X) {
  double moment =
      0.5 * c.a *
      (output(c, X, c.u, ResponseOutput::kRopeForce1) - output(c, X, c.u, ResponseOutput::kRopeForce2));
  if (c.variant == ModelVariant::kAppendixA) {
    moment += 0.5 * c.a *
              (output(c, X, c.u, ResponseOutput::kCounterweightRopeForce1) -
               output(c, X, c.u, ResponseOutput::kCounterweightRopeForce2));
  }
  return moment;
}

class Variants : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(Variants, StateMatrixIsTheUnforcedModelBitForBit) {
  const Case c = make_case(GetParam(), 1);
  EXPECT_EQ(c.model.A, state_matrix(c.p, c.a, GetParam()));
  for (int i = 0; i < kNumDof; ++i) EXPECT_EQ(c.model.B.row(position_index(static_cast<Dof>(i))).norm(), 0.0);
}

// Eq. (5) with the body force of the accelerated frame: theta'' - alpha'' = -w (theta + u_g / g); no
// other load moves the surface relative to the chamber.
TEST_P(Variants, SloshingObeysEq5ForcedByTheGroundAccelerationOnly) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Case c = make_case(GetParam(), seed);
    const StateVector Xdot = c.model.A * c.X + c.model.B * c.u;
    const double w = c.p.sloshing_omega_squared();
    const double theta = c.X(position_index(Dof::kTheta));
    const double expected = -w * (theta + input(c, LoadInput::kGroundAcceleration) / kStandardGravity);
    const double actual = Xdot(velocity_index(Dof::kTheta)) - Xdot(velocity_index(Dof::kAlpha));
    EXPECT_NEAR(actual, expected, kRoundingTolerance * std::abs(Xdot(velocity_index(Dof::kAlpha))) + 1e-300)
        << "seed " << seed;
  }
}

// The chamber's own moment balance, written with J3 (not the Jc of the eliminated form): J3 alpha'' +
// gamma2 alpha' = rope moment + the water's moment of Eq. (10) (the sloshing-moment output) + the
// chamber moment. Checks the alpha rows of A and B and the outputs against each other.
TEST_P(Variants, ChamberPitchBalancesRopesWaterAndLoadAtEveryState) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Case c = make_case(GetParam(), seed);
    const StateVector Xdot = c.model.A * c.X + c.model.B * c.u;
    const double lhs =
        c.p.J3 * Xdot(velocity_index(Dof::kAlpha)) + c.p.gamma2 * c.X(velocity_index(Dof::kAlpha));
    const double rhs = rope_pitch_moment(c, c.X) + output(c, c.X, c.u, ResponseOutput::kSloshingMoment) +
                       input(c, LoadInput::kChamberMoment);
    EXPECT_NEAR(lhs, rhs, kRoundingTolerance * (std::abs(lhs) + std::abs(rhs))) << "seed " << seed;
  }
}

// The mechanical rows of S q are the virtual work of the output forces (Eq. 11.1): dV/dphi1 = R (F1 +
// Fcw1) + T_shaft + t1 C phi1, dV/dy1 = -(F1 + F2), dV/dy2 = Fcw1, dV/dy3 = Fcw2.
TEST_P(Variants, HoistAndHeaveRowsAreTheVirtualWorkOfTheOutputForces) {
  const Case c = make_case(GetParam(), 7);
  const SecondOrderSystem s = assemble_second_order(c.p, c.a, GetParam());
  DofVector q;
  for (int i = 0; i < kNumDof; ++i) q(i) = c.X(position_index(static_cast<Dof>(i)));
  const DofVector Sq = s.S * q;
  const auto y = [&](ResponseOutput o) { return output(c, c.X, c.u, o); };
  const double f1 = y(ResponseOutput::kRopeForce1), f2 = y(ResponseOutput::kRopeForce2);
  const double cw1 = y(ResponseOutput::kCounterweightRopeForce1),
               cw2 = y(ResponseOutput::kCounterweightRopeForce2);
  const double shaft = y(ResponseOutput::kShaftTorque);
  const double phi1 = y(ResponseOutput::kHoistRotation1), phi2 = y(ResponseOutput::kHoistRotation2);
  const double tol = kRoundingTolerance * Sq.cwiseAbs().maxCoeff();
  EXPECT_NEAR(Sq(ix(Dof::kPhi1)), c.p.R * (f1 + cw1) + shaft + c.p.t1 * c.p.C * phi1, tol);
  EXPECT_NEAR(Sq(ix(Dof::kPhi2)), c.p.R * (f2 + cw2) - shaft + c.p.t1 * c.p.C * phi2, tol);
  EXPECT_NEAR(Sq(ix(Dof::kY1)), -(f1 + f2), tol);
  EXPECT_NEAR(Sq(ix(Dof::kY2)), cw1, tol);
  EXPECT_NEAR(Sq(ix(Dof::kY3)), cw2, tol);
  EXPECT_EQ(y(ResponseOutput::kChamberPitch), q(ix(Dof::kAlpha)));
  EXPECT_EQ(y(ResponseOutput::kSloshing1), q(ix(Dof::kTheta)));
  EXPECT_EQ(y(ResponseOutput::kChamberHeave), q(ix(Dof::kY1)));
}

// Constant loads, the static state X = -A^-1 B u (a below a_cr, so S is regular): the surface stands
// at theta = -u_g / g, the ropes carry the water's overturning moment and the chamber moment, no
// net vertical force, and each hoist's torque is balanced by its ropes and shafts.
TEST_P(Variants, StaticResponseToConstantLoadsIsInEquilibrium) {
  const Case c = make_case(GetParam(), 3);
  const StateVector X = -c.model.A.fullPivLu().solve(c.model.B * c.u);
  const auto y = [&](ResponseOutput o) { return output(c, X, c.u, o); };
  const double u_g = input(c, LoadInput::kGroundAcceleration);
  EXPECT_TRUE(test::RelNear(X(position_index(Dof::kTheta)), -u_g / kStandardGravity, 1e-9));
  const double water = y(ResponseOutput::kSloshingMoment);
  EXPECT_NEAR(water, c.p.Cs * (X(position_index(Dof::kAlpha)) - X(position_index(Dof::kTheta))),
              1e-9 * std::abs(water));
  const double chamber_moment = input(c, LoadInput::kChamberMoment);
  EXPECT_NEAR(rope_pitch_moment(c, X) + water + chamber_moment, 0.0, 1e-9 * std::abs(chamber_moment));
  const double f1 = y(ResponseOutput::kRopeForce1), f2 = y(ResponseOutput::kRopeForce2);
  EXPECT_NEAR(f1 + f2, 0.0, 1e-9 * std::abs(f1));
  EXPECT_NEAR(y(ResponseOutput::kCounterweightRopeForce1), 0.0, 1e-9 * std::abs(f1));
  const double torque1 = input(c, LoadInput::kHoistTorque1);
  EXPECT_TRUE(test::RelNear(
      c.p.R * f1 + y(ResponseOutput::kShaftTorque) + c.p.t1 * c.p.C * y(ResponseOutput::kHoistRotation1),
      torque1, 1e-8));
}

INSTANTIATE_TEST_SUITE_P(StateSpace, Variants,
                         ::testing::Values(ModelVariant::kEq12, ModelVariant::kAppendixA),
                         [](const auto& info) {
                           return std::string(enum_name(info.param)) == "eq12" ? "Eq12" : "AppendixA";
                         });

TEST(StateSpace, ColumnsAndRowsFollowTheOrderAsked) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel all = state_space(p, 25.0, every_load_input(), every_response_output());
  const StateSpaceModel two = state_space(p, 25.0, {LoadInput::kHoistTorque2, LoadInput::kGroundAcceleration},
                                          {ResponseOutput::kSloshingMoment, ResponseOutput::kShaftTorque});
  EXPECT_EQ(two.B.col(0), all.B.col(static_cast<Eigen::Index>(LoadInput::kHoistTorque2)));
  EXPECT_EQ(two.B.col(1), all.B.col(static_cast<Eigen::Index>(LoadInput::kGroundAcceleration)));
  EXPECT_EQ(two.C.row(0), all.C.row(static_cast<Eigen::Index>(ResponseOutput::kSloshingMoment)));
  EXPECT_EQ(two.D(0, 1), all.D(static_cast<Eigen::Index>(ResponseOutput::kSloshingMoment),
                               static_cast<Eigen::Index>(LoadInput::kGroundAcceleration)));
  EXPECT_EQ(two.D.row(1).norm(), 0.0);  // a shaft torque has no feedthrough
  const StateSpaceModel none = state_space(p, 25.0, {}, {});
  EXPECT_EQ(none.B.cols(), 0);
  EXPECT_EQ(none.C.rows(), 0);
}

TEST(StateSpace, NamesAndUnitsOfStates) {
  EXPECT_EQ(state_name(0), "phi1_rate");
  EXPECT_EQ(state_name(5), "alpha");
  EXPECT_EQ(state_name(13), "y3");
  EXPECT_STREQ(state_unit(0), "rad/s");
  EXPECT_STREQ(state_unit(9), "m");
  EXPECT_STREQ(state_unit(8), "m/s");
  EXPECT_STREQ(unit_of(LoadInput::kGroundAcceleration), "m/s^2");
  EXPECT_STREQ(unit_of(ResponseOutput::kCounterweightRopeForce2), "N");
  EXPECT_STREQ(unit_of(ResponseOutput::kSloshingMoment), "N m");
}

TEST(StateSpace, RefusesARepeatedNameAndBadDistances) {
  const LiftParameters p = test::goupitan();
  try {
    state_space(p, 25.0, {LoadInput::kChamberMoment, LoadInput::kChamberMoment}, {});
    FAIL() << "a repeated input was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "input 'chamber-moment' is given twice");
  }
  EXPECT_THROW(state_space(p, 25.0, {}, {ResponseOutput::kShaftTorque, ResponseOutput::kShaftTorque}),
               std::invalid_argument);
  EXPECT_THROW(state_space(p, 0.0, every_load_input(), every_response_output()), std::invalid_argument);
  EXPECT_THROW(state_space(p, std::nan(""), every_load_input(), every_response_output()),
               std::invalid_argument);
  LiftParameters bad = p;
  bad.L = -1.0;
  EXPECT_THROW(load_vector(bad, LoadInput::kGroundAcceleration), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
