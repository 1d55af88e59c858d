#include "liftdyn/report/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
    EXPECT_EQ(row.stable_at_a0, row.a0 > row.a_cr_eigen.a_cr ? TriState::kTrue : TriState::kFalse)
        << row.name;
    EXPECT_EQ(row.message, "") << row.name;
    EXPECT_FALSE(row.a_cr_time_damped);
  }
}

// Item 4 of the certified-answers review: the template with its gammas at 0 printed stable_at_a0 false
// (status ok, no message) beside n_eigen 2.0: an undamped lift is marginal at best, not shown unstable.
TEST(Batch, AnUndampedLiftIsUnresolvedWithItsCauseNotFalse) {
  const LiftTable table = read_lift_table(std::string(LIFTDYN_DATA_DIR) + "/lift_template.csv");
  ASSERT_FALSE(table.lifts.empty());
  for (const LiftRecord& record : table.lifts) {
    ASSERT_FALSE(record.parameters.damped()) << "the template's gammas are 0";
    const BatchRow row = evaluate_batch_row(record);
    EXPECT_EQ(row.status, BatchRowStatus::kOk) << row.message;
    EXPECT_EQ(row.stable_at_a0, TriState::kUnresolved) << row.name;
    EXPECT_NE(row.message.find("undamped modes"), std::string::npos) << row.message;
    EXPECT_NE(row.message.find("give gamma1..gamma3 or --damping-ratio"), std::string::npos) << row.message;
  }
  // Below the critical distance a real eigenvalue is certainly positive: false, shown unstable.
  LiftRecord below = test::bundled_lifts().find("GouPitan2");
  below.parameters = below.parameters.undamped();
  below.parameters.a0 = 0.5 * a_cr_static(below.parameters).a_cr;
  EXPECT_EQ(evaluate_batch_row(below).stable_at_a0, TriState::kFalse);
}

// X08 (gamma2 = 0) and X16 (gamma1 = gamma2 = 0) are stable at a0 (abscissae -9.5e-10 and -3.5e-10): the
// batch says true, as the verdict does.
TEST(Batch, PartlyDampedStableDesignsAreStableAtA0) {
  for (const LiftRecord& record : test::partly_damped_designs().lifts) {
    if (record.parameters.name == "X28") continue;
    const BatchRow row = evaluate_batch_row(record);
    EXPECT_EQ(row.stable_at_a0, TriState::kTrue) << row.name << ": " << row.message;
    ASSERT_TRUE(row.a_cr_eigen.value()) << row.a_cr_eigen.message;
    EXPECT_LT(*row.a_cr_eigen.value(), row.a0) << row.name;
    EXPECT_FALSE(row.a_cr_eigen.marginal) << row.a_cr_eigen.message;
  }
}

TEST(Batch, RowWhoseDataOverflowsTheModelGetsItsStatusNotAnException) {
  LiftRecord record = test::bundled_lifts().find("GouPitan2");
  record.parameters.K = 1e308;
  BatchOptions options;
  options.time_domain = true;
  const BatchRow row = evaluate_batch_row(record, options);
  EXPECT_EQ(row.status, BatchRowStatus::kInvalidInput);
  // The closed form of det S(a) = 0 needs no matrix and still has its root; the spectrum does not.
  ASSERT_TRUE(row.a_cr_static.value()) << row.message;
  EXPECT_TRUE(std::isfinite(*row.a_cr_static.value()));
  EXPECT_EQ(row.message.rfind("eigen: ", 0), 0u) << row.message;
  EXPECT_NE(row.message.find("makes the model matrices overflow"), std::string::npos) << row.message;
  EXPECT_EQ(row.message.find("assemble_second_order"), std::string::npos) << row.message;
  EXPECT_FALSE(row.a_cr_eigen.value() || row.a_cr_time_damped);
  EXPECT_STREQ(enum_name(row.status), "invalid-input");
  EXPECT_EQ(evaluate_batch_row(test::bundled_lifts().find("GouPitan2")).status, BatchRowStatus::kOk);
}

// A criterion that fails numerically marks its row (the program exits 3 after the table): the row says
// which and why instead of `ok` with an empty message.
TEST(Batch, RowWhoseStaticOrEigenCriterionFailsCarriesThatStatus) {
  LiftRecord heavy = test::bundled_lifts().find("GouPitan2");
  // The eigen search meets non-finite values. (With every gamma > 0 the energy verdict proves this
  // design stable above a_s without eigenvalues, docs/model.md; with gamma3 = 0 it cannot prove the
  // damping pervasive, so the eigenvalues decide.)
  heavy.parameters.m2 = 1e308;
  heavy.parameters.gamma3 = 0.0;
  const BatchRow eigen = evaluate_batch_row(heavy);
  ASSERT_EQ(eigen.a_cr_eigen.status, CriticalStatus::kFailed);
  EXPECT_EQ(eigen.status, BatchRowStatus::kNumericalFailure);
  EXPECT_EQ(eigen.message, "eigen: " + eigen.a_cr_eigen.message);
  LiftRecord stiff = test::bundled_lifts().find("GouPitan2");
  stiff.parameters.Cs = 1e308;  // a_cr^2 of det S(a) = 0 is beyond the range of double
  const BatchRow statics = evaluate_batch_row(stiff);
  ASSERT_EQ(statics.a_cr_static.status, CriticalStatus::kFailed);
  EXPECT_EQ(statics.status, BatchRowStatus::kNumericalFailure);
  EXPECT_EQ(statics.message, "static: " + statics.a_cr_static.message);
}

TEST(Batch, LiftBuiltBeyondTheSearchRangeStillGetsItsTimeDomainColumns) {
  // a0 = 1001 m lies above the bisection's a_max = 1000 m; the search starts from a_max instead.
  LiftRecord record = test::bundled_lifts().find("GouPitan2");
  record.parameters.a0 = 1001.0;
  BatchOptions options;
  options.time_domain = true;
  const BatchRow row = evaluate_batch_row(record, options);
  EXPECT_EQ(row.status, BatchRowStatus::kOk) << row.message;
  ASSERT_TRUE(row.a_cr_time_damped && row.a_cr_eigen.value());
  EXPECT_NEAR(*row.a_cr_time_damped, *row.a_cr_eigen.value(), 0.002 * *row.a_cr_eigen.value());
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

// The batch row carries Table 1's published values and the deviations of the printed formulas from
// them (paper 1, Table 1), computed from the record by deviation_percent().
TEST(Batch, RowCarriesThePublishedValuesAndTheDeviationsFromThem) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const BatchRow row = evaluate_batch_row(record);
    EXPECT_EQ(row.pub_a_cr, record.published.at("a_cr")) << row.name;
    EXPECT_EQ(row.pub_a_prime, record.published.at("a_prime")) << row.name;
    EXPECT_EQ(row.pub_a_dprime, record.published.at("a_dprime")) << row.name;
    EXPECT_EQ(row.pub_n, record.published.at("n")) << row.name;
    ASSERT_TRUE(row.dev_a_cr_eq18_pct && row.dev_a_prime_pct && row.dev_a_dprime_pct) << row.name;
    EXPECT_DOUBLE_EQ(*row.dev_a_cr_eq18_pct, 100.0 * (*row.a_cr_eq18 / record.published.at("a_cr") - 1.0));
    EXPECT_DOUBLE_EQ(*row.dev_a_dprime_pct,
                     100.0 * (row.a_dprime_eq29 / record.published.at("a_dprime") - 1.0));
  }
  LiftRecord bare = test::bundled_lifts().find("GouPitan2");
  bare.published.clear();
  const BatchRow row = evaluate_batch_row(bare);
  EXPECT_FALSE(row.pub_a_cr || row.pub_n || row.dev_a_cr_eq18_pct || row.dev_a_prime_pct ||
               row.dev_a_dprime_pct);
}

// Every field of the batch table has a unit string and reads its member of the row.
TEST(Batch, FieldTableReadsEveryMemberOfTheRow) {
  BatchOptions options;
  options.time_domain = true;
  const BatchRow row = evaluate_batch_row(test::bundled_lifts().find("GouPitan2"), options);
  const FieldTable<BatchRow>& table = field_table<BatchRow>();
  ASSERT_EQ(table.size(), 28u);
  for (const Field<BatchRow>& field : table) EXPECT_NE(field.unit, nullptr) << field.name;
  auto get = [&](const char* name) { return find_field<BatchRow>(name).get(row); };
  EXPECT_EQ(get("name"), FieldValue(row.name));
  EXPECT_EQ(get("a0"), FieldValue(row.a0));
  EXPECT_EQ(get("a_cr_eq18"), FieldValue(*row.a_cr_eq18));
  EXPECT_EQ(get("a_dprime_eq29"), FieldValue(row.a_dprime_eq29));
  EXPECT_EQ(get("a_cr_static"), FieldValue(row.a_cr_static.a_cr));
  EXPECT_EQ(get("a_cr_eigen"), FieldValue(row.a_cr_eigen.a_cr));
  EXPECT_EQ(get("a_cr_time_damped"), FieldValue(*row.a_cr_time_damped));
  EXPECT_EQ(get("n_eigen"), FieldValue(*row.n_eigen));
  EXPECT_EQ(get("stable_at_a0"), FieldValue(Flag(true)));
  EXPECT_EQ(get("a_cr_static_status"), FieldValue(std::string("found")));
  EXPECT_EQ(get("a_cr_time_damped_status"), FieldValue(std::string("found")));
  EXPECT_EQ(get("pub_a_cr"), FieldValue(*row.pub_a_cr));
  EXPECT_EQ(get("dev_a_prime_pct"), FieldValue(*row.dev_a_prime_pct));
  EXPECT_EQ(find_field<BatchRow>("dev_a_prime_pct").resolution, 1e-9);
  EXPECT_STREQ(find_field<BatchRow>("dev_a_prime_pct").unit, "%");
  EXPECT_STREQ(find_field<BatchRow>("a_cr_eigen").unit, "m");
  EXPECT_EQ(get("status"), FieldValue(std::string("ok")));
  EXPECT_EQ(get("message"), FieldValue(row.message));
  // Without the time domain its columns are empty and say so.
  const BatchRow quick = evaluate_batch_row(test::bundled_lifts().find("GouPitan2"));
  EXPECT_EQ(find_field<BatchRow>("a_cr_time_damped").get(quick), FieldValue());
  EXPECT_EQ(find_field<BatchRow>("a_cr_time_undamped_status").get(quick),
            FieldValue(std::string("not-computed")));
}

}  // namespace
}  // namespace liftdyn
