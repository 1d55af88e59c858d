#include "liftdyn/shiplift/limit_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

UncertaintyProblem example_problem(UncertaintyCriterion criterion, double n_required = 1.85) {
  return make_uncertainty_problem(test::goupitan(),
                                  read_uncertainty_spec(LIFTDYN_DATA_DIR "/uncertainty_example.csv"),
                                  criterion, ModelVariant::kEq12, 1, 1, n_required);
}

TEST(LiftLimitState, ValueIsA0MinusNTimesTheSearchedCriticalDistance) {
  const LiftLimitState ls(example_problem(UncertaintyCriterion::kStatic));
  for (const std::vector<double>& u : {std::vector<double>(10, 0.0), std::vector<double>(10, 1.5),
                                       std::vector<double>{-2, 1, 0.5, -1, 2, -0.5, 1, -2, 0.3, 1}}) {
    const ModelInputs<double> x = ls.physical(u);
    // The bracketing search on det S of the assembled matrix: independent of the closed form.
    const CriticalDistance searched = a_cr_static_search(with_model_inputs(test::goupitan(), x));
    ASSERT_EQ(searched.status, CriticalStatus::kFound);
    EXPECT_NEAR(ls.value(x), x.a0 - 1.85 * searched.a_cr, 1e-8);
  }
  const LiftLimitState eq18(example_problem(UncertaintyCriterion::kEq18));
  const ModelInputs<double> x = eq18.physical(std::vector<double>(10, 0.7));
  EXPECT_NEAR(eq18.value(x), x.a0 - 1.85 * *a_cr_eq18(with_model_inputs(test::goupitan(), x)), 1e-10);
}

TEST(LiftLimitState, PhysicalAndStandardAreInverse) {
  const LiftLimitState ls(example_problem(UncertaintyCriterion::kStatic));
  const std::vector<double> u = {-3, 2.5, 0.1, -1, 1.2, -0.5, 3.5, -2, 0.3, 1};
  const std::vector<double> back = ls.standard(ls.physical(u));
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(back[i], u[i], 1e-7) << i;
}

/// Central differences of g in u.
std::vector<double> central_gradient(const numerics::StandardLimitState& g, std::vector<double> u, double h) {
  std::vector<double> d(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double u0 = u[i];
    u[i] = u0 + h;
    const double plus = g.value(u);
    u[i] = u0 - h;
    const double minus = g.value(u);
    u[i] = u0;
    d[i] = (plus - minus) / (2 * h);
  }
  return d;
}

TEST(LiftLimitState, AdGradientMatchesCentralDifferences) {
  for (UncertaintyCriterion c : {UncertaintyCriterion::kStatic, UncertaintyCriterion::kEq18}) {
    const LiftLimitState ls(example_problem(c));
    const numerics::StandardLimitState g = ls.standard_limit_state();
    const std::vector<double> u = {-1, 2, 0.5, -1, 1.2, -0.5, 0.8, -2, 0.3, 1};
    std::vector<double> ad(10);
    const double value = g.value_and_gradient(u, ad);
    EXPECT_EQ(value, g.value(u));
    const std::vector<double> fd = central_gradient(g, u, 1e-5);
    for (std::size_t i = 0; i < u.size(); ++i)
      EXPECT_NEAR(ad[i], fd[i], 1e-7 * (1 + std::abs(fd[i]))) << enum_name(c) << i;
  }
}

TEST(LiftLimitState, EigenCriterionAgreesWithTheStaticOneWhereItCertifiesIt) {
  // GouPitan2 is damped: a_cr_eigen is the static root (certified), so g and its gradient agree.
  const LiftLimitState eigen(example_problem(UncertaintyCriterion::kEigen)),
      st(example_problem(UncertaintyCriterion::kStatic));
  const numerics::StandardLimitState ge = eigen.standard_limit_state(), gs = st.standard_limit_state();
  const std::vector<double> u = {-1, 1, 0.5, -1, 1.2, -0.5, 0.8, -2, 0.3, 1};
  std::vector<double> de(10), ds(10);
  EXPECT_NEAR(ge.value_and_gradient(u, de), gs.value_and_gradient(u, ds), 1e-8);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(de[i], ds[i], 1e-4 * (1 + std::abs(ds[i]))) << i;
  EXPECT_EQ(eigen.evaluations(), 21u);  // 2 n + 1 for the central differences
}

TEST(LiftLimitState, NoCriticalDistanceIsNaNAndCounted) {
  const LiftLimitState ls(example_problem(UncertaintyCriterion::kStatic));
  ModelInputs<double> x = ls.physical(std::vector<double>(10, 0.0));
  x.t1 = 0.0;  // det S = 0 for every a
  EXPECT_TRUE(std::isnan(ls.value(x)));
  EXPECT_EQ(ls.model_failures(), 1u);
  EXPECT_EQ(ls.evaluations(), 1u);
}

}  // namespace
}  // namespace liftdyn
