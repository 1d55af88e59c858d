#include "liftdyn/shiplift/stability.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <iostream>
#include <limits>
#include <random>

#include "liftdyn/numerics/schur_conditions.hpp"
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

// The modes are numbered 1.. in table order, and the modes table's fields read each mode's members.
TEST(ModalTable, ModesAreNumberedAndTheirFieldsReadTheMode) {
  const LiftParameters p = test::goupitan();
  const SecondOrderSystem s = assemble_second_order(p, p.a0);
  const std::vector<Mode> modes = modal_table(state_matrix(s), s.M.diagonal());
  for (std::size_t i = 0; i < modes.size(); ++i) EXPECT_EQ(modes[i].number, static_cast<int>(i + 1));
  const Mode& m = modes.back();
  EXPECT_EQ(
      field_values(m),
      (std::vector<FieldValue>{std::int64_t{7}, m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_frequency,
                               m.damping_ratio, std::string(enum_name(m.dominant_dof))}));
  EXPECT_STREQ(find_field<Mode>("natural_frequency").unit, "rad/s");
}

// The Hurwitz rows are Delta_1..Delta_13 in order; a zero determinant has no log10_abs and one that
// overflows double no value.
TEST(Hurwitz, RowsFollowTheDeterminantsAndTheirFieldsSayWhatIsMissing) {
  const StabilityReport r = analyze_stability(state_matrix(test::goupitan(), 36.2));
  const std::vector<HurwitzDeterminant> rows = hurwitz_rows(r.hurwitz);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kPolynomialDegree - 1));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].k, static_cast<int>(k + 1));
    EXPECT_EQ(rows[k].delta.log10_abs, r.hurwitz.delta[k].log10_abs);
    EXPECT_EQ(rows[k].relative_uncertainty, r.hurwitz.relative_uncertainty[k]);
  }
  HurwitzDeterminant h{3, ScaledValue{0, 0.0}, 0.5};
  auto get = [&](const char* name) { return find_field<HurwitzDeterminant>(name).get(h); };
  EXPECT_EQ(get("k"), FieldValue(std::int64_t{3}));
  EXPECT_EQ(get("sign"), FieldValue(std::int64_t{0}));
  EXPECT_EQ(get("log10_abs"), FieldValue());
  EXPECT_EQ(get("value"), FieldValue(0.0));
  h.delta = ScaledValue{-1, 400.0};  // -1e400: beyond double
  EXPECT_EQ(get("log10_abs"), FieldValue(400.0));
  EXPECT_EQ(get("value"), FieldValue());
  EXPECT_EQ(get("relative_uncertainty"), FieldValue(0.5));
}

// The report's scalar fields: an unresolved hurwitz_positive is nothing, the verdicts their names.
TEST(StabilityReport, FieldsReadTheReport) {
  const LiftParameters p = test::partly_damped_designs().find("X28").parameters;
  const StabilityReport r = analyze_stability(state_matrix(p, 14.007930970709484));
  auto get = [&](const char* name) { return find_field<StabilityReport>(name).get(r); };
  EXPECT_EQ(get("spectral_abscissa"), FieldValue(r.spectral_abscissa));
  EXPECT_EQ(get("b14_determinant_mismatch"), FieldValue(r.b14_determinant_mismatch));
  EXPECT_EQ(get("sign_changes"), FieldValue(std::int64_t{r.sign_changes}));
  EXPECT_EQ(get("hurwitz_positive"), FieldValue(Flag()));
  EXPECT_EQ(get("verdict"), FieldValue(std::string(enum_name(r.verdict))));
  EXPECT_EQ(get("hurwitz_verdict"), FieldValue(std::string(enum_name(r.hurwitz_verdict))));
  EXPECT_EQ(get("hurwitz_resolved"), FieldValue(Flag(false)));
  EXPECT_EQ(get("verdicts_agree"), FieldValue(Flag(r.verdicts_agree)));
  const StabilityReport stable = analyze_stability(state_matrix(test::goupitan(), 36.2));
  EXPECT_EQ(find_field<StabilityReport>("hurwitz_positive").get(stable), FieldValue(Flag(true)));
}

// Item 6 of the certified-answers review: X28 at a = 14.007930970709484 m has every computed Delta_k > 0
// but Delta_10..13 with relative uncertainties 5e7..5e8: hurwitz_positive was true, now unresolved.
TEST(Hurwitz, PositiveIsUnresolvedWhereTheSignsAreNotCertified) {
  const LiftParameters p = test::partly_damped_designs().find("X28").parameters;
  const StabilityReport r = analyze_stability(state_matrix(p, 14.007930970709484));
  EXPECT_TRUE(r.hurwitz.all_positive);
  EXPECT_FALSE(r.hurwitz_resolved);
  EXPECT_GE(*std::max_element(r.hurwitz.relative_uncertainty.begin(), r.hurwitz.relative_uncertainty.end()),
            1.0);
  EXPECT_EQ(r.hurwitz.positive, TriState::kUnresolved);
  EXPECT_EQ(analyze_stability(state_matrix(test::goupitan(), 36.2)).hurwitz.positive, TriState::kTrue);
  EXPECT_STREQ(enum_name(TriState::kUnresolved), "unresolved");
}

// Item 7: GouPitan2 with K x 1e6 (a0 = 36.2 m, a_cr = 2.61 m) was marginal: the slow pair's Re = -3.4e-7
// lies inside its first-order bound 6.2e-7 (||B|| grows with K). The verified disc decides it.
TEST(BoundedSpectrum, TheStiffVariantOfGouPitan2IsCertifiedStable) {
  LiftParameters p = test::goupitan();
  p.K *= 1e6;
  const BoundedSpectrum s = bounded_spectrum(state_matrix(p, p.a0));
  EXPECT_EQ(spectral_verdict(s.eigenvalues, s.error_bounds), Verdict::kStable);
  EXPECT_EQ(is_stable(spectral_verdict(state_matrix(p, p.a0))), TriState::kTrue);
  int slow = 0;
  for (int i = 1; i < kNumStates; ++i)
    if (std::abs(s.eigenvalues(i).real()) < std::abs(s.eigenvalues(slow).real())) slow = i;
  EXPECT_LT(s.error_bounds(slow), 0.1 * std::abs(s.eigenvalues(slow).real()));
}

// An undamped lift has its eigenvalues on the imaginary axis (M q'' + S q = 0): every verified disc must
// keep points of both half-planes, and the verdict stays marginal (stable_at_a0 unresolved, not false).
TEST(BoundedSpectrum, UndampedEigenvaluesKeepTheAxisInsideTheirDiscs) {
  for (const LiftRecord& r : test::bundled_lifts().lifts) {
    const LiftParameters p = r.parameters.undamped();
    const BoundedSpectrum s = bounded_spectrum(state_matrix(p, p.a0));
    for (int i = 0; i < kNumStates; ++i)
      EXPECT_LE(std::abs(s.eigenvalues(i).real()), s.error_bounds(i)) << p.name << " " << s.eigenvalues(i);
    EXPECT_EQ(is_stable(spectral_verdict(s.eigenvalues, s.error_bounds)), TriState::kUnresolved) << p.name;
  }
}

/// The verdict of Eigen's QR in long double (64-bit significand, 2^11 times finer than double) on the
/// balanced matrix, each eigenvalue with its own first-order bound 14 u_ld ||B||_F kappa_i (kappa from
/// the double Schur form, doubled for the second-order term): an independent higher-precision reference.
/// Also checks that every disc of bounded_spectrum() holds the reference eigenvalue nearest its centre.
Verdict long_double_reference(const StateMatrix& A, const BoundedSpectrum& s, const std::string& label) {
  const StateMatrix B = balance(A);
  bool converged = false;
  const auto c = numerics::eigenvalue_conditions<kNumStates>(B, converged);
  EXPECT_TRUE(converged) << label;
  using LongMatrix = Eigen::Matrix<long double, kNumStates, kNumStates>;
  const Eigen::EigenSolver<LongMatrix> qr(B.cast<long double>(), false);
  constexpr double u_ld = 0.5 * std::numeric_limits<long double>::epsilon();
  bool marginal = false, unstable = false;
  for (int i = 0; i < kNumStates; ++i) {
    const std::complex<double> l(static_cast<double>(qr.eigenvalues()(i).real()),
                                 static_cast<double>(qr.eigenvalues()(i).imag()));
    int k = 0;  // the condition of the double eigenvalue nearest l
    for (int j = 1; j < kNumStates; ++j)
      if (std::abs(c.eigenvalues(j) - l) < std::abs(c.eigenvalues(k) - l)) k = j;
    const double bound = 2.0 * kNumStates * u_ld * B.norm() * c.conditions(k);
    unstable = unstable || l.real() > bound;
    marginal = marginal || !(l.real() < -bound);
    double distance = std::numeric_limits<double>::infinity();
    for (int j = 0; j < kNumStates; ++j)
      distance = std::min(distance, std::abs(s.eigenvalues(j) - l) - s.error_bounds(j));
    EXPECT_LE(distance, bound) << label << ": the reference eigenvalue " << l << " is in no disc";
  }
  return unstable ? Verdict::kUnstable : marginal ? Verdict::kMarginal : Verdict::kStable;
}

/// Counts the unresolved verdicts at a0 of `designs`, checking each against the long double reference:
/// a certified verdict never contradicts it, and where the reference decides, the verdict decides too.
int unresolved_verdicts(const std::vector<LiftParameters>& designs) {
  int unresolved = 0;
  for (const LiftParameters& p : designs) {
    const StateMatrix A = state_matrix(p, p.a0);
    const BoundedSpectrum s = bounded_spectrum(A);
    const Verdict v = spectral_verdict(s.eigenvalues, s.error_bounds);
    const Verdict reference = long_double_reference(A, s, p.name);
    if (v == Verdict::kMarginal) ++unresolved;
    if (v != Verdict::kMarginal) {
      EXPECT_NE(reference, v == Verdict::kStable ? Verdict::kUnstable : Verdict::kStable) << p.name;
    }
    if (reference != Verdict::kMarginal) {
      EXPECT_EQ(v, reference) << p.name;
    }
  }
  return unresolved;
}

const std::vector<std::string> kScaledFields{"L", "h", "m1", "m2", "J1", "J2",     "J3",     "Js",    "Cs",
                                             "K", "C", "R",  "t1", "t2", "gamma1", "gamma2", "gamma3"};

// Item 7's target: on the bundled lifts, 300 random variants of GouPitan2 (every field times a factor
// log-uniform in [0.3, 3], seeded) and every bundled lift with K, C or Cs times 10^-6..10^6, every damped
// design gets a certified verdict at a0, and each agrees with the long double reference.
TEST(Verdict, EveryDampedVariantIsCertifiedAndAgreesWithAHigherPrecisionReference) {
  std::vector<LiftParameters> designs;
  for (const LiftRecord& r : test::bundled_lifts().lifts) {
    designs.push_back(r.parameters);
    for (const char* field : {"K", "C", "Cs"}) {
      for (int e = -6; e <= 6; ++e) {
        LiftParameters p = r.parameters;
        set_parameter_value(p, field, parameter_value(p, field) * std::pow(10.0, e));
        p.name = r.parameters.name + " " + field + " x 1e" + std::to_string(e);
        designs.push_back(p);
      }
    }
  }
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> log_factor(std::log(0.3), std::log(3.0));
  for (int k = 0; k < 300; ++k) {
    LiftParameters p = test::goupitan();
    for (const std::string& field : kScaledFields)
      set_parameter_value(p, field, parameter_value(p, field) * std::exp(log_factor(rng)));
    p.name = "random " + std::to_string(k);
    designs.push_back(p);
  }
  EXPECT_EQ(unresolved_verdicts(designs), 0);
}

// Designs with some gammas 0: X08 and X16 are stable at a0 (their verdict was marginal with the
// first-order bounds); on random partly damped variants the verdict never contradicts the reference and
// is unresolved only where the reference cannot decide either.
TEST(Verdict, PartlyDampedDesignsAreCertifiedWhereTheyAreStable) {
  const LiftTable table = test::partly_damped_designs();
  for (const char* name : {"X08", "X16"}) {
    const LiftParameters p = table.find(name).parameters;
    EXPECT_EQ(is_stable(spectral_verdict(state_matrix(p, p.a0))), TriState::kTrue) << name;
  }
  std::vector<LiftParameters> designs;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> log_factor(std::log(0.3), std::log(3.0));
  for (int k = 0; k < 100; ++k) {
    LiftParameters p = test::goupitan();
    for (const std::string& field : kScaledFields)
      set_parameter_value(p, field, parameter_value(p, field) * std::exp(log_factor(rng)));
    const int zeros = 1 + k % 6;  // a non-empty proper subset of the gammas set to 0
    if (zeros & 1) p.gamma1 = 0.0;
    if (zeros & 2) p.gamma2 = 0.0;
    if (zeros & 4) p.gamma3 = 0.0;
    p.name = "partly damped " + std::to_string(k);
    designs.push_back(p);
  }
  const int unresolved = unresolved_verdicts(designs);
  EXPECT_LT(unresolved, static_cast<int>(designs.size()));  // the gammas left reach most modes
  std::cout << unresolved << " of " << designs.size() << " partly damped variants unresolved\n";
}

// The cause named for a marginal verdict follows the lift's dampers (batch's stable_at_a0 message and the
// stability command's note).
TEST(Verdict, UnresolvedCauseNamesTheMissingDampers) {
  const LiftParameters p = test::goupitan();
  EXPECT_NE(unresolved_verdict_cause(p.undamped()).find("undamped modes (gamma1 = gamma2 = gamma3 = 0)"),
            std::string::npos);
  LiftParameters partly = p;
  partly.gamma2 = 0.0;
  EXPECT_NE(unresolved_verdict_cause(partly).find("some gamma is 0"), std::string::npos);
  EXPECT_NE(unresolved_verdict_cause(p).find("verified enclosure contains a point of Re = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace liftdyn
