// Tests of hd_design.hpp: Eq. (32) and R = 33 d, the optimum against a grid scan, the KKT conditions,
// the closed-form static criterion against a_cr_static, bad boxes and thread independence.
#include "liftdyn/shiplift/hd_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::RelNear;

LiftParameters shuikou() { return test::bundled_lifts().find("ShuiKou").parameters; }

// The optimiser may not be worse than the best grid point by more than rounding (1e-12 relative).
constexpr double kNotWorseThanGrid = 1e-12;
// ... nor better than the grid by more than the grid can miss: a smooth function whose minimum lies
// between nodes h apart exceeds it by at most |a''| h^2 / 8; 1e-3 relative covers the 81 x 81 grid.
constexpr double kGridResolution = 1e-3;
// Stationarity along a free direction: |da/dx| * (box width) / a, with the polish at 1e-10 of the width
// and gradient errors of about 1e-10 (kHdGradientStep).
constexpr double kStationarity = 1e-5;
// The closed form and the bracketing search agree to their root tolerances (1e-13) plus the rounding
// of two 7x7 determinants.
constexpr double kClosedFormTolerance = 1e-10;

TEST(HdDesign, LiftUsesEq32AndHoistRadius33d) {
  const LiftParameters p = hd_lift(shuikou(), 150.0, 0.05);
  EXPECT_TRUE(RelNear(p.K, 4.91e10 * M_PI * 0.025 * 0.025 * 48.0 / 150.0, 1e-15));
  EXPECT_TRUE(RelNear(p.R, 33.0 * 0.05, 1e-15));
  EXPECT_EQ(*p.H, 150.0);
  EXPECT_EQ(*p.d, 0.05);
  EXPECT_THROW(hd_lift(shuikou(), 150.0, 0.0), std::invalid_argument);
  EXPECT_THROW(hd_lift(shuikou(), -1.0, 0.05), std::invalid_argument);
}

TEST(HdDesign, ClosedFormStaticCriterionMatchesTheBracketingSearch) {
  for (const double H : {120.0, 160.0, 200.0}) {
    for (const double d : {0.032, 0.056, 0.08}) {
      const LiftParameters p = hd_lift(shuikou(), H, d);
      const CriticalDistance s = a_cr_static(p);
      ASSERT_EQ(s.status, CriticalStatus::kFound);
      const auto a = hd_critical_distance(shuikou(), H, d, HdCriterion::kStatic);
      ASSERT_TRUE(a.has_value());
      EXPECT_TRUE(RelNear(*a, s.a_cr, kClosedFormTolerance)) << H << " " << d;
      EXPECT_EQ(hd_critical_distance(shuikou(), H, d, HdCriterion::kEq18), a_cr_eq18(p));
    }
  }
}

void expect_kkt(const HdOptimum& o, const HdBox& box) {
  const double width[2] = {box.H_max - box.H_min, box.d_max - box.d_min};
  for (int k = 0; k < 2; ++k) {
    const HdVariableKkt& v = o.kkt[static_cast<std::size_t>(k)];
    if (v.at_lower || v.at_upper) {
      EXPECT_GE(v.multiplier, 0.0) << enum_name(o.criterion) << " variable " << k;
    } else {
      EXPECT_EQ(v.multiplier, 0.0);
      EXPECT_LE(std::abs(v.derivative) * width[k] / o.a_min, kStationarity)
          << enum_name(o.criterion) << " variable " << k;
    }
  }
}

void expect_matches_grid(const HdOptimum& o, const HdGrid& g,
                         const std::vector<std::optional<double>>& values) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] && *values[k] < best) {
      best = *values[k];
      at = k;
    }
  }
  EXPECT_LE(o.a_min, best * (1.0 + kNotWorseThanGrid)) << enum_name(o.criterion);
  EXPECT_GE(o.a_min, best * (1.0 - kGridResolution)) << enum_name(o.criterion);
  const std::size_t nd = g.d.size();
  EXPECT_NEAR(o.H, g.H[at / nd], g.H[1] - g.H[0]);
  EXPECT_NEAR(o.d, g.d[at % nd], g.d[1] - g.d[0]);
}

TEST(HdDesign, OptimumMatchesAGridScanAndSatisfiesKkt) {
  for (const HdBox box : {HdBox{}, HdBox{100.0, 180.0, 0.04, 0.07}}) {
    HdDesignOptions o;
    o.box = box;
    const HdDesign design = optimize_hd(shuikou(), o);
    const HdGrid grid = evaluate_hd_grid(shuikou(), 81, 81, o);
    expect_matches_grid(design.eq18, grid, grid.eq18);
    expect_matches_grid(design.exact, grid, grid.exact);
    expect_kkt(design.eq18, box);
    expect_kkt(design.exact, box);
    EXPECT_TRUE(RelNear(design.a_cr_static_check, design.exact.a_min, kClosedFormTolerance));
    EXPECT_NE(design.eq18.summary.status, numerics::SearchStatus::kFailed);
  }
}

TEST(HdDesign, ShuikouExactOptimumIsTheStiffestCorner) {
  // K R^2 and K both grow with d and fall with H, and the static criterion falls with K here: the
  // optimum is H = H_min, d = d_max with both bounds active (the corner paper 1 reports).
  const HdDesign design = optimize_hd(shuikou());
  EXPECT_TRUE(design.exact.kkt[0].at_lower);
  EXPECT_TRUE(design.exact.kkt[1].at_upper);
  EXPECT_GT(design.exact.kkt[0].multiplier, 0.0);
  EXPECT_GT(design.exact.kkt[1].multiplier, 0.0);
  // The fields: the active bound by name, K and R of the found optimum.
  EXPECT_EQ(find_field<HdVariableKkt>("active").get(design.exact.kkt[0]), FieldValue(std::string("lower")));
  EXPECT_EQ(find_field<HdVariableKkt>("active").get(design.exact.kkt[1]), FieldValue(std::string("upper")));
  EXPECT_EQ(find_field<HdVariableKkt>("multiplier").get(design.exact.kkt[1]),
            FieldValue(design.exact.kkt[1].multiplier));
  EXPECT_EQ(find_field<HdOptimum>("K").get(design.exact), FieldValue(design.exact.K));
  EXPECT_EQ(find_field<HdOptimum>("criterion").get(design.exact),
            FieldValue(std::string(enum_name(design.exact.criterion))));
  EXPECT_EQ(field_values(HdBox{}), (std::vector<FieldValue>{120.0, 200.0, 0.032, 0.080}));
  HdDesignOptions rope;
  rope.N = 8.0;
  rope.E = 1.2e11;
  rope.hoist_diameter_ratio = 70.0;
  EXPECT_EQ(field_values(rope), (std::vector<FieldValue>{8.0, 1.2e11, 70.0}));
  EXPECT_STREQ(find_field<HdDesignOptions>("rope.E").unit, "Pa");
}

// A failed search has no optimum: its K and R are nothing.
TEST(HdDesign, AFailedOptimumHasNoStiffnessOrRadius) {
  HdOptimum failed;
  failed.K = 1.0;
  failed.R = 2.0;
  EXPECT_EQ(failed.summary.status, numerics::SearchStatus::kFailed);
  EXPECT_EQ(find_field<HdOptimum>("K").get(failed), FieldValue());
  EXPECT_EQ(find_field<HdOptimum>("R").get(failed), FieldValue());
  EXPECT_EQ(find_field<HdOptimum>("H").get(failed), FieldValue(0.0));
}

TEST(HdDesign, RejectsBadBoxes) {
  const LiftParameters p = shuikou();
  auto with_box = [](HdBox b) {
    HdDesignOptions o;
    o.box = b;
    return o;
  };
  EXPECT_THROW(optimize_hd(p, with_box({200.0, 120.0, 0.032, 0.08})), std::invalid_argument);
  EXPECT_THROW(optimize_hd(p, with_box({120.0, 120.0, 0.032, 0.08})), std::invalid_argument);
  EXPECT_THROW(optimize_hd(p, with_box({120.0, 200.0, 0.08, 0.032})), std::invalid_argument);
  EXPECT_THROW(optimize_hd(p, with_box({120.0, 200.0, 0.0, 0.08})), std::invalid_argument);
  EXPECT_THROW(optimize_hd(p, with_box({-5.0, 200.0, 0.032, 0.08})), std::invalid_argument);
  EXPECT_THROW(optimize_hd(p, with_box({120.0, std::nan(""), 0.032, 0.08})), std::invalid_argument);
  try {
    optimize_hd(p, with_box({120.0, 200.0, 0.032, 0.3}));
    FAIL() << "a box with K R^2 >= (1 + t1) C must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Eq. (23)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(evaluate_hd_grid(p, 1, 10), std::invalid_argument);
}

TEST(HdDesign, GridDoesNotDependOnThreads) {
  const HdGrid a = evaluate_hd_grid(shuikou(), 37, 23, {}, 1), b = evaluate_hd_grid(shuikou(), 37, 23, {}, 2);
  EXPECT_EQ(a.eq18, b.eq18);
  EXPECT_EQ(a.exact, b.exact);
  EXPECT_EQ(a.H.back(), 200.0);
  EXPECT_EQ(a.d.front(), 0.032);
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(HdDesign, ABoxWithoutAnyStaticOptimumIsAFailedStatusNotAnException) {
  // With H up to 1e300 m every DIRECT sample has K ~ 1e-290 N/m by Eq. (32), where det S has no root:
  // the exact search finds no finite value, and its (NaN) optimum must not be evaluated.
  HdDesignOptions o;
  o.box.H_max = 1e300;
  const HdDesign design = optimize_hd(test::goupitan(), o);
  EXPECT_EQ(design.exact.summary.status, numerics::SearchStatus::kFailed);
  EXPECT_TRUE(std::isnan(design.a_cr_static_check));
}

}  // namespace
}  // namespace liftdyn
