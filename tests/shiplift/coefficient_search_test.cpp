// Tests of coefficient_search.hpp: the even-quadratic structure of b_i(a), NLopt minima against a dense
// scan, the root of b14 against a_cr_static, bad input and thread independence.
#include "liftdyn/shiplift/coefficient_search.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::RelNear;

// Each computed b_i carries an error of about kCoefficientZeroRatio (1e-12) of its scale; the quadratic
// fit through two points amplifies it by (a3^2 + a^2) / (a2^2 - a1^2) < 10 here: 1e-10 of the scale.
constexpr double kStructureTolerance = 1e-10;
// NLopt's minimum may not be worse than the best of the scan by more than the coefficients' own error.
constexpr double kMinimumTolerance = 1e-10;
// Brent stops at relative 1e-13 on both searches; 1e-10 leaves the rounding of det S and b14 room.
constexpr double kRootTolerance = 1e-10;

TEST(CoefficientSearch, EveryCoefficientIsAnEvenQuadraticInA) {
  for (const ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
    const LiftParameters p = test::goupitan();
    const PolynomialCoefficients b1 = coefficients_at(p, 5.0, variant),
                                 b2 = coefficients_at(p, 15.0, variant);
    const PolynomialCoefficients b3 = coefficients_at(p, 40.0, variant);
    const PolynomialCoefficients scale = coefficient_scales(eigenvalues(state_matrix(p, 40.0, variant)));
    for (int i = 1; i <= kPolynomialDegree; ++i) {
      const double q = (b2(i) - b1(i)) / (15.0 * 15.0 - 5.0 * 5.0);
      const double predicted = b1(i) + q * (40.0 * 40.0 - 5.0 * 5.0);
      EXPECT_LE(std::abs(b3(i) - predicted), kStructureTolerance * scale(i)) << "b" << i;
    }
  }
}

TEST(CoefficientSearch, StiffnessDeterminantIsTheEvenQuadratic) {
  const LiftParameters p = test::goupitan();
  const EvenQuadratic q = stiffness_determinant_quadratic(p);
  for (const double a : {3.0, 18.0, 150.0}) {
    const double det = assemble_second_order(p, a).S.partialPivLu().determinant();
    // Two sampled LU determinants carry about 1e-15 relative error each; |c0| + |c2| a^2 bounds the size.
    EXPECT_LE(std::abs(q(a) - det), kStructureTolerance * (std::abs(q.c0) + std::abs(q.c2) * a * a)) << a;
  }
  EXPECT_EQ((EvenQuadratic{1.0, 2.0}.positive_root()), std::nullopt);
  EXPECT_EQ((EvenQuadratic{-8.0, 2.0}.positive_root()), 2.0);
}

// b_i = p_i + q_i a^2: with q_i > 0 the minimum is at the lower end, which the search only reaches to
// within micrometres; the reported argmin is that end exactly (a = 0 although the model is evaluated
// from kSmallestDistance), and with q_i < 0 the upper end.
TEST(CoefficientSearch, ArgminAtAnEndIsReportedAsThatEnd) {
  const LiftParameters p = test::goupitan();
  for (const auto& [a_min, a_max] : {std::pair{0.0, 200.0}, std::pair{10.0, 30.0}}) {
    CoefficientSearchOptions o;
    o.a_min = a_min;
    o.a_max = a_max;
    int checked = 0;
    for (const CoefficientMinimum& m : minimize_coefficients(p, o)) {
      const bool rising = coefficients_at(p, 20.0)(m.i) > coefficients_at(p, 10.0)(m.i);
      EXPECT_EQ(m.argmin, rising ? a_min : a_max) << "b" << m.i << " on [" << a_min << ", " << a_max << "]";
      ++checked;
    }
    EXPECT_EQ(checked, 5);
  }
}

TEST(CoefficientSearch, MinimaAgreeWithADenseScan) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const LiftParameters& p = record.parameters;
    for (const auto& [a_min, a_max] : {std::pair{0.0, 200.0}, std::pair{10.0, 30.0}}) {
      CoefficientSearchOptions o;
      o.a_min = a_min;
      o.a_max = a_max;
      const auto minima = minimize_coefficients(p, o);
      ASSERT_EQ(minima.size(), 5u);
      constexpr int kScan = 401;
      const double lower = std::max(a_min, kSmallestDistance);
      PolynomialCoefficients scan_min =
          PolynomialCoefficients::Constant(std::numeric_limits<double>::infinity());
      for (int k = 0; k < kScan; ++k) {
        scan_min = scan_min.cwiseMin(coefficients_at(p, lower + (a_max - lower) * k / (kScan - 1.0)));
      }
      for (const CoefficientMinimum& m : minima) {
        EXPECT_LE(m.min, scan_min(m.i) + kMinimumTolerance * m.scale) << p.name << " b" << m.i;
        EXPECT_GE(m.argmin, a_min);
        EXPECT_LE(m.argmin, a_max);
        EXPECT_NEAR(m.min, coefficients_at(p, std::max(m.argmin, lower))(m.i), kMinimumTolerance * m.scale);
        EXPECT_NE(m.summary.status, numerics::SearchStatus::kFailed) << m.summary.brief_report();
      }
    }
  }
}

TEST(CoefficientSearch, B14RootIsTheStaticCriticalDistance) {
  for (const auto& record : test::bundled_lifts().lifts) {
    for (const ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      const LiftParameters& p = record.parameters;
      CoefficientSearchOptions o;
      o.variant = variant;
      const numerics::RootSearchResult root = b14_root(p, o);
      ASSERT_EQ(root.status, numerics::RootStatus::kConverged) << p.name;
      CriticalDistanceOptions c;
      c.variant = variant;
      const CriticalDistance s = a_cr_static(p, c);
      ASSERT_EQ(s.status, CriticalStatus::kFound);
      EXPECT_TRUE(RelNear(root.root, s.a_cr, kRootTolerance)) << p.name;
      const auto closed = a_cr_static_closed_form(p, variant);
      ASSERT_TRUE(closed.has_value());
      EXPECT_TRUE(RelNear(*closed, s.a_cr, kRootTolerance)) << p.name;
      EXPECT_LT(coefficients_at(p, 0.99 * root.root, variant)(kPolynomialDegree), 0.0);
      EXPECT_GT(coefficients_at(p, 1.01 * root.root, variant)(kPolynomialDegree), 0.0);
    }
  }
}

TEST(CoefficientSearch, CurveStartsAtZeroAndMatchesPointEvaluations) {
  const LiftParameters p = test::goupitan();
  const CoefficientCurve c = coefficient_curve(p, 0.0, 30.0, 31);
  ASSERT_EQ(c.a.size(), 31u);
  EXPECT_EQ(c.a.front(), 0.0);
  EXPECT_EQ(c.a.back(), 30.0);
  EXPECT_EQ(c.b[0], coefficients_at(p, kSmallestDistance));
  EXPECT_EQ(c.b[10], coefficients_at(p, 10.0));
  const CoefficientCurve serial = coefficient_curve(p, 0.0, 30.0, 31, ModelVariant::kEq12, 1);
  for (std::size_t k = 0; k < c.a.size(); ++k) EXPECT_EQ(c.b[k], serial.b[k]);
  // A row of coeff-curve: a, then b10..b14 by their index (not b0..b4, not the reverse order).
  const CoefficientCurvePoint point{c.a[10], c.b[10]};
  EXPECT_EQ(field_values(point), (std::vector<FieldValue>{c.a[10], c.b[10](10), c.b[10](11), c.b[10](12),
                                                          c.b[10](13), c.b[10](14)}));
  EXPECT_STREQ(field_table<CoefficientCurvePoint>().back().unit, "1/s^14");
}

// The default grid of `coeff-curve` and Python's coeff_curve() is Fig. 3's: a = 0 .. 30 m every 0.1 m.
TEST(CoefficientSearch, DefaultCurveGridIsFigure3s) {
  const CoefficientCurve c = coefficient_curve(test::goupitan(), kCurveFrom, kCurveTo, kCurveSteps);
  ASSERT_EQ(c.a.size(), 301u);
  EXPECT_EQ(c.a.front(), 0.0);
  EXPECT_EQ(c.a.back(), 30.0);
  EXPECT_NEAR(c.a[1], 0.1, 1e-15);
}

TEST(CoefficientSearch, ResultDoesNotDependOnThreads) {
  const LiftParameters p = test::goupitan();
  CoefficientSearchOptions one, many;
  one.threads = 1;
  many.threads = 5;
  const auto a = minimize_coefficients(p, one), b = minimize_coefficients(p, many);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].min, b[k].min);
    EXPECT_EQ(a[k].argmin, b[k].argmin);
  }
}

TEST(CoefficientSearch, RejectsBadIntervals) {
  const LiftParameters p = test::goupitan();
  EXPECT_THROW(coefficient_curve(p, 0.0, 30.0, 2'000'000'000), std::invalid_argument);
  CoefficientSearchOptions o;
  o.a_min = -1.0;
  EXPECT_THROW(minimize_coefficients(p, o), std::invalid_argument);
  o.a_min = 50.0;
  o.a_max = 10.0;
  EXPECT_THROW(minimize_coefficients(p, o), std::invalid_argument);
  EXPECT_THROW(b14_root(p, o), std::invalid_argument);
  o.a_min = 10.0;
  o.a_max = 10.0;
  EXPECT_THROW(minimize_coefficients(p, o), std::invalid_argument);
  o.a_max = std::nan("");
  EXPECT_THROW(minimize_coefficients(p, o), std::invalid_argument);
  o = {};
  o.threads = -1;
  EXPECT_THROW(minimize_coefficients(p, o), std::invalid_argument);
  EXPECT_THROW(coefficient_curve(p, 0.0, 30.0, 1), std::invalid_argument);
  EXPECT_THROW(coefficient_curve(p, 30.0, 0.0, 10), std::invalid_argument);
  LiftParameters bad = p;
  bad.K = -1.0;
  EXPECT_THROW(minimize_coefficients(bad), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(CoefficientSearch, B14RootCheckPairsTheRootWithTheStaticCriticalDistance) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const B14RootCheck check = b14_root_check(record.parameters);
    ASSERT_TRUE(check.b14_zero && check.a_cr_static && check.relative_difference) << record.parameters.name;
    EXPECT_EQ(*check.b14_zero, b14_root(record.parameters).root);
    EXPECT_EQ(*check.a_cr_static, a_cr_static(record.parameters).a_cr);
    EXPECT_LT(*check.relative_difference, 1e-9) << record.parameters.name;
  }
  // No root of b14 on [a_min, a_max] below the critical distance: nothing to compare.
  CoefficientSearchOptions above;
  above.a_min = 30.0;
  above.a_max = 40.0;
  const B14RootCheck none = b14_root_check(test::goupitan(), above);
  EXPECT_FALSE(none.b14_zero.has_value());
  EXPECT_FALSE(none.relative_difference.has_value());
  // Its fields: nothing where a value does not exist, the root search's status by name.
  EXPECT_EQ(find_field<B14RootCheck>("b14_root").get(none), FieldValue());
  EXPECT_EQ(find_field<B14RootCheck>("root_relative_difference").get(none), FieldValue());
  EXPECT_EQ(find_field<B14RootCheck>("b14_root_status").get(none),
            FieldValue(std::string(enum_name(none.root.status))));
  EXPECT_EQ(find_field<B14RootCheck>("a_cr_static").get(none), field_number(none.a_cr_static));
}

// A minimum's fields: i, the minimum, where, its scale, the search's status and every evaluation.
TEST(CoefficientSearch, MinimumFieldsCountGlobalAndLocalEvaluations) {
  const CoefficientMinimum m = minimize_coefficients(test::goupitan()).back();
  EXPECT_EQ(field_values(m),
            (std::vector<FieldValue>{
                std::int64_t{14}, m.min, m.argmin, m.scale, std::string(enum_name(m.summary.status)),
                std::int64_t{m.summary.global_evaluations + m.summary.local_evaluations}}));
}

}  // namespace
}  // namespace liftdyn
