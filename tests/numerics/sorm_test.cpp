#include "liftdyn/numerics/sorm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "liftdyn/numerics/distributions.hpp"
#include "support/standard_limit_states.hpp"

namespace liftdyn::numerics {
namespace {

using testing::paraboloid_limit_state;
using testing::paraboloid_pf_3d;

TEST(Sorm, GradientDifferenceHessianOfAParaboloidIsExact) {
  const StandardLimitState g = paraboloid_limit_state(3.0, 0.4, 3);
  std::uint64_t evaluations = 0;
  const auto H = gradient_difference_hessian(g, {0.3, -0.2, 3.0}, kHessianStep, evaluations);
  EXPECT_EQ(evaluations, 6u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(H[i][j], i == j && i < 2 ? 0.4 : 0.0, 1e-10) << i << j;
}

TEST(Sorm, CurvedSurfacesAgainstTheExactPfOfAParaboloid) {
  for (double kappa : {-0.15, 0.1, 0.4}) {
    const double beta = 3.0;
    const StandardLimitState g = paraboloid_limit_state(beta, kappa, 3);
    const FormResult f = form(g);
    ASSERT_EQ(f.status, FormStatus::kConverged);
    std::uint64_t evaluations = 0;
    const SormEstimate s =
        sorm(f.points[0], gradient_difference_hessian(g, f.points[0].u, kHessianStep, evaluations));
    ASSERT_EQ(s.curvatures.size(), 2u);
    for (double k : s.curvatures) EXPECT_NEAR(k, kappa, 1e-8);
    const double exact = paraboloid_pf_3d(beta, kappa);
    ASSERT_TRUE(s.breitung && s.hohenbichler && s.tvedt);
    // FORM is off by the curvature factor; the second-order formulas recover it.
    const double form_error = std::abs(f.pf() / exact - 1.0);
    EXPECT_GT(form_error, 0.2) << kappa;
    EXPECT_LT(std::abs(*s.tvedt / exact - 1.0), 0.03) << kappa << " exact " << exact << " tvedt " << *s.tvedt;
    std::printf("beta 3 kappa %g: exact %.5g FORM %.5g Breitung %.5g Hohenbichler %.5g Tvedt %.5g\n", kappa,
                exact, f.pf(), *s.breitung, *s.hohenbichler, *s.tvedt);
    EXPECT_LT(std::abs(*s.hohenbichler / exact - 1.0), form_error / 2) << kappa;
    EXPECT_LT(std::abs(*s.breitung / exact - 1.0), form_error / 2) << kappa;
    EXPECT_LT(std::abs(*s.tvedt / exact - 1.0), form_error / 5) << kappa;
  }
}

TEST(Sorm, BreitungBecomesExactAsBetaGrows) {
  const double kappa = 0.2;
  double previous = 1.0;
  for (double beta : {2.0, 4.0, 8.0}) {
    const StandardLimitState g = paraboloid_limit_state(beta, kappa, 3);
    const FormResult f = form(g);
    std::uint64_t evaluations = 0;
    const SormEstimate s =
        sorm(f.points[0], gradient_difference_hessian(g, f.points[0].u, kHessianStep, evaluations));
    const double error = std::abs(*s.breitung / paraboloid_pf_3d(beta, kappa) - 1.0);
    EXPECT_LT(error, previous) << beta;
    previous = error;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(Sorm, StrongInwardCurvatureLeavesTheFormulasEmpty) {
  // kappa = -0.5 at beta = 3: 1 + beta kappa < 0, the sphere of radius beta curves less.
  const StandardLimitState g = paraboloid_limit_state(3.0, -0.5, 3);
  const FormResult f = form(g);
  if (f.status == FormStatus::kConverged && std::abs(f.points[0].u[2] - 3.0) < 1e-6) {
    std::uint64_t evaluations = 0;
    const SormEstimate s =
        sorm(f.points[0], gradient_difference_hessian(g, f.points[0].u, kHessianStep, evaluations));
    EXPECT_FALSE(s.breitung);
    EXPECT_FALSE(s.tvedt);
  } else {
    // The point (0, 0, 3) is then no minimum of |u|: FORM leaves it for a nearer point.
    EXPECT_LT(std::abs(f.points[0].beta), 3.0);
  }
}

TEST(Sorm, FailingOriginCorrectsTheSafeDomain) {
  // g = -(paraboloid): failure where the paraboloid is safe; Pf = 1 - Pf(paraboloid).
  const StandardLimitState p = paraboloid_limit_state(2.0, 0.2, 3);
  StandardLimitState g;
  g.dimension = 3;
  g.value = [p](const std::vector<double>& u) { return -p.value(u); };
  g.value_and_gradient = [p](const std::vector<double>& u, std::vector<double>& d) {
    const double v = p.value_and_gradient(u, d);
    for (double& x : d) x = -x;
    return -v;
  };
  const FormResult f = form(g);
  ASSERT_EQ(f.status, FormStatus::kConverged);
  EXPECT_NEAR(f.points[0].beta, -2.0, 1e-9);
  std::uint64_t evaluations = 0;
  const SormEstimate s =
      sorm(f.points[0], gradient_difference_hessian(g, f.points[0].u, kHessianStep, evaluations));
  EXPECT_NEAR(*s.tvedt, 1.0 - paraboloid_pf_3d(2.0, 0.2), 0.03 * paraboloid_pf_3d(2.0, 0.2));
}

}  // namespace
}  // namespace liftdyn::numerics
