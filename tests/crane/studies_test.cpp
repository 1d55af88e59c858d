// Tests of studies.hpp: the constants table against paper 2's Tables 1-2, every method side by side
// with the optimal plan at both paper times, and the cross-checks of an optimal plan.
#include "liftdyn/crane/studies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "crane/crane_test_support.hpp"
#include "crane/paper2_tables.hpp"

namespace liftdyn::crane {
namespace {

TEST(Studies, ConstantsTableIsTables1And2) {
  for (const auto& [factor, table] :
       {std::pair{kTable1TimeFactor, &paper2::kTable1}, std::pair{kTable2TimeFactor, &paper2::kTable2}}) {
    const std::vector<ConstantsRow> rows = integration_constants_table(factor, Task::kBrake);
    ASSERT_EQ(rows.size(), 9u);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::size_t l = k / 3, v = k % 3;
      EXPECT_EQ(rows[k].L, paper2::kLengths[l]);
      EXPECT_EQ(rows[k].V, paper2::kSpeeds[v]);
      EXPECT_DOUBLE_EQ(rows[k].T, factor * Pendulum{rows[k].L}.period());
      for (int i = 0; i < 6; ++i) {
        const double published = (*table)[l][i][v];
        EXPECT_NEAR(rows[k].C[i], published, test::kTableRelativeTolerance * std::abs(published) + 5e-8)
            << "L = " << rows[k].L << ", V = " << rows[k].V << ", C" << i + 1;
      }
    }
  }
}

// A constants row's fields: L, V, then C1..C6 (T is no column).
TEST(Studies, ConstantsRowFieldsAreLVAndTheSixConstants) {
  const ConstantsRow r = integration_constants_table(kTable1TimeFactor, Task::kBrake)[4];
  EXPECT_EQ(field_values(r),
            (std::vector<FieldValue>{r.L, r.V, r.C[0], r.C[1], r.C[2], r.C[3], r.C[4], r.C[5]}));
  EXPECT_STREQ(field_table<ConstantsRow>()[7].name, "C6");
}

TEST(Studies, ConstantsTableRefusesBadAndIllConditionedFactors) {
  test::expect_throws_with([] { (void)integration_constants_table(0.0, Task::kBrake); }, "T factor");
  test::expect_throws_with([] { (void)integration_constants_table(std::nan(""), Task::kBrake); }, "T factor");
  test::expect_throws_with([] { (void)integration_constants_table(1e-4, Task::kBrake); }, "ill-conditioned");
}

TEST(Studies, EveryMethodOnceAndTheOptimalAtBothPaperTimes) {
  ManoeuvreRequest r;
  r.pendulum = Pendulum{7.0};
  r.V = 1.05;
  const double period = r.pendulum.period();
  const std::vector<Manoeuvre> six = plan_every_method(r, false);
  ASSERT_EQ(six.size(), std::size(kAllMethods));
  for (std::size_t k = 0; k < six.size(); ++k) EXPECT_EQ(six[k].request.method, kAllMethods[k]);
  EXPECT_DOUBLE_EQ(six[2].T, period);
  const std::vector<Manoeuvre> seven = plan_every_method(r, true);
  ASSERT_EQ(seven.size(), 7u);
  EXPECT_EQ(seven[6].request.method, Method::kOptimal);
  EXPECT_DOUBLE_EQ(seven[6].T, 0.75 * period);
  // A given T is used as it is, and no second optimal plan is added.
  r.T = 5.3;
  const std::vector<Manoeuvre> given = plan_every_method(r, true);
  ASSERT_EQ(given.size(), 6u);
  EXPECT_EQ(given[2].T, 5.3);
}

TEST(Studies, TimeOptimalPlanUnderTheBoundAndUnusablePlansRefused) {
  ManoeuvreRequest r;
  r.pendulum = Pendulum{7.0};
  r.V = 1.05;
  r.u_max = 0.5;
  EXPECT_EQ(plan_every_method(r, true).size(), 7u) << "no time-optimal plan unless asked for";
  const std::vector<Manoeuvre> eight = plan_every_method(r, true, true);
  ASSERT_EQ(eight.size(), 8u);
  EXPECT_EQ(eight[7].request.method, Method::kTimeOptimal);
  EXPECT_EQ(eight[7].T, plan_manoeuvre([&] {
                          ManoeuvreRequest t = r;
                          t.method = Method::kTimeOptimal;
                          return t;
                        }())
                            .T);
  // The nonlinear plant is the optimal plans' only: the other methods keep their paper design.
  r.u_max.reset();
  r.model = SwayModel::linear(r.pendulum);
  r.model->nonlinear = true;
  for (const Manoeuvre& m : plan_every_method(r, false))
    EXPECT_EQ(m.request.model.has_value(), m.request.method == Method::kOptimal)
        << enum_name(m.request.method);
  // T = 300 s makes the optimal boundary-value problem ill-conditioned: refused with the reason.
  r.model.reset();
  r.T = 300.0;
  test::expect_throws_with([&] { (void)plan_every_method(r, false); }, "ill-conditioned");
}

TEST(Studies, OptimalPlanAgreesWithClosedFormAndShooting) {
  ManoeuvreRequest r;
  r.method = Method::kOptimal;
  r.pendulum = Pendulum{7.0};
  r.V = 1.05;
  r.T = 5.3;
  const Manoeuvre m = plan_manoeuvre(r);
  const OptimalCrossCheck check = cross_check_optimal(m);
  EXPECT_EQ(check.condition_number, m.optimal.condition_number);
  EXPECT_LT(check.closed_form_max_deviation, 1e-9);
  EXPECT_EQ(check.shooting.report.status, numerics::ShootingStatus::kConverged);
  // RK45 at rtol 1e-11 leaves the costates accurate to cond * 1e-10 (optimal_shooting_test.cpp).
  EXPECT_LT(check.costate_max_deviation, 1e-7);
  EXPECT_NEAR(check.shooting_cost, optimal_cost(m.optimal), 1e-8 * optimal_cost(m.optimal));
  r.method = Method::kAdaptive;
  test::expect_throws_with([&] { (void)cross_check_optimal(plan_manoeuvre(r)); }, "optimal");
}

}  // namespace
}  // namespace liftdyn::crane
