#include "liftdyn/shiplift/static_criterion.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(StaticCriterion, DeterminantIsTheEvenQuadraticForBothVariants) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const LiftParameters& p = record.parameters;
    const auto q = stiffness_determinant_coefficients(model_inputs(p));
    for (const ModelVariant v : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      for (double a : {0.5, 7.0, 18.0, 40.0, 300.0}) {
        SCOPED_TRACE(record.parameters.name + " a = " + std::to_string(a));
        const double det = assemble_second_order(p, a, v).S.determinant();
        EXPECT_TRUE(test::RelNear(q.c0 + q.c2 * a * a, det, 1e-9));
      }
    }
  }
}

TEST(StaticCriterion, ClosedFormAgreesWithTheBracketingSearch) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const LiftParameters& p = record.parameters;
    SCOPED_TRACE(p.name);
    const StaticCriticalDistance c = static_critical_distance(model_inputs(p));
    ASSERT_EQ(c.status, CriticalStatus::kFound);
    const CriticalDistance search = a_cr_static_search(p);
    ASSERT_EQ(search.status, CriticalStatus::kFound);
    EXPECT_TRUE(test::RelNear(c.a_cr, search.a_cr, 2e-13));
    // a_cr = a'' sqrt(1 + K R^2 / ((2 + t1) C)) with a'' of Eq. (29).
    EXPECT_TRUE(test::RelNear(
        c.a_cr, a_dprime_eq29(p) * std::sqrt(1.0 + p.K * p.R * p.R / ((2.0 + p.t1) * p.C)), 1e-15));
    EXPECT_EQ(a_cr_static(p).a_cr, c.a_cr);
  }
}

TEST(StaticCriterion, StatusesAtTheEdgesOfTheRange) {
  ModelInputs<double> x = model_inputs(test::goupitan());
  EXPECT_EQ(static_critical_distance(x, 1e-3, 10.0).status, CriticalStatus::kUnstableAtMaximum);
  EXPECT_EQ(static_critical_distance(x, 20.0, 1000.0).status, CriticalStatus::kNoCrossing);
  x.t1 = 0.0;  // det S = 0 for every a
  EXPECT_EQ(static_critical_distance(x).status, CriticalStatus::kFailed);
}

TEST(StaticCriterion, HugeStiffnessDoesNotOverflowTheClosedForm) {
  // K R^2 overflows for K = 1e308; the root does not: a_cr^2 -> 2 Cs R^2 / ((2 + t1) C).
  LiftParameters p = test::goupitan();
  p.K = 1e308;
  const CriticalDistance c = a_cr_static(p);
  ASSERT_EQ(c.status, CriticalStatus::kFound) << c.message;
  EXPECT_TRUE(test::RelNear(c.a_cr, std::sqrt(2.0 * p.Cs * p.R * p.R / ((2.0 + p.t1) * p.C)), 1e-15));
  p.Cs = 1e308;  // 2 Cs / K is fine, 2 Cs R^2 overflows: a failure that says so, not "t1 = 0"
  const CriticalDistance overflow = a_cr_static(p);
  EXPECT_EQ(overflow.status, CriticalStatus::kFailed);
  EXPECT_NE(overflow.message.find("beyond the range of double"), std::string::npos) << overflow.message;
}

}  // namespace
}  // namespace liftdyn
