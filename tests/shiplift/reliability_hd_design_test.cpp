#include "liftdyn/shiplift/reliability_hd_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/form.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/shiplift/limit_state.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

UncertaintyProblem example_problem(double n_required) {
  return make_uncertainty_problem(test::goupitan(),
                                  read_uncertainty_spec(LIFTDYN_DATA_DIR "/uncertainty_example.csv"),
                                  UncertaintyCriterion::kStatic, ModelVariant::kEq12, 1, 1, n_required);
}

ReliabilityOptions check_options(std::uint64_t samples) {
  ReliabilityOptions o;
  o.samples = samples;
  o.seed = 3;
  o.threads = 2;
  return o;
}

/// FORM's beta (one design point) of the design (H, d): independent of the inverse-FORM constraint.
double form_beta(const UncertaintyProblem& problem, double H, double d, const HdDesignOptions& hd) {
  const LiftLimitState ls(hd_design_problem(problem, H, d, hd));
  const numerics::FormResult f = numerics::form(ls.standard_limit_state());
  EXPECT_EQ(f.status, numerics::FormStatus::kConverged) << H << " " << d;
  return f.points[0].beta;
}

TEST(ReliabilityHdDesign, TheDesignsKAndRKeepTheSpecsRelativeScatter) {
  const UncertaintyProblem problem = example_problem(1.85);
  const HdDesignOptions hd;
  const UncertaintyProblem at = hd_design_problem(problem, 150.0, 0.06, hd);
  const LiftParameters lift = hd_lift(problem.nominal, 150.0, 0.06, hd);
  EXPECT_EQ(at.nominal.K, lift.K);
  EXPECT_EQ(at.nominal.R, 0.5 * 66.0 * 0.06);
  const int K = model_input_index("K"), R = model_input_index("R"), C = model_input_index("C");
  for (std::size_t i = 0; i < at.inputs.size(); ++i) {
    const numerics::Distribution &before = problem.inputs[i].distribution, &after = at.inputs[i].distribution;
    const double ratio = at.inputs[i].input == K   ? lift.K / problem.nominal.K
                         : at.inputs[i].input == R ? lift.R / problem.nominal.R
                                                   : 1.0;
    for (double u : {0.01, 0.5, 0.99})
      EXPECT_NEAR(after.sample(u), ratio * before.sample(u), 1e-12 * after.sample(u));
    if (at.inputs[i].input == C) {
      EXPECT_EQ(after.sample(0.3), before.sample(0.3));
    }
  }
  // The cost a(H, d) is optimize-hd's static objective.
  EXPECT_NEAR(hd_design_cost(problem, 150.0, 0.06, hd),
              *hd_critical_distance(problem.nominal, 150.0, 0.06, HdCriterion::kStatic, hd), 1e-12);
  EXPECT_NEAR(hd_cost(HdCost::kRopeVolume, problem, 150.0, 0.06, hd), 48.0 * M_PI * 0.06 * 0.06 / 4.0 * 150.0,
              1e-12);
}

TEST(ReliabilityHdDesign, LeastCriticalDistanceIsOptimizeHdsOptimumWhenItMeetsTheTarget) {
  // In the paper's box a(H, d) and the reliability both improve towards (H_min, d_max): the constraint
  // is inactive and the design is optimize-hd's.
  const UncertaintyProblem problem = example_problem(3.0);
  const HdDesignOptions hd;
  const ReliabilityHdDesign r = reliability_design_hd(problem, 1e-6, hd, check_options(2000));
  ASSERT_EQ(r.status, ReliabilityStatus::kOk) << r.message;
  EXPECT_FALSE(r.constraint_active);
  const HdDesign free = optimize_hd(problem.nominal, hd);
  EXPECT_NEAR(*r.H, free.exact.H, 1e-6 * 80.0);
  EXPECT_NEAR(*r.d, free.exact.d, 1e-6 * 0.048);
  EXPECT_NEAR(*r.a_cr, free.exact.a_min, 1e-9);
  EXPECT_GE(*r.performance, 0.0);
  EXPECT_GE(form_beta(problem, *r.H, *r.d, hd), -numerics::normal_quantile(1e-6));
  ASSERT_TRUE(r.check.pf && r.check.pf_form);
  EXPECT_LT(*r.check.pf_form, 1e-6);
}

TEST(ReliabilityHdDesign, LeastRopeVolumeLiesOnTheTargetAndMatchesAGridScanAndABisectionOfFormsBeta) {
  const UncertaintyProblem problem = example_problem(1.85);
  const HdDesignOptions hd;
  const double pf = 1e-4, beta_t = -numerics::normal_quantile(pf);
  const ReliabilityHdDesign r =
      reliability_design_hd(problem, pf, hd, check_options(4000), HdCost::kRopeVolume);
  ASSERT_EQ(r.status, ReliabilityStatus::kOk) << r.message;
  EXPECT_TRUE(r.constraint_active);
  // The PMA constraint against FORM: the design is on beta = beta_t.
  EXPECT_NEAR(form_beta(problem, *r.H, *r.d, hd), beta_t, 1e-6);
  ASSERT_FALSE(r.check.design_points.empty());
  EXPECT_NEAR(r.check.design_points[0].beta, beta_t, 1e-6);
  EXPECT_NEAR(*r.performance, 0.0, 1e-8);
  // Both the volume and the failure probability grow with H: H = H_min.
  EXPECT_NEAR(*r.H, hd.box.H_min, 1e-9);
  // Independently: bisection on FORM's beta(H_min, d) = beta_t (beta grows with d).
  double lo = hd.box.d_min, hi = hd.box.d_max;
  for (int i = 0; i < 60; ++i)
    (form_beta(problem, hd.box.H_min, 0.5 * (lo + hi), hd) < beta_t ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(*r.d, 0.5 * (lo + hi), 1e-9);
  // A 41 x 41 grid of the box with FORM's constraint: no feasible grid design is cheaper, and the
  // cheapest is within one grid step of the design.
  const std::size_t n = 41;
  double best = 1e300, best_d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double H = numerics::grid_point(hd.box.H_min, hd.box.H_max, i, n);
      const double d = numerics::grid_point(hd.box.d_min, hd.box.d_max, j, n);
      const double cost = hd_cost(HdCost::kRopeVolume, problem, H, d, hd);
      if (cost < best && form_beta(problem, H, d, hd) >= beta_t) {
        best = cost;
        best_d = d;
      }
    }
  }
  EXPECT_LE(*r.cost, best);
  EXPECT_NEAR(*r.d, best_d, (hd.box.d_max - hd.box.d_min) / (n - 1));
  // The importance-sampling check of the design agrees with the target.
  ASSERT_TRUE(r.check.pf_lower && r.check.pf_upper);
  EXPECT_LT(*r.check.pf_lower, 1.25 * pf);
  EXPECT_GT(*r.check.pf_upper, 0.8 * pf);
  // A smaller target needs thicker ropes.
  const ReliabilityHdDesign smaller =
      reliability_design_hd(problem, 1e-6, hd, check_options(1000), HdCost::kRopeVolume);
  ASSERT_EQ(smaller.status, ReliabilityStatus::kOk) << smaller.message;
  EXPECT_GT(*smaller.d, *r.d);
}

TEST(ReliabilityHdDesign, NoDesignOfTheBoxMeetsTheTargetIsInfeasibleNamingTheBest) {
  const UncertaintyProblem problem = example_problem(3.3);  // a0 / 3.3 = 11 m: about a_min = 10.4 m
  const ReliabilityHdDesign r = reliability_design_hd(problem, 1e-4, HdDesignOptions{}, check_options(100));
  EXPECT_EQ(r.status, ReliabilityStatus::kInfeasible);
  EXPECT_FALSE(r.H);
  EXPECT_FALSE(r.d);
  ASSERT_TRUE(r.performance_most_reliable);
  EXPECT_LT(*r.performance_most_reliable, 0.0);
  EXPECT_NE(r.message.find("no (H, d) in the box H = [120, 200] m, d = [0.032, 0.08] m meets Pf <= 0.0001"),
            std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("the most reliable design found, H = 120 m, d = 0.08 m, has FORM Pf = "),
            std::string::npos)
      << r.message;
}

TEST(ReliabilityHdDesign, BadTargetsAndBoxesNameTheField) {
  const UncertaintyProblem problem = example_problem(1.85);
  auto message = [&](double pf, const HdBox& box) {
    HdDesignOptions hd;
    hd.box = box;
    try {
      reliability_design_hd(problem, pf, hd, check_options(100));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0.0, {}).find("pf-target must be in (0, 0.5), got 0"), std::string::npos);
  EXPECT_NE(message(0.5, {}).find("pf-target must be in (0, 0.5)"), std::string::npos);
  EXPECT_NE(message(1.5, {}).find("pf-target must be in (0, 0.5)"), std::string::npos);
  EXPECT_NE(message(1e-4, {200.0, 120.0, 0.032, 0.08}).find("the H range [200, 120] is empty or inverted"),
            std::string::npos);
  EXPECT_NE(message(1e-4, {120.0, 200.0, 0.0, 0.08}).find("d bounds must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(message(1e-4, {120.0, 200.0, 0.032, 0.2}).find("Eq. (23) has no real value"), std::string::npos);
}

}  // namespace
}  // namespace liftdyn
