// Tests of the divergence rule and the time-domain bisection (include/liftdyn/divergence.hpp), on a
// synthetic family with a known critical value and on every bundled lift.
#include "liftdyn/shiplift/divergence.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "support/lti_test_systems.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// The agreement target between the time-domain and the eigenvalue critical distance.
constexpr double kTimeVsEigen = 2e-3;

StateVector pitch_disturbance() {
  StateVector x0 = StateVector::Zero();
  x0(position_index(Dof::kAlpha)) = 1.0;
  return x0;
}

IntegratorOptions with(IntegratorKind kind) {
  IntegratorOptions options;
  options.kind = kind;
  return options;
}

TEST(Divergence, VerdictsOfTheSyntheticFamily) {
  const DivergenceRule rule;
  for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kCvode, IntegratorKind::kExact}) {
    const DivergenceRun bounded =
        classify_run(test::synthetic_family(3.0, 0.0), pitch_disturbance(), rule, with(kind));
    EXPECT_EQ(bounded.verdict, RunVerdict::kBounded) << enum_name(kind);
    EXPECT_EQ(bounded.integration.summary.t_final, rule.t_end);
    const DivergenceRun converging =
        classify_run(test::synthetic_family(3.0, 1.0), pitch_disturbance(), rule, with(kind));
    EXPECT_EQ(converging.verdict, RunVerdict::kConverging) << enum_name(kind);
    // q'' = q: ||x||_w = cosh t reaches 2 ||x0||_w at acosh 2 = 1.32 s; the run stops there.
    const DivergenceRun diverging =
        classify_run(test::synthetic_family(1.0, 0.0), pitch_disturbance(), rule, with(kind));
    EXPECT_EQ(diverging.verdict, RunVerdict::kDiverging) << enum_name(kind);
    EXPECT_EQ(diverging.integration.summary.status, numerics::IntegrationStatus::kStopped);
    EXPECT_GE(diverging.max_growth, rule.growth_factor);
    EXPECT_LT(diverging.integration.summary.t_final, 1.32 + rule.sample_step) << enum_name(kind);
  }
}

TEST(Divergence, BisectionFindsTheSyntheticCriticalValue) {
  for (double zeta_scale : {0.0, 1.0}) {
    DivergenceBisectionOptions options;
    int progress_calls = 0;
    options.progress = [&](int, double a_diverging, double a_stable) {
      ++progress_calls;
      EXPECT_LE(a_diverging, a_stable);
    };
    const DivergenceBisection b = bisect_divergence(
        [&](double a) { return test::synthetic_family(a, zeta_scale); }, pitch_disturbance(), 10.0, options);
    ASSERT_EQ(b.status, BisectionStatus::kFound) << b.message;
    EXPECT_LE(b.a_cr - b.a_diverging, options.tolerance);
    EXPECT_EQ(progress_calls, b.runs);
    // Slow growth near the boundary is missed only within a small distance below it (file comment).
    EXPECT_LE(b.a_cr, test::kSyntheticCritical + options.tolerance);
    EXPECT_GE(b.a_cr, test::kSyntheticCritical - 0.01) << b.message;
  }
}

/// The lifts of the full time-domain bisections: all seven, or under the sanitizers (scripts/sanitize.sh,
/// where one bisection costs ~20 times more) the first two, which run the same code of every integrator.
std::vector<LiftRecord> agreement_lifts() {
  std::vector<LiftRecord> lifts = test::bundled_lifts().lifts;
#ifdef LIFTDYN_SANITIZE_BUILD
  lifts.resize(2);
#endif
  return lifts;
}

TEST(Divergence, TimeDomainCriticalDistanceMatchesEigenOnEveryLift) {
  for (const auto& record : agreement_lifts()) {
    for (bool undamped : {false, true}) {
      const LiftParameters p = undamped ? record.parameters.undamped() : record.parameters;
      // Undamped: a_cr_eigen applies the criterion max Re(lambda) <= tol of the marginal model.
      const CriticalDistance eigen = a_cr_eigen(p);
      ASSERT_EQ(eigen.status, CriticalStatus::kFound) << eigen.message;
      for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kExact}) {
        DivergenceBisectionOptions options;
        options.integrator.kind = kind;
        const DivergenceBisection b = bisect_divergence([&](double a) { return state_matrix(p, a); },
                                                        paper_initial_state(), p.a0, options);
        ASSERT_EQ(b.status, BisectionStatus::kFound) << p.name << ": " << b.message;
        EXPECT_TRUE(test::RelNear(b.a_cr, eigen.a_cr, kTimeVsEigen))
            << p.name << (undamped ? " undamped " : " damped ") << enum_name(kind);
      }
    }
  }
}

TEST(Divergence, CvodeClassifiesEveryLiftWithinTheAgreementBand) {
  // With one stability boundary, diverging at (1 - 0.2 %) a_eigen and not at (1 + 0.2 %) a_eigen puts
  // CVODE's bisection result within 0.2 % of a_eigen (the full bisection is run for GouPitan below).
  for (const auto& record : test::bundled_lifts().lifts) {
    for (bool undamped : {false, true}) {
      const LiftParameters p = undamped ? record.parameters.undamped() : record.parameters;
      const double a_eigen = a_cr_eigen(p).a_cr;
      const DivergenceRule rule;
      const DivergenceRun below = classify_run(state_matrix(p, (1.0 - kTimeVsEigen) * a_eigen),
                                               paper_initial_state(), rule, with(IntegratorKind::kCvode));
      const DivergenceRun above = classify_run(state_matrix(p, (1.0 + kTimeVsEigen) * a_eigen),
                                               paper_initial_state(), rule, with(IntegratorKind::kCvode));
      EXPECT_EQ(below.verdict, RunVerdict::kDiverging) << p.name << ": " << below.integration.summary.message;
      EXPECT_TRUE(above.verdict == RunVerdict::kConverging || above.verdict == RunVerdict::kBounded)
          << p.name << ": " << enum_name(above.verdict);
    }
  }
}

TEST(Divergence, CvodeBisectionOnGouPitan) {
  const LiftParameters p = test::goupitan();
  DivergenceBisectionOptions options;
  options.integrator.kind = IntegratorKind::kCvode;
  options.tolerance = 0.01;  // 1 cm: ten runs fewer than 1 mm, still 1/3 of the 0.2 % band
  const DivergenceBisection b =
      bisect_divergence([&](double a) { return state_matrix(p, a); }, paper_initial_state(), p.a0, options);
  ASSERT_EQ(b.status, BisectionStatus::kFound) << b.message;
  EXPECT_TRUE(test::RelNear(b.a_cr, a_cr_eigen(p).a_cr, kTimeVsEigen));
}

TEST(Divergence, BoundedLiftResponsesStayFarBelowTheGrowthFactor) {
  // The rule's margin (file comment): stable runs from the paper's disturbance stay near ||x0||_w.
  DivergenceRule rule;
  rule.growth_factor = 1e6;  // observe only
  for (const auto& record : test::bundled_lifts().lifts) {
    const LiftParameters p = record.parameters.undamped();
    for (double a : {p.a0, (1.0 + kTimeVsEigen) * a_cr_eigen(p).a_cr}) {
      const DivergenceRun run =
          classify_run(state_matrix(p, a), paper_initial_state(), rule, with(IntegratorKind::kExact));
      EXPECT_EQ(run.verdict, RunVerdict::kBounded) << p.name << " a = " << a;
      constexpr double kBoundedGrowth = 1.3;  // observed <= 1.16, well below growth_factor = 2
      EXPECT_LT(run.max_growth, kBoundedGrowth) << p.name << " a = " << a;
    }
  }
}

TEST(Divergence, DivergingLiftRunStopsEarlyAndSaysSo) {
  const LiftParameters p = test::goupitan();
  const double a = 0.9 * a_cr_eigen(p).a_cr;
  for (IntegratorKind kind : {IntegratorKind::kRk45, IntegratorKind::kCvode, IntegratorKind::kExact}) {
    const DivergenceRun run =
        classify_run(state_matrix(p, a), paper_initial_state(), DivergenceRule{}, with(kind));
    EXPECT_EQ(run.verdict, RunVerdict::kDiverging);
    EXPECT_EQ(run.integration.summary.status, numerics::IntegrationStatus::kStopped);
    EXPECT_LT(run.integration.summary.t_final, 0.5 * kPaperSimulationTime) << enum_name(kind);
    EXPECT_NE(run.integration.summary.message.find("threshold"), std::string::npos)
        << run.integration.summary.message;
  }
}

TEST(Divergence, IntegratorFailureEndsTheBisection) {
  const LiftParameters p = test::goupitan();
  DivergenceBisectionOptions options;
  options.integrator.kind = IntegratorKind::kCvode;
  options.integrator.cvode.max_steps = 5;
  const DivergenceBisection b =
      bisect_divergence([&](double a) { return state_matrix(p, a); }, paper_initial_state(), p.a0, options);
  EXPECT_EQ(b.status, BisectionStatus::kFailed);
  EXPECT_EQ(b.runs, 1);
  EXPECT_NE(b.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << b.message;
}

TEST(Divergence, NoCrossingIsReported) {
  DivergenceBisectionOptions options;
  options.a_min = 2.5;  // the synthetic family is stable on [2.5, a_max]
  const DivergenceBisection b = bisect_divergence([](double a) { return test::synthetic_family(a, 1.0); },
                                                  pitch_disturbance(), 10.0, options);
  EXPECT_EQ(b.status, BisectionStatus::kNoDivergence) << b.message;
}

// Issue 10 item 1: a tolerance below ulp(a_cr) (critical --method time --tolerance 3e-15) never ended.
TEST(Divergence, AToleranceBelowWhatDoubleResolvesIsClampedAndSaidSo) {
  auto family = [](double a) { return test::synthetic_family(a, 1.0); };
  DivergenceBisectionOptions options;
  options.integrator.kind = IntegratorKind::kExact;
  options.tolerance = 1e-300;
  const DivergenceBisection b = bisect_divergence(family, pitch_disturbance(), 10.0, options);
  ASSERT_EQ(b.status, BisectionStatus::kFound) << b.message;
  EXPECT_GT(b.tolerance, options.tolerance);
  EXPECT_LE(b.a_cr - b.a_diverging, b.tolerance);
  EXPECT_LE(b.tolerance, 4.0 * 2.0 * std::numeric_limits<double>::epsilon() * b.a_cr);
  EXPECT_NE(b.message.find("clamped"), std::string::npos) << b.message;
  EXPECT_LT(b.runs, 80);
  // The run cap ends a bisection that has not reached its tolerance.
  options.tolerance = 1e-3;
  options.max_runs = 6;
  const DivergenceBisection capped = bisect_divergence(family, pitch_disturbance(), 10.0, options);
  EXPECT_EQ(capped.status, BisectionStatus::kMaxRuns) << capped.message;
  EXPECT_EQ(capped.runs, 6);
  EXPECT_STREQ(enum_name(capped.status), "max-runs");
  options.max_runs = 0;
  EXPECT_THROW(bisect_divergence(family, pitch_disturbance(), 10.0, options), std::invalid_argument);
}

TEST(Divergence, CallerMistakesThrow) {
  DivergenceBisectionOptions options;
  options.tolerance = 0.0;
  auto family = [](double a) { return test::synthetic_family(a, 1.0); };
  EXPECT_THROW(bisect_divergence(family, pitch_disturbance(), 10.0, options), std::invalid_argument);
  EXPECT_THROW(bisect_divergence(family, pitch_disturbance(), -1.0, DivergenceBisectionOptions{}),
               std::invalid_argument);
  DivergenceRule rule;
  rule.growth_factor = 1.0;
  try {
    classify_run(test::synthetic_family(3.0, 1.0), pitch_disturbance(), rule, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("growth_factor must be > 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(classify_run(test::synthetic_family(3.0, 1.0), StateVector::Zero(), DivergenceRule{}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
