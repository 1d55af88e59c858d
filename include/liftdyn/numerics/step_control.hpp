#pragma once
/// \file step_control.hpp
/// The tolerances and step limits every adaptive integrator takes (Rk45Options, the lift's
/// CvodeOptions), written and checked once, so "no limit" and each range mean the same for all.

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace liftdyn::numerics {

/// Tolerances and step limits of an adaptive integrator. Each integrator's options say how its error
/// norm weighs rtol and atol.
struct StepControl {
  /// Relative tolerance rtol [-], finite and >= 0.
  double rtol = 1e-6;
  /// Absolute tolerance atol [state units], finite and > 0: the error floor of components near zero.
  double atol = 1e-9;
  /// Maximum number of steps of the whole run (each integrator's own count: RK45 attempted steps,
  /// CVODE internal steps), > 0; reaching it ends the run with kMaxSteps.
  long max_steps = 1'000'000;
  /// First trial step [time units], finite and >= 0; 0 lets the integrator choose it.
  double initial_step = 0.0;
  /// Smallest step [time units], finite and >= 0.
  double min_step = 0.0;
  /// Largest step [time units], > 0; infinity (the default) means no limit.
  double max_step = std::numeric_limits<double>::infinity();

  /// Throws std::invalid_argument("rtol must be finite and >= 0, got -1") for the first bad field.
  void validate() const {
    if (!(rtol >= 0.0) || !std::isfinite(rtol)) fail("rtol must be finite and >= 0", rtol);
    if (!(atol > 0.0) || !std::isfinite(atol)) fail("atol must be finite and > 0", atol);
    if (!(max_steps > 0)) fail("max_steps must be > 0", static_cast<double>(max_steps));
    if (!(initial_step >= 0.0) || !std::isfinite(initial_step))
      fail("initial_step must be finite and >= 0", initial_step);
    if (!(min_step >= 0.0) || !std::isfinite(min_step)) fail("min_step must be finite and >= 0", min_step);
    if (!(max_step > 0.0)) fail("max_step must be > 0 (infinity: no limit)", max_step);
  }

 protected:
  /// Throws std::invalid_argument("<what>, got <value>").
  [[noreturn]] static void fail(const char* what, double value) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "%s, got %g", what, value);
    throw std::invalid_argument(buffer);
  }
};

}  // namespace liftdyn::numerics
