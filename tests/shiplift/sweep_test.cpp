// Tests of sweep.hpp: thread independence, agreement with the direct calls, the H / d rope relations,
// status rows where the model is invalid, and bad input.
#include "liftdyn/shiplift/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "support/progress_recorder.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::RelNear;

SweepOptions options(const std::string& parameter, double from, double to, int steps, int threads = 0) {
  SweepOptions o;
  o.parameter = parameter;
  o.from = from;
  o.to = to;
  o.steps = steps;
  o.threads = threads;
  return o;
}

void expect_same_rows(const std::vector<SweepRow>& a, const std::vector<SweepRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].value, b[k].value);
    EXPECT_EQ(a[k].a_cr_eq18, b[k].a_cr_eq18);
    EXPECT_EQ(a[k].a_prime_eq23, b[k].a_prime_eq23);
    EXPECT_EQ(a[k].a_cr_static, b[k].a_cr_static);
    EXPECT_EQ(a[k].a_cr_eigen, b[k].a_cr_eigen);
    EXPECT_EQ(a[k].eta_static, b[k].eta_static);
    EXPECT_EQ(a[k].xi_static, b[k].xi_static);
    EXPECT_EQ(a[k].status, b[k].status);
  }
}

TEST(Sweep, RowsDoNotDependOnThreads) {
  const LiftParameters p = test::goupitan();
  const auto one = run_sweep(p, options("C", 5e8, 5e9, 13, 1));
  expect_same_rows(one, run_sweep(p, options("C", 5e8, 5e9, 13, 2)));
  expect_same_rows(one, run_sweep(p, options("C", 5e8, 5e9, 13, 5)));
}

TEST(Sweep, RowsAgreeWithTheDirectCalls) {
  const LiftParameters p = test::goupitan();
  const auto rows = run_sweep(p, options("t1", 0.5, 4.5, 5));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows.front().value, 0.5);
  EXPECT_EQ(rows.back().value, 4.5);
  LiftParameters q = p;
  q.t1 = 3.5;
  EXPECT_EQ(rows[3].a_cr_eq18, a_cr_eq18(q));
  EXPECT_EQ(rows[3].xi_eq30, xi_eq30(q));
  EXPECT_EQ(*rows[3].a_cr_static, a_cr_static(q).a_cr);
  EXPECT_EQ(*rows[3].a_cr_eigen, a_cr_eigen(q).a_cr);
  EXPECT_EQ(rows[3].status, "ok");
}

TEST(Sweep, StaticCriterionDoesNotDependOnT2) {
  // Statically the gravity counterweights follow their ropes, so t2 K adds no restoring torque:
  // det S(a) = (t2 K)^2 det S_11 has the root of the chamber-and-hoist block for every t2 > 0.
  const auto rows = run_sweep(test::goupitan(), options("t2", 0.0, 10.0, 11));
  EXPECT_EQ(rows[0].a_cr_static, std::nullopt);
  EXPECT_NE(rows[0].status.find("t2 = 0"), std::string::npos) << rows[0].status;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_TRUE(rows[k].eta_static.has_value());
    EXPECT_NEAR(*rows[k].eta_static, 1.0, 1e-8) << rows[k].value;
  }
  EXPECT_GT(*rows.back().eta_eq24, 2.0);  // the printed Eq. (24) grows strongly: a finding, not a match
}

TEST(Sweep, ZeroMotorStiffnessIsARigidBodyModeNotACriticalDistance) {
  const auto rows = run_sweep(test::goupitan(), options("t1", 0.0, 1.0, 2));
  EXPECT_FALSE(rows[0].a_cr_static || rows[0].a_cr_eigen || rows[0].xi_static);
  EXPECT_NE(rows[0].status.find("t1 = 0"), std::string::npos) << rows[0].status;
  EXPECT_TRUE(rows[0].xi_eq30.has_value());  // the printed formula still has a value
  EXPECT_TRUE(rows[1].a_cr_static.has_value());
}

TEST(Sweep, HeightAndDiameterRecomputeStiffnessAndRadius) {
  const LiftParameters p = test::bundled_lifts().find("ShuiKou").parameters;
  const auto by_H = run_sweep(p, options("H", 120.0, 200.0, 3));
  EXPECT_TRUE(RelNear(*by_H[0].K, rope_stiffness_eq32(*p.E, *p.d, *p.N, 120.0), 1e-15));
  EXPECT_EQ(*by_H[0].R, p.R);
  const auto by_d = run_sweep(p, options("d", 0.032, 0.08, 3));
  EXPECT_TRUE(RelNear(*by_d[2].K, rope_stiffness_eq32(*p.E, 0.08, *p.N, *p.H), 1e-15));
  EXPECT_TRUE(RelNear(*by_d[2].R, 33.0 * 0.08, 1e-15));
  SweepOptions fixed = options("H", 120.0, 200.0, 3);
  fixed.fixed = {{"d", 0.05}};
  EXPECT_TRUE(RelNear(*run_sweep(p, fixed)[0].R, 33.0 * 0.05, 1e-15));
  // GouPitan2 has H and d; GaoBazhou has neither, so H and d cannot be swept there.
  EXPECT_THROW(run_sweep(test::bundled_lifts().find("GaoBazhou").parameters, options("H", 100.0, 200.0, 3)),
               std::invalid_argument);
}

TEST(Sweep, InvalidPointsGiveStatusRowsWithoutValues) {
  const LiftParameters p = test::goupitan();
  const auto rows = run_sweep(p, options("K", -1e7, 1e10, 3));
  EXPECT_EQ(rows[0].status.rfind("invalid: ", 0), 0u) << rows[0].status;
  EXPECT_FALSE(rows[0].a_cr_eq18 || rows[0].a_prime_eq23 || rows[0].a_dprime_eq29 || rows[0].a_cr_static ||
               rows[0].K);
  // K R^2 >= (1 + t1) C: Eq. (23) has no value, the model's criteria still do.
  EXPECT_FALSE(rows[2].a_prime_eq23.has_value());
  EXPECT_NE(rows[2].status.find("eq23"), std::string::npos) << rows[2].status;
  EXPECT_TRUE(rows[2].a_cr_static.has_value());
  const auto by_d = run_sweep(test::bundled_lifts().find("ShuiKou").parameters, options("d", -0.01, 0.05, 2));
  EXPECT_EQ(by_d[0].status.rfind("invalid: ", 0), 0u) << by_d[0].status;
  for (const auto& row : rows) {
    for (const auto& v : {row.a_cr_eq18, row.a_prime_eq23, row.a_cr_static, row.a_cr_eigen, row.eta_eq24}) {
      if (v) {
        EXPECT_TRUE(std::isfinite(*v));
      }
    }
  }
}

TEST(Sweep, ValueThatOverflowsTheModelIsAStatusOfItsRow) {
  // t2 = 5e299 and 1e300 make t2 K overflow: those rows say so, the first row is computed. The
  // closed-form static root does not depend on t2 > 0 and needs no matrix: it is the first row's.
  const auto rows = run_sweep(test::goupitan(), options("t2", 1.0, 1e300, 3));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].status, "ok");
  EXPECT_TRUE(rows[0].a_cr_static.has_value());
  for (const std::size_t k : {1u, 2u}) {
    EXPECT_NE(rows[k].status.find("makes the model matrices overflow"), std::string::npos) << rows[k].status;
    ASSERT_TRUE(rows[k].a_cr_static.has_value());
    EXPECT_DOUBLE_EQ(*rows[k].a_cr_static, *rows[0].a_cr_static);
    EXPECT_FALSE(rows[k].a_cr_eigen);
  }
}

TEST(Sweep, RejectsBadInput) {
  EXPECT_THROW(run_sweep(test::goupitan(), options("t2", 0.0, 1.0, 2'147'483'647)), std::invalid_argument);
  const LiftParameters p = test::goupitan();
  EXPECT_THROW(run_sweep(p, options("bogus", 0.0, 1.0, 3)), std::invalid_argument);
  EXPECT_THROW(run_sweep(p, options("t2", 1.0, 0.0, 3)), std::invalid_argument);
  EXPECT_THROW(run_sweep(p, options("t2", 1.0, 1.0, 3)), std::invalid_argument);
  EXPECT_THROW(run_sweep(p, options("t2", 0.0, 1.0, 1)), std::invalid_argument);
  EXPECT_THROW(run_sweep(p, options("t2", std::nan(""), 1.0, 3)), std::invalid_argument);
  EXPECT_THROW(run_sweep(p, options("t2", 0.0, 1.0, 3, -2)), std::invalid_argument);
  SweepOptions bad_fixed = options("t2", 0.0, 1.0, 3);
  bad_fixed.fixed = {{"C", -1.0}};
  EXPECT_THROW(run_sweep(p, bad_fixed), std::invalid_argument);
  bad_fixed.fixed = {{"nope", 1.0}};
  EXPECT_THROW(run_sweep(p, bad_fixed), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(Sweep, ProgressCountsThePointsToTheTotalAndChangesNoRow) {
  SweepOptions o;
  o.parameter = "t2";
  o.from = 1.0;
  o.to = 5.0;
  o.steps = 9;
  o.threads = 3;
  const std::vector<SweepRow> plain = run_sweep(test::goupitan(), o);
  test::ProgressRecorder recorder(9);
  o.progress = recorder.progress();
  const std::vector<SweepRow> reported = run_sweep(test::goupitan(), o);
  recorder.expect_complete_run();
  expect_same_rows(plain, reported);
  o.progress.report = [](std::uint64_t done, std::uint64_t) {
    if (done > 0) throw std::runtime_error("stop");
  };
  EXPECT_THROW(run_sweep(test::goupitan(), o), std::runtime_error);
}

}  // namespace
}  // namespace liftdyn
