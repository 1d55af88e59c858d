// Tests of comparison.hpp: the robustness table against residual_sway() of each plan, the checks in each
// spelling, the comparison rows (usable, refused, a rope that does not last) and the fixed-T durations.
#include "liftdyn/crane/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "crane/crane_test_support.hpp"
#include "liftdyn/crane/model_response.hpp"

namespace liftdyn::crane {
namespace {

ManoeuvreRequest request(double L = 7.0, double V = 1.05) {
  ManoeuvreRequest r;
  r.pendulum = Pendulum{L};
  r.V = V;
  return r;
}

TEST(Comparison, RobustnessTableIsTheResidualOfEachPlanOnTheGrid) {
  const std::vector<Manoeuvre> plans = plan_every_method(request(), false);
  RobustnessOptions o;
  o.error_max = 0.3;
  o.steps = 7;
  const RobustnessTable t = robustness_table(plans, o);
  ASSERT_EQ(t.length_error.size(), 7u);
  ASSERT_EQ(t.residual.size(), plans.size());
  EXPECT_DOUBLE_EQ(t.length_error.front(), -0.3);
  EXPECT_DOUBLE_EQ(t.length_error.back(), 0.3);
  EXPECT_DOUBLE_EQ(t.length_error[3], 0.0);
  EXPECT_DOUBLE_EQ(t.L_true[6], 7.0 * 1.3);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    EXPECT_EQ(t.residual[i][5], residual_sway(plans[i], t.length_error[5]));
    // At the planned length every method ends without sway but EI, which keeps its vibration tolerance.
    if (plans[i].request.method == Method::kEi)
      EXPECT_GT(t.residual[i][3], 1e-3);
    else
      EXPECT_LT(t.residual[i][3], 1e-9) << enum_name(plans[i].request.method);
  }
  EXPECT_EQ(RobustnessOptions{}.error_max, 0.2);
  EXPECT_EQ(RobustnessOptions{}.steps, 41);
}

TEST(Comparison, RobustnessChecksNameTheOptionInEachSpelling) {
  const std::vector<Manoeuvre> plans = plan_every_method(request(), false);
  RobustnessOptions o;
  o.error_max = 1.5;
  test::expect_throws_with([&] { (void)robustness_table(plans, o); }, "error_max must be in (0, 1), got 1.5");
  o.spelling = OptionSpelling::kFlag;
  test::expect_throws_with([&] { (void)robustness_table(plans, o); },
                           "--error-max must be in (0, 1), got 1.5");
  o.error_max = std::numeric_limits<double>::quiet_NaN();
  test::expect_throws_with([&] { o.validate(); }, "--error-max must be in (0, 1), got nan");
  o.error_max = 0.2;
  o.steps = 1;
  test::expect_throws_with([&] { o.validate(); }, "--steps must be >= 2");
  o.spelling = OptionSpelling::kKeyword;
  test::expect_throws_with([&] { o.validate(); }, "steps must be >= 2");
  o.steps = 2;
  test::expect_throws_with([&] { (void)robustness_table({}, o); }, "no plans");
}

TEST(Comparison, SharedBoundsAreErrorsNamedInEachSpelling) {
  ManoeuvreRequest r = request();
  r.T = 0.0;
  test::expect_throws_with([&] { require_shared_bounds(r, OptionSpelling::kKeyword); },
                           "T must be finite and > 0, got 0");
  r.T = 5.0;
  r.u_max = -1.0;
  test::expect_throws_with([&] { require_shared_bounds(r, OptionSpelling::kFlag); },
                           "--u-max must be finite and > 0, got -1");
  r.u_max = 0.3;
  require_shared_bounds(r, OptionSpelling::kFlag);
}

TEST(Comparison, RowsOfUsableAndRefusedPlans) {
  ManoeuvreRequest r = request();
  r.u_max = 0.3;
  const std::vector<MethodPlan> plans = plan_each_method(r, true, true);
  const TrolleyData trolley;
  const std::vector<MethodComparison> rows = compare_methods(
      plans, trolley, std::nullopt, [](double) {}, OptionSpelling::kKeyword);
  ASSERT_EQ(rows.size(), plans.size());
  int ok = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].method, plans[k].request.method);
    EXPECT_EQ(rows[k].ok(), plans[k].usable());
    EXPECT_FALSE(rows[k].residual_model);
    if (!rows[k].ok()) {
      const bool planned = plans[k].manoeuvre && plans[k].manoeuvre->status != PlanStatus::kPlanned;
      EXPECT_EQ(rows[k].status, planned ? enum_name(plans[k].manoeuvre->status) : "refused");
      EXPECT_EQ(rows[k].message, plans[k].problem);
      EXPECT_FALSE(rows[k].numerical_failure);  // refused or infeasible, not ill-conditioned
      continue;
    }
    ++ok;
    const Manoeuvre& m = *plans[k].manoeuvre;
    EXPECT_EQ(rows[k].status, "ok");
    EXPECT_EQ(*rows[k].T, m.T);
    EXPECT_EQ(rows[k].summary->cost, summarize(m, trolley).cost);
    EXPECT_EQ(*rows[k].residual_minus10, residual_sway(m, -0.1));
    EXPECT_EQ(*rows[k].residual_plus10, residual_sway(m, 0.1));
  }
  EXPECT_GE(ok, 5);
}

TEST(Comparison, ARopeThatDoesNotLastRefusesTheRowWithTheMessage) {
  ManoeuvreRequest r = request();
  SwayModel model = SwayModel::linear(r.pendulum);
  model.length = LengthProfile::constant_speed(7.0, -0.5);
  r.model = model;
  const std::vector<MethodPlan> plans = plan_each_method(r, false);
  const auto check = [](double T) {
    if (T > 4.5) throw std::invalid_argument("rope gone at T = " + std::to_string(T));
  };
  const std::vector<MethodComparison> rows =
      compare_methods(plans, TrolleyData{}, model, check, OptionSpelling::kKeyword);
  bool refused = false;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!plans[k].usable()) continue;
    if (plans[k].manoeuvre->T > 4.5) {
      refused = true;
      EXPECT_EQ(rows[k].status, "refused");
      EXPECT_NE(rows[k].message.find("rope gone"), std::string::npos);
    } else {
      EXPECT_EQ(*rows[k].residual_model, model_response(*plans[k].manoeuvre, model).residual);
    }
  }
  EXPECT_TRUE(refused);
}

TEST(Comparison, FixedMethodDurationsAreThePlansTimesOrNothing) {
  // The bounds of the minimum-time figure (scripts/plot_crane_extensions.py): some method refuses some.
  bool refused = false;
  for (int i = 0; i < 50; i += 7) {
    ManoeuvreRequest r = request();
    r.u_max = 0.05 * std::pow(1.08, i);
    const auto durations = fixed_method_durations(r);
    ASSERT_EQ(durations.size(), std::size(kFixedTimeMethods));
    for (std::size_t k = 0; k < durations.size(); ++k) {
      const auto& [method, T] = durations[k];
      EXPECT_EQ(method, kFixedTimeMethods[k]);
      ManoeuvreRequest q = r;
      q.method = method;
      if (T) {
        EXPECT_EQ(*T, plan_manoeuvre(q).T) << enum_name(method);
      } else {
        refused = true;
        EXPECT_THROW((void)plan_manoeuvre(q), std::invalid_argument) << enum_name(method);
      }
    }
  }
  EXPECT_TRUE(refused);
}

}  // namespace
}  // namespace liftdyn::crane
