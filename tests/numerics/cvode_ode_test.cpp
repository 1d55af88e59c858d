// Tests of cvode_ode.hpp: a harmonic oscillator against its exact solution (Adams and BDF), a
// non-finite right-hand side as a status, an exception from the right-hand side rethrown, bad input.
#include "liftdyn/numerics/cvode_ode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

const OdeRhs kOscillator = [](double, const double* x, double* d) {
  d[0] = x[1];
  d[1] = -4.0 * x[0];
};

TEST(CvodeOde, HarmonicOscillatorMatchesTheExactSolution) {
  for (const bool adams : {true, false}) {
    CvodeOdeOptions options;
    options.adams = adams;
    const CvodeOdeResult r = cvode_solve(kOscillator, {1.0, 0.0}, 0.0, 10.0, options);
    ASSERT_EQ(r.summary.status, IntegrationStatus::kSuccess) << r.summary.message;
    EXPECT_NEAR(r.x[0], std::cos(20.0), adams ? 1e-8 : 1e-6);
    EXPECT_NEAR(r.x[1], -2.0 * std::sin(20.0), adams ? 1e-8 : 1e-6);
    EXPECT_EQ(r.summary.t_final, 10.0);
    EXPECT_GT(r.summary.steps, 0);
  }
}

TEST(CvodeOde, FailuresAreStatusesAndExceptionsPropagate) {
  const OdeRhs blow_up = [](double t, const double*, double* d) { d[0] = t > 1.0 ? NAN : 1.0; };
  EXPECT_EQ(cvode_solve(blow_up, {0.0}, 0.0, 2.0).summary.status, IntegrationStatus::kNonFiniteState);
  const OdeRhs throws = [](double t, const double*, double* d) {
    if (t > 0.5) throw std::runtime_error("model failed");
    d[0] = 1.0;
  };
  EXPECT_THROW(cvode_solve(throws, {0.0}, 0.0, 2.0), std::runtime_error);
  EXPECT_THROW(cvode_solve(kOscillator, {}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(cvode_solve(kOscillator, {1.0, 0.0}, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
