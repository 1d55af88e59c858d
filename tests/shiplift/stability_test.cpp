#include "liftdyn/shiplift/stability.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <limits>
#include <random>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// Relative agreement of a polynomial built from eigenvalues with an LU determinant: both are
/// backward stable, the comparison is limited by the conditioning of the 14 roots (about 1e-10).
constexpr double kPolynomialTolerance = 1e-8;

ComplexStateVector roots_minus_one_to_fourteen() {
  ComplexStateVector roots;
  for (int k = 0; k < kNumStates; ++k) roots(k) = -(k + 1.0);
  return roots;
}

double evaluate(const PolynomialCoefficients& b, double r) {
  double value = 0.0;
  for (int i = 0; i <= kPolynomialDegree; ++i) value = value * r + b(i);
  return value;
}

TEST(CharacteristicPolynomial, ExpansionOfKnownRootsIsExact) {
  // prod_{k=1}^{14} (r + k): b1 = 105, b14 = 14!, b2 = sum_{i<j} i j = (105^2 - 1015) / 2 = 5005.
  const PolynomialCoefficients b = characteristic_polynomial(roots_minus_one_to_fourteen());
  EXPECT_EQ(b(0), 1.0);
  EXPECT_EQ(b(1), 105.0);
  EXPECT_EQ(b(2), 5005.0);
  EXPECT_EQ(b(14), 87178291200.0);
}

TEST(CharacteristicPolynomial, MatchesDeterminantOfRIMinusA) {
  const LiftParameters p = test::goupitan();
  for (double a : {12.0, 18.0, 36.2, 80.0}) {
    const StateMatrix A = state_matrix(p, a);
    const PolynomialCoefficients b = characteristic_polynomial(eigenvalues(A));
    for (double r : {-20.0, -1.5, 0.3, 2.0, 7.0, 25.0}) {
      const double det = (r * StateMatrix::Identity() - A).partialPivLu().determinant();
      EXPECT_TRUE(test::RelNear(evaluate(b, r), det, kPolynomialTolerance)) << "a = " << a << ", r = " << r;
    }
  }
}

TEST(CharacteristicPolynomial, B14IsDetMinusAAndTheReportSaysSo) {
  const StabilityReport report = analyze_stability(state_matrix(test::goupitan(), 36.2));
  EXPECT_LT(report.b14_determinant_mismatch, kPolynomialTolerance);
}

TEST(Balance, KeepsEigenvaluesAndEqualisesNorms) {
  const StateMatrix A = state_matrix(test::goupitan(), 36.2);
  const StateMatrix B = balance(A);
  EXPECT_LT(B.norm(), A.norm());
  const ComplexStateVector lambda = eigenvalues(A);
  Eigen::EigenSolver<StateMatrix> plain(A, false);
  for (int i = 0; i < kNumStates; ++i) {
    double nearest = 1e300;
    for (int j = 0; j < kNumStates; ++j)
      nearest = std::min(nearest, std::abs(plain.eigenvalues()(j) - lambda(i)));
    EXPECT_LT(nearest, 1e-8 * std::max(1.0, std::abs(lambda(i))));
  }
}

TEST(Eigenvalues, SpectralAbscissaOfTheMatrixIsThatOfTheSortedEigenvalues) {
  const LiftParameters p = test::goupitan();
  for (double a : {5.0, 18.0, 36.2, 500.0}) {
    const StateMatrix A = state_matrix(p, a);
    EXPECT_EQ(spectral_abscissa(A), spectral_abscissa(eigenvalues(A))) << a;
    EXPECT_EQ(spectral_abscissa(A), eigenvalues(A)(0).real()) << "sorted by decreasing real part";
  }
}

TEST(Eigenvalues, NonFiniteMatrixIsACallerError) {
  StateMatrix A = state_matrix(test::goupitan(), 30.0);
  A(3, 4) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(eigenvalues(A), std::invalid_argument);
  EXPECT_THROW(modal_table(A, DofVector::Ones()), std::invalid_argument);
}

TEST(Descartes, CountsSignChangesSkippingZeros) {
  PolynomialCoefficients b = PolynomialCoefficients::Ones();
  EXPECT_EQ(descartes_sign_changes(b), 0);
  b(14) = -1.0;
  EXPECT_EQ(descartes_sign_changes(b), 1);
  b(5) = 0.0;
  b(6) = -2.0;
  EXPECT_EQ(descartes_sign_changes(b), 3);
  // A relative-zero coefficient is skipped when scales are given.
  PolynomialCoefficients c = PolynomialCoefficients::Ones();
  c(3) = -1e-14;
  EXPECT_EQ(descartes_sign_changes(c), 2);
  EXPECT_EQ(descartes_sign_changes(c, PolynomialCoefficients::Ones()), 0);
}

TEST(Hurwitz, LowOrderDeterminantsHaveTheirClosedForms) {
  const PolynomialCoefficients b = characteristic_polynomial(roots_minus_one_to_fourteen());
  const HurwitzDeterminants h = hurwitz_determinants(b);
  EXPECT_TRUE(test::RelNear(h.delta[0].value(), b(1), 1e-12));
  EXPECT_TRUE(test::RelNear(h.delta[1].value(), b(1) * b(2) - b(0) * b(3), 1e-12));
  const double delta3 = b(3) * (b(1) * b(2) - b(0) * b(3)) - b(1) * (b(1) * b(4) - b(0) * b(5));
  EXPECT_TRUE(test::RelNear(h.delta[2].value(), delta3, 1e-11));
  EXPECT_TRUE(h.all_positive);
}

TEST(Hurwitz, DetectsARightHalfPlanePair) {
  ComplexStateVector roots = roots_minus_one_to_fourteen();
  roots(0) = {0.1, 3.0};
  roots(1) = {0.1, -3.0};
  const PolynomialCoefficients b = characteristic_polynomial(roots);
  const HurwitzDeterminants h = hurwitz_determinants(b, coefficient_scales(roots));
  EXPECT_FALSE(h.all_positive);
  EXPECT_EQ(hurwitz_verdict(b, coefficient_scales(roots), h), Verdict::kUnstable);
  EXPECT_EQ(spectral_verdict(roots, StateVector::Zero()), Verdict::kUnstable);
}

TEST(Hurwitz, NoOverflowAtSiScale) {
  // Determinants of degree 13 of the SI-unit lift polynomial exceed 1e84 in the paper; the log form
  // keeps every one finite.
  const StabilityReport report = analyze_stability(state_matrix(test::goupitan(), 36.2));
  for (const ScaledValue& d : report.hurwitz.delta) {
    EXPECT_TRUE(std::isfinite(d.log10_abs));
    EXPECT_EQ(d.sign, 1);
  }
  EXPECT_TRUE(report.hurwitz.all_positive);
  EXPECT_EQ(report.verdict, Verdict::kStable);
  EXPECT_TRUE(report.verdicts_agree);
}

TEST(Verdict, HurwitzAgreesWithSpectralAbscissaOverASeededSweep) {
  const LiftParameters p = test::goupitan();
  const double a_cr = a_cr_eigen(p).a_cr;
  std::mt19937 rng(20181);  // fixed seed: the same sweep every run
  std::uniform_real_distribution<double> distance(2.0, 120.0);
  int stable = 0, unstable = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double a = distance(rng);
    if (std::abs(a - a_cr) < 1e-6 * a_cr) continue;  // the marginal point itself
    const StabilityReport report = analyze_stability(state_matrix(p, a));
    EXPECT_TRUE(report.verdicts_agree) << "a = " << a << ": spectral " << enum_name(report.verdict)
                                       << ", Hurwitz " << enum_name(report.hurwitz_verdict);
    EXPECT_EQ(report.verdict, a > a_cr ? Verdict::kStable : Verdict::kUnstable) << "a = " << a;
    EXPECT_EQ(report.sign_changes == 0, a > a_cr) << "a = " << a;
    (a > a_cr ? stable : unstable)++;
  }
  EXPECT_GT(stable, 50);
  EXPECT_GT(unstable, 10);
}

TEST(Verdict, UndampedLiftIsMarginalAboveTheCriticalDistance) {
  const StabilityReport report = analyze_stability(state_matrix(test::goupitan().undamped(), 36.2));
  EXPECT_EQ(report.verdict, Verdict::kMarginal);
  EXPECT_EQ(report.hurwitz_verdict, Verdict::kMarginal);
}

TEST(ModalTable, SevenOscillatingModesWithPhysicalDampingRatios) {
  const LiftParameters p = test::goupitan();
  const SecondOrderSystem s = assemble_second_order(p, p.a0);
  const std::vector<Mode> modes = modal_table(state_matrix(s), s.M.diagonal());
  ASSERT_EQ(modes.size(), 7u);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    EXPECT_GT(modes[i].damping_ratio, 0.0);
    EXPECT_LT(modes[i].damping_ratio, 0.2);
    if (i > 0) {
      EXPECT_GE(modes[i].natural_frequency, modes[i - 1].natural_frequency);
    }
  }
  // The slowest mode is the sloshing of the water (theta), near sqrt(10 g h / L^2) scaled by inertia.
  EXPECT_EQ(modes.front().dominant_dof, Dof::kTheta);
}

}  // namespace
}  // namespace liftdyn
