#include "liftdyn/numerics/root_finding.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace liftdyn::numerics
