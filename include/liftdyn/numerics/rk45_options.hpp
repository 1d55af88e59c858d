#pragma once
/// \file rk45_options.hpp
/// Options of the Dormand-Prince RK45 integrator (rk45.hpp), apart from its template bodies so that
/// interfaces that only pass options along (the lift's integrator choice, the crane's shooting) do not
/// compile the integrator.

#include <cmath>

#include "liftdyn/numerics/step_control.hpp"

namespace liftdyn::numerics {

/// Options of rk45_integrate. The defaults suit a smooth, non-stiff problem with states of order one.
/// StepControl (step_control.hpp) for RK45:
/// - rtol, atol: a step from x to x_new with the embedded error estimate e = x5 - x4 (5th- minus
///   4th-order solution) is accepted when the scaled RMS norm
///     err = sqrt( (1/N) sum_i ( e_i / (atol + rtol * max(|x_i|, |x_new_i|)) )^2 ) <= 1;
/// - max_steps counts attempted (accepted + rejected) steps;
/// - initial_step = 0 selects the first step by Hairer's starting-step algorithm (HNW I, Sec. II.4):
///   h0 = 0.01 ||x0|| / ||f0||, then h = min(100 h0, (0.01 / max(||f'||, ||f0||))^(1/5)) with ||f'||
///   the difference quotient of f over one explicit Euler step of h0;
/// - the run ends with kStepSizeUnderflow when the controller asks for a step
///   h < max(min_step, 10 * ulp(t)) (ulp(t): spacing of doubles at t).
struct Rk45Options : StepControl {
  /// Safety factor of the step-size controller, in (0, 1).
  double safety = 0.9;
  /// Bounds of the step-size ratio h_new / h per step: min_factor in (0, 1), max_factor > 1.
  double min_factor = 0.2;
  double max_factor = 10.0;
  /// Exponent beta of the PI controller, h_new = h * safety * err_n^-(0.2 - 0.75 beta) * err_(n-1)^beta
  /// (HNW I, Eq. II.4.40, Lund stabilisation), in [0, 0.2); 0 gives the elementary controller
  /// h_new = h * safety * err^-1/5.
  double beta = 0.04;

  /// StepControl::validate(), then the controller's fields: throws std::invalid_argument("safety must
  /// be in (0, 1), got 1") for the first bad field.
  void validate() const {
    StepControl::validate();
    if (!(safety > 0.0 && safety < 1.0)) fail("safety must be in (0, 1)", safety);
    if (!(min_factor > 0.0 && min_factor < 1.0)) fail("min_factor must be in (0, 1)", min_factor);
    if (!(max_factor > 1.0) || !std::isfinite(max_factor))
      fail("max_factor must be finite and > 1", max_factor);
    if (!(beta >= 0.0 && beta < 0.2)) fail("beta must be in [0, 0.2)", beta);
  }
};

}  // namespace liftdyn::numerics
