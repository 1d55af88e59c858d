// Tests of box_search.hpp: DIRECT-L + polish on functions with known minima, bad input, determinism.
#include "liftdyn/numerics/box_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

// The polish stops at x_tolerance 1e-10 of the box width; 1e-7 of the width leaves room for the
// polish stopping a few tolerances short on a quadratic bowl.
constexpr double kLocationTolerance = 1e-7;

TEST(BoxSearch, FindsAnInteriorMinimumOfAShiftedBowl) {
  const auto f = [](const std::vector<double>& x) {
    return (x[0] - 1.3) * (x[0] - 1.3) + 10.0 * (x[1] + 0.4) * (x[1] + 0.4) + 2.0;
  };
  const BoxMinimum m = minimize_on_box(f, {-2.0, -3.0}, {4.0, 1.0});
  EXPECT_EQ(m.summary.status, SearchStatus::kConverged) << m.summary.brief_report();
  EXPECT_NEAR(m.x[0], 1.3, kLocationTolerance * 6.0);
  EXPECT_NEAR(m.x[1], -0.4, kLocationTolerance * 4.0);
  EXPECT_NEAR(m.f, 2.0, 1e-12);
  EXPECT_GT(m.summary.global_evaluations, 0);
  EXPECT_GT(m.summary.local_evaluations, 0);
}

TEST(BoxSearch, FindsACornerMinimumInOneAndTwoDimensions) {
  const auto f1 = [](const std::vector<double>& x) { return std::exp(x[0]); };
  const BoxMinimum m1 = minimize_on_box(f1, {0.5}, {3.0});
  EXPECT_NEAR(m1.x[0], 0.5, kLocationTolerance * 2.5);
  const auto f2 = [](const std::vector<double>& x) { return x[0] - 2.0 * x[1] + 0.1 * x[0] * x[1]; };
  const BoxMinimum m2 = minimize_on_box(f2, {0.0, 0.0}, {1.0, 1.0});
  EXPECT_NEAR(m2.x[0], 0.0, kLocationTolerance);
  EXPECT_NEAR(m2.x[1], 1.0, kLocationTolerance);
}

TEST(BoxSearch, SkipsNonFiniteValuesAndPropagatesExceptions) {
  const auto f = [](const std::vector<double>& x) {
    return x[0] < 0.0 ? std::numeric_limits<double>::quiet_NaN() : (x[0] - 0.5) * (x[0] - 0.5);
  };
  const BoxMinimum m = minimize_on_box(f, {-1.0}, {1.0});
  EXPECT_NEAR(m.x[0], 0.5, 1e-6);
  EXPECT_TRUE(std::isfinite(m.f));
  const auto never = [](const std::vector<double>&) { return std::numeric_limits<double>::infinity(); };
  EXPECT_EQ(minimize_on_box(never, {0.0}, {1.0}).summary.status, SearchStatus::kFailed);
  const auto throws = [](const std::vector<double>&) -> double {
    throw std::invalid_argument("objective: bad");
  };
  EXPECT_THROW(minimize_on_box(throws, {0.0}, {1.0}), std::invalid_argument);
}

TEST(BoxSearch, RejectsBadBoundsAndOptions) {
  const auto f = [](const std::vector<double>& x) { return x[0]; };
  EXPECT_THROW(minimize_on_box(f, {1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(minimize_on_box(f, {1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(minimize_on_box(f, {0.0}, {std::numeric_limits<double>::infinity()}), std::invalid_argument);
  EXPECT_THROW(minimize_on_box(f, {}, {}), std::invalid_argument);
  EXPECT_THROW(minimize_on_box(f, {0.0, 0.0}, {1.0}), std::invalid_argument);
  BoxSearchOptions o;
  o.global_max_evaluations = 0;
  EXPECT_THROW(minimize_on_box(f, {0.0}, {1.0}, o), std::invalid_argument);
  o = {};
  o.x_tolerance = -1.0;
  EXPECT_THROW(minimize_on_box(f, {0.0}, {1.0}, o), std::invalid_argument);
}

TEST(BoxSearch, IsDeterministic) {
  const auto f = [](const std::vector<double>& x) {
    return std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]) + x[0] * x[1];
  };
  const BoxMinimum a = minimize_on_box(f, {-2.0, -2.0}, {2.0, 2.0});
  const BoxMinimum b = minimize_on_box(f, {-2.0, -2.0}, {2.0, 2.0});
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.f, b.f);
}

}  // namespace
}  // namespace liftdyn::numerics
