// Tests of the common integrator interface (include/liftdyn/integrator.hpp) on the ship lift: the three
// integrators agree, the undamped lift keeps its energy, RK45 meets the closed form of the test system.
#include "liftdyn/shiplift/integrator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/simulation.hpp"
#include "support/lti_test_systems.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

IntegratorOptions tight(IntegratorKind kind) {
  IntegratorOptions options;
  options.kind = kind;
  options.rk45.rtol = options.cvode.rtol = 1e-9;
  options.rk45.atol = options.cvode.atol = 1e-12;
  return options;
}

// Sampled trajectory of the lift at a0 (paper's disturbance) for 100 s, one sample per second.
std::vector<StateVector> lift_trajectory(const LiftParameters& p, IntegratorKind kind) {
  LtiProblem problem;
  problem.A = state_matrix(p, p.a0);
  problem.x0 = paper_initial_state();
  problem.t_end = 100.0;
  problem.output_step = 1.0;
  std::vector<StateVector> samples;
  const LtiResult result = integrate_lti(problem, tight(kind), [&](double, const StateVector& x) {
    samples.push_back(x);
    return true;
  });
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
  return samples;
}

TEST(Integrator, Rk45CvodeAndExactAgreeOnTheLiftTrajectory) {
  for (bool undamped : {false, true}) {
    const LiftParameters p = undamped ? test::goupitan().undamped() : test::goupitan();
    const auto exact = lift_trajectory(p, IntegratorKind::kExact);
    const auto rk45 = lift_trajectory(p, IntegratorKind::kRk45);
    const auto cvode = lift_trajectory(p, IntegratorKind::kCvode);
    ASSERT_EQ(exact.size(), 101u);
    ASSERT_EQ(rk45.size(), exact.size());
    ASSERT_EQ(cvode.size(), exact.size());
    // Scale of the response: its largest state component over the run.
    double scale = 0.0;
    for (const auto& x : exact) scale = std::max(scale, x.cwiseAbs().maxCoeff());
    double rk45_error = 0.0;
    double cvode_error = 0.0;
    for (std::size_t k = 0; k < exact.size(); ++k) {
      rk45_error = std::max(rk45_error, (rk45[k] - exact[k]).cwiseAbs().maxCoeff());
      cvode_error = std::max(cvode_error, (cvode[k] - exact[k]).cwiseAbs().maxCoeff());
    }
    // rtol 1e-9 per step, accumulated over ~10^4 steps (RK45) / ~10^5 steps (CVODE) of oscillation.
    constexpr double kRk45Agreement = 1e-6;
    constexpr double kCvodeAgreement = 1e-4;
    EXPECT_LT(rk45_error, kRk45Agreement * scale) << (undamped ? "undamped" : "damped");
    EXPECT_LT(cvode_error, kCvodeAgreement * scale) << (undamped ? "undamped" : "damped");
  }
}

TEST(Integrator, EnergyDriftIsBoundedOnTheUndampedLift) {
  // Undamped and stable at a0, A has purely imaginary eigenvalues, and the modal energy
  // H(x) = ||V^-1 x||^2 (V: eigenvectors of A) is an exact invariant of X' = A X. Its drift over 500 s
  // measures the integrator's artificial damping or growth.
  const LiftParameters p = test::goupitan().undamped();
  const StateMatrix A = state_matrix(p, p.a0);
  const Eigen::EigenSolver<StateMatrix> eigen(A);
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> v_inverse =
      eigen.eigenvectors().inverse();
  auto energy = [&](const StateVector& x) {
    return (v_inverse * x.cast<std::complex<double>>()).squaredNorm();
  };
  LtiProblem problem;
  problem.A = A;
  problem.x0 = paper_initial_state();
  problem.t_end = kPaperSimulationTime;
  problem.output_step = 10.0;
  const double h0 = energy(problem.x0);
  struct Case {
    IntegratorKind kind;
    double bound;  // relative drift allowed over 500 s
  };
  // Exact: rounding only. RK45 / CVODE at rtol 1e-9: each step errs by ~rtol, tens of thousands of steps.
  for (const Case c : {Case{IntegratorKind::kExact, 1e-9}, Case{IntegratorKind::kRk45, 1e-4},
                       Case{IntegratorKind::kCvode, 1e-3}}) {
    double drift = 0.0;
    const LtiResult result = integrate_lti(problem, tight(c.kind), [&](double, const StateVector& x) {
      drift = std::max(drift, std::abs(energy(x) - h0) / h0);
      return true;
    });
    ASSERT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
    EXPECT_LT(drift, c.bound) << enum_name(c.kind);
  }
}

TEST(Integrator, InvalidProblemThrowsWithCallerName) {
  LtiProblem problem;
  problem.t_end = 1.0;
  problem.output_step = -1.0;
  try {
    integrate_lti(problem, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("output_step must be finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liftdyn

// The contract of integrate_lti() (lti_problem.hpp) that every integrator keeps, as one typed suite run
// for each kind, as Drake's explicit_error_controlled_integrator_test.h runs one suite for each of its
// integrators: the observer's stop, a non-finite start, the step limit, the stop threshold, accuracy
// against the closed form, the response to the tolerance and the order. What only one integrator has
// (CVODE's linear solver, the exact propagator's last short step) stays in its own test file.
namespace liftdyn {
namespace {

struct Rk45Kind {
  static constexpr const char* kName = "Rk45";
  static IntegratorOptions options() { return IntegratorOptions{}.with_kind(IntegratorKind::kRk45); }
  static constexpr bool kAdaptive = true;
  static constexpr double kClosedFormError = 1e-6;  // dense output of order 4 at rtol 1e-9
};
template <CvodeMethod kMethod>
struct CvodeKind {
  static constexpr const char* kName = kMethod == CvodeMethod::kAdams ? "CvodeAdams" : "CvodeBdf";
  static IntegratorOptions options() {
    IntegratorOptions o = IntegratorOptions{}.with_kind(IntegratorKind::kCvode);
    o.cvode.method = kMethod;
    return o;
  }
  static constexpr bool kAdaptive = true;
  static constexpr double kClosedFormError = 1e-5;  // multistep: a few thousand rtol over 20 s
};
struct ExactKind {
  static constexpr const char* kName = "Exact";
  static IntegratorOptions options() { return IntegratorOptions{}.with_kind(IntegratorKind::kExact); }
  static constexpr bool kAdaptive = false;           // fixed steps exp(A h): no tolerance, no step limit
  static constexpr double kClosedFormError = 1e-10;  // rounding only
};
using CvodeAdamsKind = CvodeKind<CvodeMethod::kAdams>;
using CvodeBdfKind = CvodeKind<CvodeMethod::kBdf>;

// Tolerances of the adaptive kinds (RK45 and CVODE share StepControl); the exact propagator has none.
IntegratorOptions with_tolerances(IntegratorOptions o, double rtol, double atol) {
  o.rk45.rtol = o.cvode.rtol = rtol;
  o.rk45.atol = o.cvode.atol = atol;
  return o;
}

// Largest deviation from the closed form of the seven oscillators on the problem's grid.
double closed_form_error(const LtiProblem& problem, const IntegratorOptions& options,
                         long* samples = nullptr) {
  double worst = 0.0;
  const LtiResult result = integrate_lti(problem, options, [&](double t, const StateVector& x) {
    worst = std::max(worst, (x - test::oscillator_solution(t, test::oscillator_q0())).cwiseAbs().maxCoeff());
    if (samples) ++*samples;
    return true;
  });
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kSuccess) << result.summary.message;
  return worst;
}

// The kinds' names in the test names (IntegratorConformance/Rk45.*); clang's -Wpedantic also asks
// for this third argument of TYPED_TEST_SUITE.
struct KindName {
  template <class Kind>
  static std::string GetName(int) {
    return Kind::kName;
  }
};

template <class Kind>
class IntegratorConformance : public ::testing::Test {};
using Kinds = ::testing::Types<Rk45Kind, CvodeAdamsKind, CvodeBdfKind, ExactKind>;
TYPED_TEST_SUITE(IntegratorConformance, Kinds, KindName);
// What only the adaptive kinds have: a step limit and a tolerance.
template <class Kind>
class AdaptiveIntegratorConformance : public ::testing::Test {};
using AdaptiveKinds = ::testing::Types<Rk45Kind, CvodeAdamsKind, CvodeBdfKind>;
TYPED_TEST_SUITE(AdaptiveIntegratorConformance, AdaptiveKinds, KindName);

TYPED_TEST(IntegratorConformance, ObserverDecliningASampleStopsTheRunThere) {
  long calls = 0;
  const LtiResult result = integrate_lti(test::oscillator_problem(10.0, 1.0), TypeParam::options(),
                                         [&](double, const StateVector&) { return ++calls < 3; });
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kStopped) << result.summary.message;
  EXPECT_EQ(calls, 3);  // no sample after the declined one at t = 2
  // CVODE and the exact propagator end at the declined sample; RK45 at the end of the step that
  // holds it (its samples are interpolated inside the step), before the next sample.
  EXPECT_GE(result.summary.t_final, 2.0);
  EXPECT_LT(result.summary.t_final, 3.0);
  if (TypeParam::options().kind != IntegratorKind::kRk45) {
    EXPECT_DOUBLE_EQ(result.summary.t_final, 2.0);
  }
  // Declining the t = 0 sample stops before the first step.
  const LtiResult at_start = integrate_lti(test::oscillator_problem(10.0, 1.0), TypeParam::options(),
                                           [](double, const StateVector&) { return false; });
  EXPECT_EQ(at_start.summary.status, numerics::IntegrationStatus::kStopped);
  EXPECT_EQ(at_start.summary.steps, 0);
  EXPECT_EQ(at_start.summary.t_final, 0.0);
}

TYPED_TEST(IntegratorConformance, NonFiniteStartIsAStatusBeforeAnyStep) {
  for (const double bad :
       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    LtiProblem problem = test::oscillator_problem(1.0, 0.5);
    problem.x0(3) = bad;
    long calls = 0;
    const LtiResult result = integrate_lti(problem, TypeParam::options(), [&](double, const StateVector&) {
      ++calls;
      return true;
    });
    EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kNonFiniteState) << bad;
    EXPECT_EQ(result.summary.steps, 0);
    EXPECT_EQ(calls, 0);
  }
}

TYPED_TEST(AdaptiveIntegratorConformance, StepLimitEndsTheRunEarlyAndSilently) {
  IntegratorOptions options = TypeParam::options();
  options.rk45.max_steps = options.cvode.max_steps = 5;
  testing::internal::CaptureStderr();
  const LtiResult result = integrate_lti(test::oscillator_problem(100.0, 0.0), options);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kMaxSteps) << result.summary.message;
  EXPECT_TRUE(result.summary.failed());
  EXPECT_LE(result.summary.steps, 5);
  EXPECT_LT(result.summary.t_final, 100.0);
  EXPECT_TRUE(printed.empty()) << printed;
}

TYPED_TEST(IntegratorConformance, StopThresholdEndsTheRunAtTheFirstCrossing) {
  // ||x||_w = cosh t reaches 10 at acosh(10). CVODE locates the crossing by root finding; RK45 and the
  // exact propagator test the end of each step, here at most 0.01 s long.
  constexpr double kStep = 0.01;
  IntegratorOptions options = with_tolerances(TypeParam::options(), 1e-10, 1e-12);
  options.rk45.max_step = kStep;
  options.exact.step = kStep;
  const LtiProblem problem = test::cosh_threshold_problem();
  const LtiResult result = integrate_lti(problem, options);
  EXPECT_EQ(result.summary.status, numerics::IntegrationStatus::kStopped) << result.summary.message;
  constexpr double kRootTolerance = 1e-6;
  const double crossing = std::acosh(10.0);
  EXPECT_GE(result.summary.t_final, crossing - kRootTolerance);
  EXPECT_LE(result.summary.t_final,
            crossing + (options.kind == IntegratorKind::kCvode ? kRootTolerance : kStep));
  EXPECT_GE(problem.stop_norm(result.x_final), 10.0 * (1.0 - kRootTolerance));
}

TYPED_TEST(IntegratorConformance, MatchesTheClosedFormOnEveryGridPoint) {
  long samples = 0;
  const double error = closed_form_error(test::oscillator_problem(20.0, 0.25),
                                         with_tolerances(TypeParam::options(), 1e-9, 1e-12), &samples);
  EXPECT_EQ(samples, 81);  // t = 0, 0.25, ..., 20
  EXPECT_LT(error, TypeParam::kClosedFormError);
}

TYPED_TEST(AdaptiveIntegratorConformance, ErrorFollowsTheTolerance) {
  // Tightening rtol and atol by 1e4 cuts the global error by at least 1e2 (tolerance proportionality
  // up to the growth of the error over the run) and keeps it within 1e3 times the tolerance.
  const LtiProblem problem = test::oscillator_problem(20.0, 0.25);
  const double loose = closed_form_error(problem, with_tolerances(TypeParam::options(), 1e-5, 1e-7));
  const double tight = closed_form_error(problem, with_tolerances(TypeParam::options(), 1e-9, 1e-11));
  EXPECT_LT(100.0 * tight, loose) << loose << " " << tight;
  EXPECT_LT(loose, 1e3 * 1e-5);
  EXPECT_LT(tight, 1e3 * 1e-9);
}

TYPED_TEST(IntegratorConformance, WorkGrowsAsTheOrderPredicts) {
  const LtiProblem problem = test::oscillator_problem(20.0, 0.0);
  if constexpr (!TypeParam::kAdaptive) {
    // No truncation error: the error stays at rounding for a step 10 times longer.
    for (const double h : {0.01, 0.1}) {
      IntegratorOptions options = TypeParam::options();
      options.exact.step = h;
      const LtiResult r = integrate_lti(problem, options);
      EXPECT_LT((r.x_final - test::oscillator_solution(20.0, test::oscillator_q0())).cwiseAbs().maxCoeff(),
                TypeParam::kClosedFormError)
          << h;
    }
  } else {
    // A method whose local error is O(h^(q+1)) and that keeps it at the tolerance takes steps
    // h ~ tol^(1/(q+1)), so N(tol) ~ tol^(-1/(q+1)): RK45 controls its order-4 estimate (q + 1 = 5);
    // CVODE is held at max_order 2 and 3 (q + 1 = 3, 4). Measured over tol = 1e-4 .. 1e-8: RK45 0.202,
    // Adams 0.333 and 0.246, BDF 0.332 and 0.256 against 1/5, 1/3 and 1/4.
    constexpr double kExponentTolerance = 0.025;
    const std::vector<int> orders =
        TypeParam::options().kind == IntegratorKind::kRk45 ? std::vector<int>{4} : std::vector<int>{2, 3};
    for (const int q : orders) {
      auto steps_at = [&](double tol) {
        IntegratorOptions options = with_tolerances(TypeParam::options(), tol, 1e-2 * tol);
        options.cvode.max_order = q;
        const LtiResult r = integrate_lti(problem, options);
        EXPECT_EQ(r.summary.status, numerics::IntegrationStatus::kSuccess) << r.summary.message;
        return static_cast<double>(r.summary.steps);
      };
      const double exponent = std::log10(steps_at(1e-8) / steps_at(1e-4)) / 4.0;
      EXPECT_NEAR(exponent, 1.0 / (q + 1), kExponentTolerance) << "order " << q;
    }
  }
}

}  // namespace
}  // namespace liftdyn
