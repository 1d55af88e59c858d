// Contract tests of the Dormand-Prince 5(4) integrator (include/liftdyn/rk45.hpp).
#include "liftdyn/numerics/rk45.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>

#include "support/allocation_counter.hpp"

namespace liftdyn::numerics {
namespace {

using Vector2 = Eigen::Matrix<double, 2, 1>;
using Vector1 = Eigen::Matrix<double, 1, 1>;

// Damped oscillator x'' + 2 zeta w x' + w^2 x = 0 as a first-order system [x, x'].
constexpr double kOmega = 2.0;  // natural frequency [rad/s]
constexpr double kZeta = 0.1;   // damping ratio [-]

void oscillator(double, const Vector2& x, Vector2& dxdt) {
  dxdt << x(1), -2.0 * kZeta * kOmega * x(1) - kOmega * kOmega * x(0);
}

// Analytic solution for x(0) = 1, x'(0) = 0 (underdamped).
Vector2 oscillator_exact(double t) {
  const double wd = kOmega * std::sqrt(1.0 - kZeta * kZeta);
  const double sigma = kZeta * kOmega;
  const double decay = std::exp(-sigma * t);
  const double x = decay * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
  const double v = -decay * (kOmega * kOmega / wd) * std::sin(wd * t);
  return Vector2(x, v);
}

// Smooth nonlinear scalar problem x' = x cos t, x(0) = 1, with x(t) = exp(sin t).
void exp_sin(double t, const Vector1& x, Vector1& dxdt) { dxdt(0) = x(0) * std::cos(t); }

// Global error of a run with the constant step h on [0, 4] of x' = x cos t. The tolerances are so loose
// that no step is rejected, and max_step = initial_step = h pins the step.
double fixed_step_error(double h) {
  Rk45Options options;
  options.rtol = 1e6;
  options.atol = 1e6;
  options.initial_step = h;
  options.max_step = h;
  Vector1 x(1.0);
  const IntegrationSummary summary = rk45_integrate(exp_sin, 0.0, 4.0, x, options);
  EXPECT_EQ(summary.status, IntegrationStatus::kSuccess) << summary.message;
  EXPECT_EQ(summary.rejected_steps, 0);
  return std::abs(x(0) - std::exp(std::sin(4.0)));
}

TEST(Rk45, DampedOscillatorMatchesAnalyticSolutionToTolerance) {
  Rk45Options options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  Vector2 x(1.0, 0.0);
  const double t_end = 20.0;
  const IntegrationSummary summary = rk45_integrate(oscillator, 0.0, t_end, x, options);
  ASSERT_EQ(summary.status, IntegrationStatus::kSuccess) << summary.message;
  EXPECT_DOUBLE_EQ(summary.t_final, t_end);
  EXPECT_FALSE(summary.failed());
  // A global error of a few hundred local tolerances over ~13 periods: rtol * |x|max * steps-ish.
  constexpr double kGlobalTolerance = 1e-8;
  EXPECT_NEAR(x(0), oscillator_exact(t_end)(0), kGlobalTolerance);
  EXPECT_NEAR(x(1), oscillator_exact(t_end)(1), kGlobalTolerance);
  // FSAL: six new right-hand sides per attempted step, plus x0's and the two of the starting step.
  EXPECT_EQ(summary.rhs_evaluations, 6 * (summary.steps + summary.rejected_steps) + 2);
}

TEST(Rk45, DenseOutputFollowsAnalyticSolutionInsideSteps) {
  Rk45Options options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  Vector2 x(1.0, 0.0);
  double worst = 0.0;
  long samples = 0;
  const IntegrationSummary summary =
      rk45_integrate(oscillator, 0.0, 10.0, x, options, [&](const Rk45Step<2>& step) {
        for (double s : {0.25, 0.5, 0.75}) {
          const double t = step.t_begin() + s * (step.t_end() - step.t_begin());
          worst = std::max(worst, (step.interpolate(t) - oscillator_exact(t)).cwiseAbs().maxCoeff());
          ++samples;
        }
        EXPECT_EQ(step.interpolate(step.t_end()), step.x_end());
        return true;
      });
  ASSERT_EQ(summary.status, IntegrationStatus::kSuccess) << summary.message;
  EXPECT_EQ(samples, 3 * summary.steps);
  // The 4th-order interpolant is less accurate than the 5th-order steps, but of the same magnitude.
  constexpr double kDenseTolerance = 1e-8;
  EXPECT_LT(worst, kDenseTolerance);
}

TEST(Rk45, ObservedOrderWithFixedStepsIsFive) {
  // Halving h divides the global error of an order-p method by 2^p.
  const double e1 = fixed_step_error(0.1);
  const double e2 = fixed_step_error(0.05);
  const double e3 = fixed_step_error(0.025);
  const double order12 = std::log2(e1 / e2);
  const double order23 = std::log2(e2 / e3);
  // Asymptotic regime: both ratios near 5; 0.3 allows the next-order term at h = 0.1.
  constexpr double kOrderTolerance = 0.3;
  EXPECT_NEAR(order12, 5.0, kOrderTolerance) << e1 << " " << e2;
  EXPECT_NEAR(order23, 5.0, kOrderTolerance) << e2 << " " << e3;
}

// Error of the dense output at the midpoint of one first step of size h from the exact x(0).
double midpoint_dense_error(double h) {
  Rk45Options options;
  options.rtol = 1e6;
  options.atol = 1e6;
  options.initial_step = h;
  options.max_step = h;
  Vector2 x(1.0, 0.0);
  double error = 0.0;
  rk45_integrate(oscillator, 0.0, 1.0, x, options, [&](const Rk45Step<2>& step) {
    error = (step.interpolate(0.5 * h) - oscillator_exact(0.5 * h)).norm();
    return false;
  });
  return error;
}

TEST(Rk45, DenseOutputHasLocalOrderFive) {
  // A continuous extension of order 4 has a local error O(h^5): halving h divides it by about 32.
  const double order = std::log2(midpoint_dense_error(0.1) / midpoint_dense_error(0.05));
  constexpr double kOrderTolerance = 0.3;
  EXPECT_NEAR(order, 5.0, kOrderTolerance);
}

TEST(Rk45, ErrorFallsWithTolerance) {
  // Tolerance proportionality: tightening rtol and atol by 1e3 cuts the global error by at least 1e2.
  auto error_at = [](double tol) {
    Rk45Options options;
    options.rtol = tol;
    options.atol = tol;
    Vector2 x(1.0, 0.0);
    rk45_integrate(oscillator, 0.0, 10.0, x, options);
    return (x - oscillator_exact(10.0)).cwiseAbs().maxCoeff();
  };
  const double loose = error_at(1e-5);
  const double tight = error_at(1e-8);
  EXPECT_LT(tight * 100.0, loose);
  EXPECT_LT(tight, 1e-6);
}

TEST(Rk45, ElementaryControllerAlsoMeetsTolerance) {
  Rk45Options options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  options.beta = 0.0;
  Vector2 x(1.0, 0.0);
  const IntegrationSummary summary = rk45_integrate(oscillator, 0.0, 20.0, x, options);
  ASSERT_EQ(summary.status, IntegrationStatus::kSuccess) << summary.message;
  constexpr double kGlobalTolerance = 1e-8;
  EXPECT_NEAR(x(0), oscillator_exact(20.0)(0), kGlobalTolerance);
}

TEST(Rk45, NonFiniteDerivativeIsReported) {
  auto nan_after_one = [](double t, const Vector2& x, Vector2& dxdt) {
    oscillator(t, x, dxdt);
    if (t > 1.0) dxdt(0) = std::numeric_limits<double>::quiet_NaN();
  };
  Vector2 x(1.0, 0.0);
  const IntegrationSummary summary = rk45_integrate(nan_after_one, 0.0, 5.0, x, Rk45Options{});
  EXPECT_EQ(summary.status, IntegrationStatus::kNonFiniteState) << summary.message;
  EXPECT_TRUE(summary.failed());
  EXPECT_LE(summary.t_final, 1.0);
  EXPECT_TRUE(x.allFinite());  // the last accepted state is kept
  EXPECT_NE(summary.message.find("non-finite"), std::string::npos);
}

TEST(Rk45, NonFiniteInitialStateIsReported) {
  Vector2 x(std::numeric_limits<double>::infinity(), 0.0);
  const IntegrationSummary summary = rk45_integrate(oscillator, 0.0, 1.0, x, Rk45Options{});
  EXPECT_EQ(summary.status, IntegrationStatus::kNonFiniteState);
  EXPECT_EQ(summary.rhs_evaluations, 0);
}

TEST(Rk45, ObserverStopsRunEarly) {
  Vector2 x(1.0, 0.0);
  long calls = 0;
  const IntegrationSummary summary =
      rk45_integrate(oscillator, 0.0, 100.0, x, Rk45Options{}, [&](const Rk45Step<2>& step) {
        ++calls;
        return step.t_end() < 2.0;
      });
  EXPECT_EQ(summary.status, IntegrationStatus::kStopped) << summary.message;
  EXPECT_FALSE(summary.failed());
  EXPECT_GE(summary.t_final, 2.0);
  EXPECT_LT(summary.t_final, 100.0);
  EXPECT_EQ(calls, summary.steps);
  // x is the state at t_final.
  constexpr double kStateTolerance = 1e-5;  // default rtol 1e-6 over a few periods
  EXPECT_NEAR(x(0), oscillator_exact(summary.t_final)(0), kStateTolerance);
}

TEST(Rk45, MaxStepsIsReported) {
  Rk45Options options;
  options.max_steps = 10;
  Vector2 x(1.0, 0.0);
  const IntegrationSummary summary = rk45_integrate(oscillator, 0.0, 100.0, x, options);
  EXPECT_EQ(summary.status, IntegrationStatus::kMaxSteps);
  EXPECT_EQ(summary.steps + summary.rejected_steps, 10);
  EXPECT_LT(summary.t_final, 100.0);
}

TEST(Rk45, BlowUpEndsInStepSizeUnderflow) {
  // x' = x^2, x(0) = 1 has the pole x = 1 / (1 - t) at t = 1: the step shrinks with 1 - t until it
  // falls below 10 ulp(t).
  auto blow_up = [](double, const Vector1& x, Vector1& dxdt) { dxdt(0) = x(0) * x(0); };
  Vector1 x(1.0);
  const IntegrationSummary summary = rk45_integrate(blow_up, 0.0, 2.0, x, Rk45Options{});
  EXPECT_EQ(summary.status, IntegrationStatus::kStepSizeUnderflow) << summary.message;
  EXPECT_NEAR(summary.t_final, 1.0, 1e-6);
}

TEST(Rk45, MinStepIsHonoured) {
  auto blow_up = [](double, const Vector1& x, Vector1& dxdt) { dxdt(0) = x(0) * x(0); };
  Rk45Options options;
  options.min_step = 1e-3;
  Vector1 x(1.0);
  const IntegrationSummary summary = rk45_integrate(blow_up, 0.0, 2.0, x, options);
  EXPECT_EQ(summary.status, IntegrationStatus::kStepSizeUnderflow) << summary.message;
  EXPECT_LT(summary.t_final, 1.0 - 1e-4);  // stopped well before the pole
}

TEST(Rk45, StepsAllocateNothing) {
  Vector2 x(1.0, 0.0);
  long first = -1;
  long last = -1;
  rk45_integrate(oscillator, 0.0, 50.0, x, Rk45Options{}, [&](const Rk45Step<2>& step) {
    const long now = test::g_allocations.load();
    if (first < 0) first = now;
    last = now;
    return step.interpolate(step.t_begin()).allFinite();
  });
  EXPECT_GE(first, 0);
  EXPECT_EQ(first, last);
}

TEST(Rk45, EmptyIntervalIsSuccess) {
  Vector2 x(1.0, 0.0);
  const IntegrationSummary summary = rk45_integrate(oscillator, 3.0, 3.0, x, Rk45Options{});
  EXPECT_EQ(summary.status, IntegrationStatus::kSuccess);
  EXPECT_EQ(summary.steps, 0);
  EXPECT_EQ(x, Vector2(1.0, 0.0));
}

TEST(Rk45, CallerMistakesThrow) {
  Vector2 x(1.0, 0.0);
  Rk45Options bad;
  bad.rtol = -1.0;
  try {
    rk45_integrate(oscillator, 0.0, 1.0, x, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rtol must be"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rk45_integrate(oscillator, 1.0, 0.0, x, Rk45Options{}), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
