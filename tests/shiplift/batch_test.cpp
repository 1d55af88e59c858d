#include "liftdyn/shiplift/batch.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(Batch, EveryMatrixAndFormulaColumnIsFilledForTheBundledLifts) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const BatchRow row = evaluate_batch_row(record);
    EXPECT_TRUE(row.a_cr_eq18) << row.name;
    EXPECT_TRUE(row.a_prime_eq23) << row.name;
    EXPECT_EQ(row.a_cr_static.status, CriticalStatus::kFound) << row.name;
    EXPECT_EQ(row.a_cr_eigen.status, CriticalStatus::kFound) << row.name;
    ASSERT_TRUE(row.n_eq18 && row.n_eigen);
    EXPECT_DOUBLE_EQ(*row.n_eq18, row.a0 / *row.a_cr_eq18);
    EXPECT_DOUBLE_EQ(*row.n_eigen, row.a0 / row.a_cr_eigen.a_cr);
    // Every bundled lift is built with a0 above its critical distance.
    EXPECT_EQ(row.stable_at_a0, row.a0 > row.a_cr_eigen.a_cr) << row.name;
    EXPECT_FALSE(row.a_cr_time_damped);
  }
}

TEST(Batch, PublishedADoublePrimeAndAPrimeAreReproducedByConstruction) {
  // R and K of the six lifts without published parameters are derived from Table 1's a' and a''
  // (data/README.md), so Eqs. (23) and (29) must return them to the printed 0.01 m.
  for (const auto& record : test::bundled_lifts().lifts) {
    const BatchRow row = evaluate_batch_row(record);
    EXPECT_NEAR(row.a_dprime_eq29, record.published.at("a_dprime"), 0.005) << row.name;
    EXPECT_NEAR(*row.a_prime_eq23, record.published.at("a_prime"), 0.005) << row.name;
  }
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(Batch, DeviationIsFiniteOrEmptyForEveryInput) {
  EXPECT_DOUBLE_EQ(*deviation_percent(18.24, 18.73), 100.0 * (18.24 / 18.73 - 1.0));
  EXPECT_NEAR(*deviation_percent(18.24, 1e308), -100.0, 1e-12);  // 100 (x - p) / p would overflow
  EXPECT_FALSE(deviation_percent(1e308, 1e-308).has_value());    // the ratio overflows
  EXPECT_FALSE(deviation_percent(std::nullopt, 18.73).has_value());
  EXPECT_FALSE(deviation_percent(18.24, std::nullopt).has_value());
  EXPECT_FALSE(deviation_percent(18.24, 0.0).has_value());
  EXPECT_FALSE(deviation_percent(std::numeric_limits<double>::infinity(), 18.73).has_value());
}

}  // namespace
}  // namespace liftdyn
