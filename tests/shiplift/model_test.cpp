#include "liftdyn/shiplift/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using D = Dof;
constexpr int ix(Dof d) { return static_cast<int>(d); }

/// Potential energy of Eq. (11.1); with `appendix_a` the counterweight ropes also stretch with the
/// pitch, t2 K (R phi_i + y -/+ a alpha / 2), as Appendix A's C4, C5, C7, C11, C15 imply.
double potential_energy(const LiftParameters& p, double a, const DofVector& q, bool appendix_a) {
  const double f1 = q(ix(D::kPhi1)), f2 = q(ix(D::kPhi2)), al = q(ix(D::kAlpha));
  const double y1 = q(ix(D::kY1)), y2 = q(ix(D::kY2)), y3 = q(ix(D::kY3));
  const double cw = appendix_a ? 0.5 * a * al : 0.0;
  const double r1 = p.R * f1 - y1 - 0.5 * a * al, r2 = p.R * f2 - y1 + 0.5 * a * al;
  const double c1 = p.R * f1 + y2 - cw, c2 = p.R * f2 + y3 + cw;
  return 0.5 * p.K * (r1 * r1 + r2 * r2) + 0.5 * p.t2 * p.K * (c1 * c1 + c2 * c2) +
         0.5 * p.C * (f1 - f2) * (f1 - f2) + 0.5 * p.t1 * p.C * (f1 * f1 + f2 * f2);
}

/// Hessian of the quadratic energy by exact second differences (a quadratic has no truncation error).
DofMatrix energy_hessian(const LiftParameters& p, double a, bool appendix_a) {
  DofMatrix H;
  const DofVector zero = DofVector::Zero();
  for (int i = 0; i < kNumDof; ++i) {
    for (int j = 0; j < kNumDof; ++j) {
      DofVector ei = zero, ej = zero, eij = zero;
      ei(i) = 1.0;
      ej(j) = 1.0;
      eij(i) += 1.0;
      eij(j) += 1.0;
      H(i, j) = potential_energy(p, a, eij, appendix_a) - potential_energy(p, a, ei, appendix_a) -
                potential_energy(p, a, ej, appendix_a) + potential_energy(p, a, zero, appendix_a);
    }
  }
  return H;
}

/// Relative tolerance of comparing matrix entries of size ~1e10 assembled by different roundings.
constexpr double kAssemblyTolerance = 1e-12;

void expect_rows_equal(const DofMatrix& actual, const DofMatrix& expected, int row) {
  const double scale = expected.row(row).cwiseAbs().maxCoeff();
  for (int j = 0; j < kNumDof; ++j) {
    EXPECT_NEAR(actual(row, j), expected(row, j), kAssemblyTolerance * scale)
        << "row " << row << " col " << j;
  }
}

class ModelVariants : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(ModelVariants, MechanicalRowsAreTheHessianOfEq11Energy) {
  const LiftParameters p = test::goupitan();
  const double a = 25.0;
  const bool appendix_a = GetParam() == ModelVariant::kAppendixA;
  const SecondOrderSystem s = assemble_second_order(p, a, GetParam());
  const DofMatrix H = energy_hessian(p, a, appendix_a);
  for (Dof d : {D::kPhi1, D::kPhi2, D::kY1, D::kY2, D::kY3}) expect_rows_equal(s.S, H, ix(d));
  // The pitch row is the rope torque dV/dalpha plus the liquid's -Cs (alpha - theta) - Js ws2 theta.
  DofMatrix pitch = H;
  pitch(ix(D::kAlpha), ix(D::kAlpha)) -= p.Cs;
  pitch(ix(D::kAlpha), ix(D::kTheta)) += p.Cs - p.Js * p.sloshing_omega_squared();
  expect_rows_equal(s.S, pitch, ix(D::kAlpha));
}

TEST_P(ModelVariants, SloshingRowObeysEq5) {
  // theta'' - alpha'' = -(10 g h / L^2) theta for every state, Eq. (5).
  const LiftParameters p = test::goupitan();
  const StateMatrix A = state_matrix(p, 20.0, GetParam());
  for (int trial = 0; trial < 3; ++trial) {
    StateVector x;
    for (int i = 0; i < kNumStates; ++i) x(i) = std::sin(1.3 * i + trial) * (1.0 + i);
    const StateVector dx = A * x;
    const double theta = x(position_index(D::kTheta));
    const double lhs = dx(velocity_index(D::kTheta)) - dx(velocity_index(D::kAlpha));
    EXPECT_NEAR(lhs, -p.sloshing_omega_squared() * theta, 1e-9 * dx.cwiseAbs().maxCoeff());
  }
}

TEST_P(ModelVariants, StateMatrixIsTheFirstOrderFormOfEq12) {
  const LiftParameters p = test::goupitan();
  const SecondOrderSystem s = assemble_second_order(p, 30.0, GetParam());
  const StateMatrix A = state_matrix(s);
  StateVector x;
  for (int i = 0; i < kNumStates; ++i) x(i) = std::cos(0.7 * i) * (i + 1);
  DofVector q, v;
  for (int i = 0; i < kNumDof; ++i) {
    v(i) = x(2 * i);
    q(i) = x(2 * i + 1);
  }
  const DofVector acceleration = s.M.diagonal().cwiseInverse().asDiagonal() * (-(s.D * v) - s.S * q);
  const StateVector dx = A * x;
  for (int i = 0; i < kNumDof; ++i) {
    EXPECT_NEAR(dx(2 * i), acceleration(i), 1e-12 * acceleration.cwiseAbs().maxCoeff());
    EXPECT_EQ(dx(2 * i + 1), v(i));
  }
}

INSTANTIATE_TEST_SUITE_P(Model, ModelVariants,
                         ::testing::Values(ModelVariant::kEq12, ModelVariant::kAppendixA));

TEST(Model, AppendixAConstantsAsPrinted) {
  // Paper 1, Appendix A: C4, C5, C7, C10, C11, C15 (magnitudes of A's entries, printed signs in A).
  const LiftParameters p = test::goupitan();
  const double a = 22.0, J = p.J1 + p.J2, Jc = p.J3 + 2.0 * p.Js, w = p.sloshing_omega_squared();
  const StateMatrix A = state_matrix(p, a, ModelVariant::kAppendixA);
  const double C4 = a * p.K * (p.R + p.t2 * p.R) / (2.0 * J);
  const double C5 = a * p.K * (p.R + p.t2 * p.R) / (2.0 * Jc);
  const double C7 = (a * a * p.K * (1.0 + p.t2) - 2.0 * p.Cs) / (2.0 * Jc);
  const double C10 = (p.L * p.L * p.Cs - 10.0 * p.Js * 9.80665 * p.h) / (p.L * p.L * Jc);
  const double C11 = a * p.t2 * p.K / (2.0 * Jc);
  const double C15 = a * p.t2 * p.K / (2.0 * p.m2);
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kPhi1), position_index(D::kAlpha)), C4, 1e-14));
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kAlpha), position_index(D::kPhi1)), C5, 1e-14));
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kAlpha), position_index(D::kAlpha)), -C7, 1e-14));
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kAlpha), position_index(D::kTheta)), -C10, 1e-14));
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kAlpha), position_index(D::kY2)), C11, 1e-14));
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kY2), position_index(D::kAlpha)), C15, 1e-14));
  // The sloshing row of Eq. (5), not Appendix A's C12 = ws2 + Cs / Jc (see docs/model.md).
  EXPECT_TRUE(test::RelNear(A(velocity_index(D::kTheta), position_index(D::kTheta)),
                            -((p.J3 + p.Js) * w + p.Cs) / Jc, 1e-14));
}

TEST(Model, Eq12HasNoCounterweightPitchCoupling) {
  const StateMatrix A = state_matrix(test::goupitan(), 22.0, ModelVariant::kEq12);
  EXPECT_EQ(A(velocity_index(D::kAlpha), position_index(D::kY2)), 0.0);
  EXPECT_EQ(A(velocity_index(D::kY3), position_index(D::kAlpha)), 0.0);
}

TEST(Model, DampingEntersAsPrinted) {
  const LiftParameters p = test::goupitan();
  const SecondOrderSystem s = assemble_second_order(p, 30.0);
  EXPECT_EQ(s.D(ix(D::kPhi1), ix(D::kPhi1)), p.gamma1);
  EXPECT_EQ(s.D(ix(D::kTheta), ix(D::kAlpha)), p.gamma2);  // Eq. (12.4): gamma2 alpha'
  EXPECT_EQ(s.D(ix(D::kTheta), ix(D::kTheta)), 0.0);
  EXPECT_EQ(s.D(ix(D::kY3), ix(D::kY3)), p.gamma3);
  EXPECT_EQ(assemble_second_order(p.undamped(), 30.0).D.norm(), 0.0);
}

TEST(Model, RejectsBadDistanceAndParameters) {
  const LiftParameters p = test::goupitan();
  EXPECT_THROW(assemble_second_order(p, 0.0), std::invalid_argument);
  EXPECT_THROW(assemble_second_order(p, -1.0), std::invalid_argument);
  EXPECT_THROW(assemble_second_order(p, std::nan("")), std::invalid_argument);
  EXPECT_THROW(assemble_second_order(p, 1e300), std::invalid_argument);  // a^2 K overflows
  LiftParameters bad = p;
  bad.m1 = 0.0;
  EXPECT_THROW(assemble_second_order(bad, 10.0), std::invalid_argument);
}

TEST(Model, VariantNamesRoundTrip) {
  EXPECT_EQ(parse_enum<ModelVariant>("eq12"), ModelVariant::kEq12);
  EXPECT_EQ(parse_enum<ModelVariant>(enum_name(ModelVariant::kAppendixA)), ModelVariant::kAppendixA);
  EXPECT_THROW(parse_enum<ModelVariant>("eq13"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
