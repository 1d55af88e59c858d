#include "liftdyn/numerics/root_finding.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace liftdyn::numerics {
namespace {

TEST(RootFinding, FindsTheLargestRootOfSeveral) {
  // g < 0 above 30, > 0 on (20, 30), < 0 on (10, 20): the largest root is 30.
  auto g = [](double a) { return (a - 10.0) * (a - 20.0) * (30.0 - a); };
  RootSearchOptions options;
  const RootSearchResult r = find_largest_root(g, options);
  ASSERT_EQ(r.status, RootStatus::kConverged);
  EXPECT_NEAR(r.root, 30.0, 1e-10);
  EXPECT_LT(r.evaluations, 60);
}

TEST(RootFinding, ReportsNoSignChangeAndBadEndpoint) {
  RootSearchOptions options;
  EXPECT_EQ(find_largest_root([](double) { return -1.0; }, options).status, RootStatus::kNoSignChange);
  EXPECT_EQ(find_largest_root([](double) { return 1.0; }, options).status, RootStatus::kBadEndpoint);
  EXPECT_EQ(find_largest_root([](double a) { return a < 500 ? std::nan("") : -1.0; }, options).status,
            RootStatus::kNonFinite);
}

TEST(RootFinding, BrentConvergesSuperlinearlyOnASmoothRoot) {
  int calls = 0;
  auto g = [&](double x) {
    ++calls;
    return std::cos(x) - x;
  };
  const RootSearchResult r = brent(g, 0.0, 1.0, g(0.0), g(1.0), 1e-15, 100);
  ASSERT_EQ(r.status, RootStatus::kConverged);
  EXPECT_NEAR(r.root, 0.7390851332151607, 1e-14);
  EXPECT_LT(calls, 15);
}

// Issue 9 item 8: step_ratio = 1 made find_largest_root loop forever.
TEST(RootFinding, InvalidOptionsAreRefusedBeforeTheSearch) {
  auto g = [](double a) { return 1.0 - a; };
  for (double ratio : {1.0, 1.0 + 1e-13, 0.5, std::numeric_limits<double>::quiet_NaN()}) {
    RootSearchOptions options;
    options.step_ratio = ratio;
    try {
      find_largest_root(g, options);
      FAIL() << "step_ratio " << ratio << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("step_ratio"), std::string::npos) << e.what();
    }
  }
  RootSearchOptions options;
  options.a_min = 0.0;
  EXPECT_THROW(find_largest_root(g, options), std::invalid_argument);
  options = RootSearchOptions{};
  options.a_max = options.a_min;
  EXPECT_THROW(find_largest_root(g, options), std::invalid_argument);
  options = RootSearchOptions{};
  options.max_iterations = 0;
  EXPECT_THROW(find_largest_root(g, options), std::invalid_argument);
  options = RootSearchOptions{};
  options.relative_tolerance = -1.0;
  EXPECT_THROW(find_largest_root(g, options), std::invalid_argument);
  EXPECT_NO_THROW(RootSearchOptions{}.validate());
}

// Issue 8 item 3: brent() took any bracket and returned a "root" of a function without a sign change.
TEST(RootFinding, BrentRefusesABracketWithoutASignChange) {
  auto g = [](double a) { return a * a + 1.0; };
  try {
    brent(g, 0.0, 1.0, g(0.0), g(1.0), 1e-12, 100);
    FAIL() << "a bracket without a sign change was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("opposite signs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(brent(g, 0.0, 1.0, -1.0, std::numeric_limits<double>::infinity(), 1e-12, 100),
               std::invalid_argument);
  auto h = [](double a) { return a - 0.25; };
  EXPECT_THROW(brent(h, 0.0, 1.0, h(0.0), h(1.0), 1e-12, 0), std::invalid_argument);
  const RootSearchResult r = brent(h, 0.0, 1.0, h(0.0), h(1.0), 1e-12, 100);
  EXPECT_EQ(r.status, RootStatus::kConverged);
  EXPECT_NEAR(r.root, 0.25, 1e-12);
}

}  // namespace
}  // namespace liftdyn::numerics
