#include "liftdyn/shiplift/critical_distance.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <string>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// The agreement target between the two matrix criteria.
constexpr double kMethodAgreement = 1e-6;

// a_cr_eigen() returns the static root itself when its probes certify it, so it is compared here with
// the bracketing search on the spectral abscissa (a_cr_eigen_search), which computes no static root:
// the closed-form static root, the search on det S of the assembled matrix and the search on the
// eigenvalues are three independent computations of the same a_cr.
TEST(CriticalDistance, StaticAndEigenAgreeOnEveryBundledLift) {
  for (const auto& record : test::bundled_lifts().lifts) {
    for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      CriticalDistanceOptions options;
      options.variant = variant;
      const CriticalDistance s = a_cr_static(record.parameters, options);
      const CriticalDistance s_search = a_cr_static_search(record.parameters, options);
      const CriticalDistance e_search = a_cr_eigen_search(record.parameters, options);
      ASSERT_EQ(s.status, CriticalStatus::kFound) << record.parameters.name << ": " << s.message;
      ASSERT_EQ(s_search.status, CriticalStatus::kFound)
          << record.parameters.name << ": " << s_search.message;
      ASSERT_EQ(e_search.status, CriticalStatus::kFound)
          << record.parameters.name << ": " << e_search.message;
      EXPECT_TRUE(test::RelNear(e_search.a_cr, s.a_cr, kMethodAgreement)) << record.parameters.name;
      EXPECT_TRUE(test::RelNear(e_search.a_cr, s_search.a_cr, kMethodAgreement)) << record.parameters.name;
      EXPECT_TRUE(test::RelNear(a_cr_eigen(record.parameters, options).a_cr, e_search.a_cr, kMethodAgreement))
          << record.parameters.name;
    }
  }
}

TEST(CriticalDistance, UndampedEigenCriterionMatchesStatic) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const CriticalDistance s = a_cr_static(record.parameters);
    const CriticalDistance e = a_cr_eigen(record.parameters.undamped());
    ASSERT_EQ(e.status, CriticalStatus::kFound) << e.message;
    EXPECT_TRUE(test::RelNear(e.a_cr, s.a_cr, kMethodAgreement)) << record.parameters.name;
  }
}

TEST(CriticalDistance, StabilityChangesAcrossTheRoot) {
  const LiftParameters p = test::goupitan();
  const double a_cr = a_cr_eigen(p).a_cr;
  EXPECT_EQ(spectral_verdict(state_matrix(p, a_cr * (1 + 1e-4))), Verdict::kStable);
  EXPECT_EQ(spectral_verdict(state_matrix(p, a_cr * (1 - 1e-4))), Verdict::kUnstable);
  EXPECT_GT(assemble_second_order(p, a_cr * 1.01).S.determinant(), 0.0);
  EXPECT_LT(assemble_second_order(p, a_cr * 0.99).S.determinant(), 0.0);
}

TEST(CriticalDistance, ReportsWhenNoCrossingExists) {
  // Stiff enough ropes: stable at every a down to 1 mm is impossible (a -> 0 loses the rope torque),
  // so shrink the probed range instead: above a_cr only.
  const LiftParameters p = test::goupitan();
  CriticalDistanceOptions options;
  options.search.a_min = 25.0;
  const CriticalDistance c = a_cr_static(p, options);
  EXPECT_EQ(c.status, CriticalStatus::kNoCrossing) << c.message;
  options.search.a_min = 1e-3;
  options.search.a_max = 10.0;  // unstable at the largest probed a
  EXPECT_EQ(a_cr_eigen(p, options).status, CriticalStatus::kUnstableAtMaximum);
  EXPECT_EQ(a_cr_static(p, options).status, CriticalStatus::kUnstableAtMaximum);
}

// The entries of `critical`: a_cr only when found, the status's name, the flags and counts as they are.
TEST(CriticalDistance, FieldsReadTheResultAndLeaveAnUnfoundDistanceEmpty) {
  const CriticalDistance found = a_cr_eigen(test::goupitan());
  ASSERT_EQ(found.status, CriticalStatus::kFound);
  auto get = [](const CriticalDistance& c, const char* name) {
    return find_field<CriticalDistance>(name).get(c);
  };
  EXPECT_EQ(get(found, "a_cr"), FieldValue(found.a_cr));
  EXPECT_EQ(get(found, "status"), FieldValue(std::string("found")));
  EXPECT_EQ(get(found, "marginal"), FieldValue(Flag(false)));
  EXPECT_EQ(get(found, "evaluations"), FieldValue(std::int64_t{found.evaluations}));
  EXPECT_EQ(get(found, "message"), FieldValue(found.message));
  CriticalDistanceOptions options;
  options.search.a_max = 10.0;
  const CriticalDistance unstable = a_cr_static(test::goupitan(), options);
  EXPECT_EQ(get(unstable, "a_cr"), FieldValue());
  EXPECT_EQ(get(unstable, "status"), FieldValue(std::string(enum_name(CriticalStatus::kUnstableAtMaximum))));
  EXPECT_STREQ(find_field<CriticalDistance>("a_cr").unit, "m");
}

TEST(CriticalDistance, IndependentOfCounterweightRopeStiffnessUnlikeEq18) {
  // Statically the counterweights follow their ropes (y2 = -R phi1, y3 = -R phi2), so t2 K drops out
  // of det S(a) = 0, and the divergence boundary of A with it; Eq. (18) depends on t2 (docs/model.md).
  LiftParameters p = test::goupitan();
  const double base_static = a_cr_static(p).a_cr;
  const double base_eigen = a_cr_eigen(p).a_cr;
  for (double t2 : {0.5, 2.0, 8.0}) {
    p.t2 = t2;
    EXPECT_TRUE(test::RelNear(a_cr_static(p).a_cr, base_static, 1e-10)) << "t2 = " << t2;
    EXPECT_TRUE(test::RelNear(a_cr_eigen(p).a_cr, base_eigen, 1e-8)) << "t2 = " << t2;
  }
}

TEST(CriticalDistance, GrowsWithOverturningStiffness) {
  LiftParameters p = test::goupitan();
  const double base = a_cr_static(p).a_cr;
  p.Cs *= 1.2;
  EXPECT_GT(a_cr_static(p).a_cr, base);
}

TEST(CriticalDistance, TimeMethodMatchesEigenForBothModelVariants) {
  const LiftParameters p = test::goupitan();
  for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
    TimeCriticalDistanceOptions time;
    time.variant = variant;
    time.bisection.integrator.kind = IntegratorKind::kExact;
    CriticalDistanceOptions eigen_options;
    eigen_options.variant = variant;
    const CriticalDistance t = a_cr_time(p, time);
    ASSERT_EQ(t.status, CriticalStatus::kFound) << t.message;
    EXPECT_TRUE(test::RelNear(t.a_cr, a_cr_eigen(p, eigen_options).a_cr, 2e-3)) << enum_name(variant);
    EXPECT_GT(t.evaluations, 10);  // bracket search + bisection from a0 to 1 mm: 17 runs of 500 s
    EXPECT_NE(t.message.find("time domain"), std::string::npos) << t.message;
  }
}

TEST(CriticalDistance, TimeMethodReportsARunFailure) {
  TimeCriticalDistanceOptions time;
  time.bisection.integrator.kind = IntegratorKind::kCvode;
  time.bisection.integrator.cvode.max_steps = 5;
  const CriticalDistance t = a_cr_time(test::goupitan(), time);
  EXPECT_EQ(t.status, CriticalStatus::kFailed);
  EXPECT_NE(t.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << t.message;
}

TEST(CriticalDistance, Eq18ResultCarriesTheFormulaOrItsFailure) {
  const LiftParameters p = test::bundled_lifts().find("GouPitan2").parameters;
  const CriticalDistance c = a_cr_eq18_result(p);
  ASSERT_EQ(c.status, CriticalStatus::kFound);
  EXPECT_EQ(c.value(), a_cr_eq18(p));
  EXPECT_EQ(c.message, "Eq. (18) as printed: a_cr = 18.243241 m");
  LiftParameters q = p;
  q.t2 = 1e3;  // the radicand of Eq. (18) turns negative
  ASSERT_FALSE(a_cr_eq18(q));
  const CriticalDistance none = a_cr_eq18_result(q);
  EXPECT_EQ(none.status, CriticalStatus::kFailed);
  EXPECT_FALSE(none.value());
  EXPECT_EQ(none.message, "Eq. (18) has no real value");
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(CriticalDistance, EigenFromTheStaticRootAgreesWithTheBracketingSearch) {
  for (const auto& record : test::bundled_lifts().lifts) {
    for (const bool undamped : {false, true}) {
      for (const ModelVariant v : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
        SCOPED_TRACE(record.parameters.name + (undamped ? " undamped" : " damped"));
        const LiftParameters p = undamped ? record.parameters.undamped() : record.parameters;
        CriticalDistanceOptions options;
        options.variant = v;
        const CriticalDistance fast = a_cr_eigen(p, options), search = a_cr_eigen_search(p, options);
        ASSERT_EQ(fast.status, CriticalStatus::kFound);
        ASSERT_EQ(search.status, CriticalStatus::kFound);
        EXPECT_EQ(fast.marginal, undamped);
        if (undamped) {  // marginal: the probes are not stable, the whole search decides
          EXPECT_EQ(fast.a_cr, search.a_cr);
          continue;
        }
        // No fall-back: 5 clearly stable spectra certify the static root; the verdict is stable above
        // the crossing eigenvalue's error bound and unstable below the root.
        EXPECT_EQ(fast.evaluations, options.eigen_probes);
        EXPECT_EQ(fast.a_cr, a_cr_static(p, options).a_cr);
        EXPECT_EQ(spectral_verdict(state_matrix(p, fast.a_cr * (1 + 1e-9), v)), Verdict::kStable);
        EXPECT_EQ(spectral_verdict(state_matrix(p, fast.a_cr * (1 - 1e-9), v)), Verdict::kUnstable);
        // The search's root is that of max(Re lambda + bound): above the static root by the crossing
        // eigenvalue's error bound, measured 1.2e-11 .. 9.3e-11 relative on the bundled lifts.
        EXPECT_GE(search.a_cr, fast.a_cr);
        EXPECT_TRUE(test::RelNear(fast.a_cr, search.a_cr, 2e-10));
      }
    }
  }
  CriticalDistanceOptions bad;
  bad.eigen_probes = 0;
  EXPECT_THROW(a_cr_eigen(test::goupitan(), bad), std::invalid_argument);
}

TEST(CriticalMethod, DispatchIsTheDirectCallAndNamesRoundTrip) {
  const LiftParameters p = test::goupitan();
  EXPECT_EQ(critical_distance(p, CriticalMethod::kStatic).a_cr, a_cr_static(p).a_cr);
  EXPECT_EQ(critical_distance(p, CriticalMethod::kEigen).a_cr, a_cr_eigen(p).a_cr);
  const CriticalDistance eq18 = critical_distance(p, CriticalMethod::kEq18);
  ASSERT_EQ(eq18.status, CriticalStatus::kFound);
  EXPECT_EQ(eq18.a_cr, *a_cr_eq18(p));
  EXPECT_EQ(eq18.evaluations, 0);
  for (const CriticalMethod m :
       {CriticalMethod::kEq18, CriticalMethod::kStatic, CriticalMethod::kEigen, CriticalMethod::kTime}) {
    EXPECT_EQ(parse_enum<CriticalMethod>(enum_name(m)), m);
  }
  EXPECT_THROW(parse_enum<CriticalMethod>("magic"), std::invalid_argument);
}

TEST(CriticalMethod, Eq18WithoutARealValueIsAFailedStatusNotAnException) {
  LiftParameters p = test::goupitan();
  p.R = 10.0;  // with t1 = t2 = 0 and a large hoist radius the radicand of Eq. (18) is negative
  p.t1 = 0.0;
  p.t2 = 0.0;
  ASSERT_FALSE(a_cr_eq18(p).has_value());
  const CriticalDistance c = a_cr_eq18_result(p);
  EXPECT_EQ(c.status, CriticalStatus::kFailed);
  EXPECT_FALSE(c.value().has_value());
  EXPECT_NE(c.message.find("no real value"), std::string::npos);
}

// Issue 9 item 7: K x 1e6 gave a_cr_eigen = 2.61 m < a0 = 36.2 m but verdict marginal (spectral
// abscissa -3.4e-7 inside the fixed band 1e-10 max|lambda|), so stable_at_a0 = false. Now a_cr_eigen and
// the verdict use the same per-eigenvalue bounds: the bundled design is stable; for K x 1e6 the first-order
// bound of the slow pitch mode (||B|| grows with K) exceeds |Re| = 3.4e-7, and its verified enclosure
// (eigenvalue_enclosure.hpp) decides it: both say stable.
TEST(CriticalDistance, VerdictAndEigenCriticalDistanceAgreeOnWeaklyDampedDesigns) {
  for (double k_scale : {1.0, 1e6}) {
    LiftParameters p = test::goupitan();
    p.K *= k_scale;
    const CriticalDistance c = a_cr_eigen(p);
    ASSERT_EQ(c.status, CriticalStatus::kFound) << c.message;
    ASSERT_LT(c.a_cr, p.a0);
    const StabilityReport r = analyze_stability(state_matrix(p, p.a0));
    EXPECT_EQ(c.marginal, r.verdict == Verdict::kMarginal) << "K x " << k_scale;
    EXPECT_EQ(r.verdict, Verdict::kStable) << "K x " << k_scale;
    EXPECT_TRUE(r.verdicts_agree) << "K x " << k_scale;
    EXPECT_EQ(spectral_verdict(state_matrix(p, c.a_cr * (1 + 1e-9))), r.verdict);
    EXPECT_EQ(spectral_verdict(state_matrix(p, c.a_cr * (1 - 1e-6))), Verdict::kUnstable);
  }
}

// gamma1 = gamma3 = 0 with gamma2 > 0 leaves the symmetric modes undamped: never asymptotically stable;
// critical said unstable_at_maximum.
TEST(CriticalDistance, AModeLeftUndampedIsMarginalNotUnstable) {
  LiftParameters p = test::goupitan();
  p.gamma1 = 0.0;
  p.gamma3 = 0.0;
  const CriticalDistance c = a_cr_eigen(p);
  ASSERT_EQ(c.status, CriticalStatus::kFound) << c.message;
  EXPECT_TRUE(c.marginal);
  EXPECT_NE(c.message.find("never asymptotically stable"), std::string::npos) << c.message;
  EXPECT_EQ(spectral_verdict(state_matrix(p, p.a0)), Verdict::kMarginal);
  EXPECT_EQ(spectral_verdict(state_matrix(p, c.a_cr * 0.99)), Verdict::kUnstable);
  EXPECT_TRUE(p.damped());
  EXPECT_FALSE(p.undamped().damped());
  const CriticalDistance undamped = a_cr_eigen(p.undamped());
  EXPECT_TRUE(undamped.marginal);
  EXPECT_TRUE(test::RelNear(undamped.a_cr, a_cr_static(p).a_cr, 1e-6));
}

// Issue 10 item 7: with C x 1e-6 GaoBazhou's a_cr_eigen is 803 m while the time rule finds 139 m: the
// modes between grow too slowly to double in 500 s from the disturbance. The time method's message says so.
TEST(CriticalDistance, TimeRuleSaysWhenItCannotSeeTheGrowth) {
  LiftParameters p = test::bundled_lifts().find("GaoBazhou").parameters;
  p.C *= 1e-6;
  TimeCriticalDistanceOptions time;
  time.bisection.integrator.kind = IntegratorKind::kExact;
  const CriticalDistance t = a_cr_time(p, time);
  ASSERT_EQ(t.status, CriticalStatus::kFound) << t.message;
  const CriticalDistance e = a_cr_eigen(p);
  ASSERT_EQ(e.status, CriticalStatus::kFound) << e.message;
  EXPECT_GT(e.a_cr, 4.0 * t.a_cr);
  EXPECT_NE(t.message.find("does not see: the eigenvalue criterion is the reference"), std::string::npos)
      << t.message;
  EXPECT_EQ(spectral_verdict(state_matrix(p, t.a_cr)), Verdict::kUnstable);
}

// Issue 10 item 7: t2 = 0 makes S singular for every a: the static criterion fails, the spectrum keeps a
// zero eigenvalue, so the eigen criterion is the unstable/marginal boundary (said, not unstable-at-maximum).
TEST(CriticalDistance, RigidModeOfT2ZeroIsMarginalForTheEigenCriterion) {
  LiftParameters p = test::goupitan();
  p.t2 = 0.0;
  EXPECT_EQ(a_cr_static(p).status, CriticalStatus::kFailed);
  const CriticalDistance e = a_cr_eigen(p);
  ASSERT_EQ(e.status, CriticalStatus::kFound) << e.message;
  EXPECT_TRUE(e.marginal);
  EXPECT_EQ(spectral_verdict(state_matrix(p, 1.01 * e.a_cr)), Verdict::kMarginal);
  EXPECT_EQ(spectral_verdict(state_matrix(p, 0.99 * e.a_cr)), Verdict::kUnstable);
}

// Item 5 of the certified-answers review: X08 (gamma2 = 0) and X16 (gamma1 = gamma2 = 0) are stable at a0
// (abscissae -9.5e-10, -3.5e-10) but `critical --method eigen` said "never asymptotically stable": the
// slow pair's first-order bound exceeded its Re at a_max. The critical distance, the verdict at a0 and
// the batch now give one answer.
TEST(CriticalDistance, PartlyDampedStableDesignsAgreeWithTheVerdictAtA0) {
  for (const char* name : {"X08", "X16"}) {
    const LiftParameters p = test::partly_damped_designs().find(name).parameters;
    const CriticalDistance c = a_cr_eigen(p);
    ASSERT_EQ(c.status, CriticalStatus::kFound) << c.message;
    EXPECT_FALSE(c.marginal) << c.message;
    EXPECT_EQ(c.message.find("never asymptotically stable"), std::string::npos) << c.message;
    EXPECT_LT(c.a_cr, p.a0) << name;
    EXPECT_EQ(spectral_verdict(state_matrix(p, p.a0)), Verdict::kStable) << name;
    const CriticalDistance search = a_cr_eigen_search(p);
    ASSERT_EQ(search.status, CriticalStatus::kFound) << search.message;
    EXPECT_FALSE(search.marginal) << search.message;
    EXPECT_TRUE(test::RelNear(search.a_cr, c.a_cr, 1e-6)) << name;
  }
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(CriticalDistance, EigenFromAGivenStaticRootIsTheSameCall) {
  for (const auto& record : test::bundled_lifts().lifts) {
    for (const bool undamped : {false, true}) {
      SCOPED_TRACE(record.parameters.name + (undamped ? " undamped" : " damped"));
      const LiftParameters p = undamped ? record.parameters.undamped() : record.parameters;
      CriticalDistanceOptions options;
      const StaticCriticalDistance s =
          static_critical_distance(model_inputs(p), options.search.a_min, options.search.a_max);
      const CriticalDistance given = a_cr_eigen(p, options, s), computed = a_cr_eigen(p, options);
      EXPECT_EQ(given.status, computed.status);
      EXPECT_EQ(given.a_cr, computed.a_cr);
      EXPECT_EQ(given.evaluations, computed.evaluations);
      EXPECT_EQ(given.marginal, computed.marginal);
      EXPECT_EQ(given.message, computed.message);
    }
  }
  // The root given is the one used: without one, the whole search runs (about 30 decompositions).
  const LiftParameters p = test::goupitan();
  const CriticalDistance searched =
      a_cr_eigen(p, {}, StaticCriticalDistance{CriticalStatus::kNoCrossing, 0.0});
  EXPECT_EQ(searched.evaluations, a_cr_eigen_search(p, {}).evaluations);
  EXPECT_GT(searched.evaluations, CriticalDistanceOptions{}.eigen_probes);
  LiftParameters bad = p;
  bad.K = -1.0;  // validated as in a_cr_eigen(p, options)
  EXPECT_THROW(a_cr_eigen(bad, {}, StaticCriticalDistance{CriticalStatus::kFound, 18.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
