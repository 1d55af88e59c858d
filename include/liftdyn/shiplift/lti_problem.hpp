#pragma once
/// \file lti_problem.hpp
/// The initial-value problem X' = A X, X(0) = x0 of the linear time-invariant lift model (paper 1,
/// Eq. 14, state order of Eq. 15) as every liftdyn integrator receives it: output grid, early-stop
/// threshold and the observer of the sampled response.

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// X' = A X on [0, t_end] from X(0) = x0.
struct LtiProblem {
  StateMatrix A = StateMatrix::Zero();   ///< State matrix [1/s], Eq. (14).
  StateVector x0 = StateVector::Zero();  ///< Initial state, Eq. (15) order [rad, m, rad/s, m/s].
  double t_end = 0.0;                    ///< End time [s], finite and >= 0.
  /// Output grid step dt [s], >= 0: the observer sees x at t_k = k dt for k = 0, 1, ... while
  /// t_k <= t_end (a grid point within 1e-9 dt of t_end counts as t_end). 0: no grid output.
  double output_step = 0.0;
  /// Diagonal weights w [units^-2], >= 0, of the stop norm ||x||_w = sqrt(sum_j w_j x_j^2).
  StateVector stop_weights = StateVector::Ones();
  /// The run ends with numerics::IntegrationStatus::kStopped at the first time ||x(t)||_w >= stop_threshold
  /// (> 0; infinity: never). CVODE locates that time by root finding; RK45 tests it at the end of
  /// every accepted step and the exact propagator at the end of every step of length h.
  double stop_threshold = std::numeric_limits<double>::infinity();

  /// Throws std::invalid_argument("<caller>: t_end must be finite and >= 0, got -1") for the first bad
  /// field; `caller` names the function that received the problem.
  void validate(const char* caller) const;
  /// gamma_n |A| with gamma_n = n u / (1 - n u), n = 14, u = 2^-53: the rounding of the computed product
  /// A x is at most rounding_bound() |x| componentwise (Higham, Accuracy and Stability of Numerical
  /// Algorithms, 2nd ed., Eq. 3.11) [1/s]. The integrators keep their error weights above it.
  StateMatrix rounding_bound() const {
    constexpr double u = 0.5 * std::numeric_limits<double>::epsilon();
    return (kNumStates * u / (1.0 - kNumStates * u)) * A.cwiseAbs();
  }
  /// ||x||_w with the stop weights, computed without overflow or underflow (scaled by the largest
  /// sqrt(w_j) |x_j|): infinite only when the norm itself exceeds the range of double.
  double stop_norm(const StateVector& x) const {
    const StateVector scaled = (stop_weights.cwiseSqrt().array() * x.array()).matrix();
    const double largest = scaled.cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return largest;
    return largest * (scaled / largest).norm();
  }
  /// True when the run must stop at x: a finite stop_threshold and ||x||_w >= stop_threshold (an
  /// infinite threshold never stops a run, not even a state whose norm overflows).
  bool stop_reached(const StateVector& x) const {
    return std::isfinite(stop_threshold) && stop_norm(x) >= stop_threshold;
  }
  /// Makes the run stop once ||x||_w has grown by `growth_factor` (> 1) over ||x0||_w: sets
  /// stop_weights = weights and stop_threshold = growth_factor ||x0||_w, and returns ||x0||_w.
  /// Throws std::invalid_argument naming `watched` (what the weights measure) when ||x0||_w is not
  /// finite and > 0: growth from a zero start is undefined.
  double stop_on_growth(const StateVector& weights, double growth_factor, const char* watched);
};

/// Called with (t [s], x(t)) at every output grid point; returns false to stop the run (kStopped).
using LtiObserver = std::function<bool(double t, const StateVector& x)>;

/// Outcome of one integration of an LtiProblem.
struct LtiResult {
  numerics::IntegrationSummary summary;       ///< Status, counters, t_final, message.
  StateVector x_final = StateVector::Zero();  ///< State at summary.t_final.

  /// Ends a run: sets the summary's status, t_final [s] and message, and returns the result.
  const LtiResult& finish(numerics::IntegrationStatus status, double t, std::string message) {
    summary.status = status;
    summary.t_final = t;
    summary.message = std::move(message);
    return *this;
  }
};

}  // namespace liftdyn
