#include "liftdyn/shiplift/design_formulas.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// Published values of paper 1, Table 1 are printed to 0.01 m.
constexpr double kTable1Resolution = 0.01;

TEST(DesignFormulas, GouPitanADoublePrimeAndAPrimeOfTable1) {
  const LiftParameters p = test::goupitan();
  EXPECT_NEAR(a_dprime_eq29(p), 17.83, kTable1Resolution);
  ASSERT_TRUE(a_prime_eq23(p));
  EXPECT_NEAR(*a_prime_eq23(p), 18.09, kTable1Resolution);
}

TEST(DesignFormulas, Eq18MatchesAnIndependentEvaluation) {
  // Eq. (18) and Eqs. (19.1)-(19.5) written out again from the paper, term by term.
  const double J3 = 9.2e8, Js = 5.97e8, Cs = 4.77e9, L = 71.0, h = 2.5, t1 = 2.0, t2 = 4.0, K = 3.0e7,
               C = 1.5e9, g = 9.80665;
  const LiftParameters p = test::goupitan();
  const double R = p.R;
  const double s = 10.0 * g * h / (L * L);
  const double shaft = K * R * R * (1 + t2) + (1 + t1) * C;
  const double A1 = ((J3 + 2 * Js) * s + Cs) * shaft;
  const double A2 = (Cs - Js * s) * shaft;
  const double B1 = (1 + t1) * C - t2 * K * R * R;
  const double B2 = K * K * R * R * (t2 * t2 - 1) - t2 * K * C * (1 + t1) -
                    (1 + t2) * t2 * t2 * K * K * K * R * R * R * R / shaft;
  const double B3 = t2 * t2 * K * K * R * R * R * R * (3 * Js * s + J3 * s);
  const double expected =
      std::sqrt(2 * Cs * ((A1 - A2) * B1 + B3) / (K * (1 + t2) * ((A1 - A2) * B1 + B3) + (A1 - A2) * B2));
  ASSERT_TRUE(a_cr_eq18(p));
  EXPECT_TRUE(test::RelNear(*a_cr_eq18(p), expected, 1e-13));
  // And it is 18.24 m, not Table 1's 18.73 m (docs/reproduction.md).
  EXPECT_NEAR(*a_cr_eq18(p), 18.24, kTable1Resolution);
}

TEST(DesignFormulas, Eq18DoesNotDependOnJ3JsHOrL) {
  // A1 - A2 = (J3 + 3 Js) s Q and B3 ~ (3 Js + J3) s: the common factor cancels in Eq. (18).
  const LiftParameters p = test::goupitan();
  LiftParameters q = p;
  q.J3 *= 3.0;
  q.Js *= 0.5;
  q.h *= 2.0;
  q.L *= 0.7;
  EXPECT_TRUE(test::RelNear(*a_cr_eq18(q), *a_cr_eq18(p), 1e-12));
}

TEST(DesignFormulas, Eq18WithT2ZeroIsEq23) {
  LiftParameters p = test::goupitan();
  p.t2 = 0.0;
  EXPECT_TRUE(test::RelNear(*a_cr_eq18(p), *a_prime_eq23(p), 1e-12));
}

TEST(DesignFormulas, Eq23HasNoRealValueWhenTheShaftIsTooSoft) {
  LiftParameters p = test::goupitan();
  p.C = p.K * p.R * p.R / (1.0 + p.t1) * 0.99;  // K R^2 >= (1 + t1) C
  EXPECT_FALSE(a_prime_eq23(p));
  EXPECT_FALSE(xi_eq30(p));
}

TEST(DesignFormulas, Eq24IsOneWithoutCounterweightRopes) {
  EXPECT_TRUE(test::RelNear(*eta_eq24(test::goupitan(), 0.0), 1.0, 1e-15));
}

TEST(DesignFormulas, ExactDerivativeOfEq24MatchesFiniteDifferences) {
  const LiftParameters p = test::goupitan();
  for (double t2 : {0.5, 2.0, 4.0, 8.0}) {
    const double h = 1e-5;
    const double fd = (*eta_eq24(p, t2 + h) - *eta_eq24(p, t2 - h)) / (2 * h);
    EXPECT_TRUE(test::RelNear(*deta_dt2_exact(p, t2), fd, 1e-7)) << "t2 = " << t2;
  }
}

TEST(DesignFormulas, PrintedEq25IsNotTheDerivativeOfEq24) {
  // A finding recorded in docs/model.md: Eq. (25) as printed differs from d eta / d t2 (and from
  // d eta^2 / d t2) by far more than rounding.
  const LiftParameters p = test::goupitan();
  const double t2 = 4.0;
  const double exact = *deta_dt2_exact(p, t2);
  EXPECT_GT(std::abs(deta_dt2_eq25(p, t2) - exact), 0.5 * exact);
}

TEST(DesignFormulas, ExtremaOfEtaZeroItsDerivative) {
  const LiftParameters p = test::goupitan();
  const auto extrema = t2_extrema_of_eta(p);
  ASSERT_TRUE(extrema);
  int checked = 0;
  for (double t2 : *extrema) {
    const auto eta = eta_eq24(p, t2);
    if (!eta) continue;  // outside the domain of Eq. (24)
    ++checked;
    const double h = 1e-4 * std::max(1.0, std::abs(t2));
    const double slope = (*eta_eq24(p, t2 + h) - *eta_eq24(p, t2 - h)) / (2 * h);
    EXPECT_LT(std::abs(slope), 1e-6) << "t2' = " << t2;
  }
  EXPECT_GE(checked, 1) << "no extreme point inside the domain of Eq. (24): nothing was checked";
  // Both far outside 0 <= t2 <= 10: eta increases with t2 in practice (paper 1, Sec. 3.2).
  EXPECT_TRUE((*extrema)[1] > 10.0 && (*extrema)[0] < 0.0);
  EXPECT_TRUE(t2_extrema_eq26_printed(p));
}

TEST(DesignFormulas, Eq31IsTheDerivativeOfEq30) {
  LiftParameters p = test::goupitan();
  const double C = p.C, h = 1e-4 * C;
  p.C = C + h;
  const double up = *xi_eq30(p);
  p.C = C - h;
  const double down = *xi_eq30(p);
  p.C = C;
  EXPECT_TRUE(test::RelNear(*dxi_dC_eq31(p), (up - down) / (2 * h), 1e-7));
}

TEST(DesignFormulas, Eq32RopeStiffness) {
  // 48 ropes of 80 mm at E = 4.91e10 Pa over 120 m.
  EXPECT_TRUE(
      test::RelNear(rope_stiffness_eq32(4.91e10, 0.08, 48, 120), 4.91e10 * M_PI * 0.0016 * 48 / 120, 1e-15));
  EXPECT_THROW(rope_stiffness_eq32(4.91e10, 0.0, 48, 120), std::invalid_argument);
  EXPECT_THROW(rope_stiffness_eq32(4.91e10, 0.08, 48, -1), std::invalid_argument);
}

TEST(DesignFormulas, SafetyFactorOfTable1) { EXPECT_NEAR(safety_factor(36.2, 18.73), 1.93, 0.005); }

}  // namespace
}  // namespace liftdyn
