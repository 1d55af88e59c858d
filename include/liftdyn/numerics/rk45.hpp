#pragma once
/// \file rk45.hpp
/// Dormand-Prince 5(4) explicit Runge-Kutta integrator (J. R. Dormand, P. J. Prince, J. Comput. Appl.
/// Math. 6 (1980) 19-26) with adaptive step size, FSAL, the PI step-size controller and the 4th-order
/// dense output of Hairer, Norsett & Wanner, "Solving Ordinary Differential Equations I", 2nd ed.,
/// Secs. II.4-II.6 and their code DOPRI5. Header-only and generic over the fixed dimension N of the state
/// Eigen::Matrix<double, N, 1>; nothing is allocated on the heap per step.
///
/// Usage:
/// \code
///   Eigen::Vector2d x(1.0, 0.0);
///   auto rhs = [](double, const Eigen::Vector2d& x, Eigen::Vector2d& dxdt) { dxdt << x(1), -x(0); };
///   IntegrationSummary s = rk45_integrate(rhs, 0.0, 10.0, x, Rk45Options{});
/// \endcode

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/numerics/rk45_options.hpp"

namespace liftdyn::numerics {

/// One accepted step from t_begin() to t_end(), as handed to the observer of rk45_integrate. It refers
/// to the integrator's stage vectors and is valid only during the observer call.
template <int N>
class Rk45Step {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  /// Built by rk45_integrate: k1..k7 are the stage derivatives (k7 = f(t_end, x_end), FSAL).
  Rk45Step(double t_begin, double t_end, const Vector& x_begin, const Vector& x_end, const Vector& k1,
           const Vector& k3, const Vector& k4, const Vector& k5, const Vector& k6, const Vector& k7)
      : t_begin_(t_begin),
        t_end_(t_end),
        x_begin_(x_begin),
        x_end_(x_end),
        k1_(k1),
        k3_(k3),
        k4_(k4),
        k5_(k5),
        k6_(k6),
        k7_(k7) {}

  double t_begin() const { return t_begin_; }
  double t_end() const { return t_end_; }
  const Vector& x_begin() const { return x_begin_; }
  const Vector& x_end() const { return x_end_; }
  /// f(t_end, x_end) [state units / time unit].
  const Vector& dxdt_end() const { return k7_; }

  /// The state at t in [t_begin, t_end] from the continuous extension of order 4 (HNW I, Sec. II.6,
  /// DOPRI5's CONTD5); exact at both ends of the step. Costs a few vector operations per call.
  Vector interpolate(double t) const {
    constexpr double d1 = -12715105075.0 / 11282082432.0;
    constexpr double d3 = 87487479700.0 / 32700410799.0;
    constexpr double d4 = -10690763975.0 / 1880347072.0;
    constexpr double d5 = 701980252875.0 / 199316789632.0;
    constexpr double d6 = -1453857185.0 / 822651844.0;
    constexpr double d7 = 69997945.0 / 29380423.0;
    const double h = t_end_ - t_begin_;
    const double s = (t - t_begin_) / h;
    const double s1 = 1.0 - s;
    const Vector ydiff = x_end_ - x_begin_;
    const Vector bspl = h * k1_ - ydiff;
    const Vector r4 = ydiff - h * k7_ - bspl;
    const Vector r5 = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    return x_begin_ + s * (ydiff + s1 * (bspl + s * (r4 + s1 * r5)));
  }

 private:
  double t_begin_;
  double t_end_;
  const Vector& x_begin_;
  const Vector& x_end_;
  const Vector& k1_;
  const Vector& k3_;
  const Vector& k4_;
  const Vector& k5_;
  const Vector& k6_;
  const Vector& k7_;
};

/// Integrates x' = f(t, x) from t0 to t_end >= t0 with the Dormand-Prince 5(4) pair.
///
/// \param rhs      callable `void(double t, const Vector& x, Vector& dxdt)` writing f(t, x) into dxdt.
/// \param t0       initial time [time units].
/// \param t_end    final time [time units], >= t0 (forward integration only).
/// \param x        in: the initial state x(t0); out: the state at summary.t_final (the last accepted state).
/// \param options  tolerances and limits, see Rk45Options (validated; invalid options throw).
/// \param observer callable `bool(const Rk45Step<N>& step)` called after every accepted step; it may
///                 sample the step's dense output and returns false to stop the run (kStopped).
/// \param rounding callable `void(const Vector& x_abs, Vector& r)` writing r_i >= 0, a bound on the
///                 rounding error of the computed f_i(t, x) for every state with |x_j| <= x_abs_j
///                 [state units / time unit] (for f = A x: r = gamma_N |A| x_abs, gamma_N = N u / (1 - N u)).
///                 The error estimate e_i = h sum_j e_j k_j,i then carries up to h E r_i of pure
///                 rounding (E = sum_j |e_j| = 0.16), which no step size removes faster than the
///                 truncation error it is meant to measure: a component that is zero in exact arithmetic
///                 while others grow (a symmetric degree of freedom of a diverging response) would force
///                 ever smaller steps. The weight of component i is therefore
///                   atol + rtol * max(|x_i|, |x_new_i|) + h E r_i(max(|x|, |x_new|)),
///                 so the controller asks only for what double arithmetic can resolve. The overloads
///                 without it use r = 0 (the plain weights of Rk45Options::rtol).
/// \return the summary; integration failures are statuses (kStepSizeUnderflow, kMaxSteps,
///         kNonFiniteState, the latter also for a non-finite x(t0) or f(t0, x0)), never exceptions.
///         Exceptions thrown by rhs, observer or rounding propagate unchanged.
template <int N, class Rhs, class Observer, class RoundingBound>
IntegrationSummary rk45_integrate(Rhs&& rhs, double t0, double t_end, Eigen::Matrix<double, N, 1>& x,
                                  const Rk45Options& options, Observer&& observer, RoundingBound&& rounding) {
  static_assert(N > 0, "rk45_integrate: the state dimension must be fixed and positive");
  using Vector = Eigen::Matrix<double, N, 1>;
  options.validate();
  if (!std::isfinite(t0) || !std::isfinite(t_end) || !(t_end >= t0)) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "rk45_integrate: need finite t0 <= t_end, got t0 = %g, t_end = %g",
                  t0, t_end);
    throw std::invalid_argument(buffer);
  }

  // Dormand-Prince 5(4) coefficients (HNW I, Table II.5.2); e_i = b_i - b*_i of the error estimate.
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  constexpr double e_sum =
      71.0 / 57600 + 71.0 / 16695 + 71.0 / 1920 + 17253.0 / 339200 + 22.0 / 525 + 1.0 / 40;

  // sqrt(sum_i q_i^2 / N), scaled by max |q_i| so that no square overflows.
  auto rms_without_overflow = [](const Vector& q) {
    const double largest = q.cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return largest;
    return largest * (q / largest).norm() / std::sqrt(static_cast<double>(N));
  };
  IntegrationSummary summary;
  char buffer[200];
  auto finish = [&](IntegrationStatus status, double t) {
    summary.status = status;
    summary.t_final = t;
    return summary;
  };
  // Scaled RMS norm of v with the weights atol + rtol * max(|x_i|, |y_i|).
  auto scaled_norm = [&](const Vector& v, const Vector& xa, const Vector& xb) {
    const Vector scale =
        (options.atol + options.rtol * xa.cwiseAbs().cwiseMax(xb.cwiseAbs()).array()).matrix();
    return rms_without_overflow(v.cwiseQuotient(scale));
  };

  double t = t0;
  Vector k1, k2, k3, k4, k5, k6, k7, x_stage, x_new;
  if (t_end == t0) {
    summary.message = "nothing to do: t_end = t0";
    return finish(IntegrationStatus::kSuccess, t);
  }
  if (!x.allFinite()) {
    std::snprintf(buffer, sizeof buffer, "non-finite initial state at t = %.9g", t);
    summary.message = buffer;
    return finish(IntegrationStatus::kNonFiniteState, t);
  }
  rhs(t, static_cast<const Vector&>(x), k1);
  ++summary.rhs_evaluations;
  if (!k1.allFinite()) {
    std::snprintf(buffer, sizeof buffer, "non-finite derivative f(t0, x0) at t = %.9g", t);
    summary.message = buffer;
    return finish(IntegrationStatus::kNonFiniteState, t);
  }

  double h = options.initial_step;
  if (h == 0.0) {
    const double d0 = scaled_norm(x, x, x);
    const double d1 = scaled_norm(k1, x, x);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min({h0, options.max_step, t_end - t0});
    x_stage = x + h0 * k1;
    rhs(t + h0, static_cast<const Vector&>(x_stage), k2);
    ++summary.rhs_evaluations;
    const double d2 = scaled_norm(k2 - k1, x, x) / h0;
    const double d12 = std::max(d2, d1);
    const double h1 = d12 <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d12, 1.0 / 5.0);
    h = std::min({100.0 * h0, h1, options.max_step});
    if (!(h > 0.0)) h = h0;  // a non-finite difference quotient: the first step reports it
  }
  h = std::min(h, options.max_step);

  // Error norm of a step of length h from x to x_new: the weights above plus the rounding floor.
  Vector abs_max, f_rounding;
  auto error_norm = [&](const Vector& e, double step) {
    abs_max = x.cwiseAbs().cwiseMax(x_new.cwiseAbs());
    rounding(static_cast<const Vector&>(abs_max), f_rounding);
    const Vector scale =
        (options.atol + options.rtol * abs_max.array() + step * e_sum * f_rounding.array()).matrix();
    return rms_without_overflow(e.cwiseQuotient(scale));
  };

  const double exponent = 0.2 - 0.75 * options.beta;
  double err_old = 1e-4;
  bool rejected_last = false;
  long attempts = 0;
  while (t < t_end) {
    if (attempts >= options.max_steps) {
      std::snprintf(buffer, sizeof buffer, "maximum number of steps (%ld) reached at t = %.9g",
                    options.max_steps, t);
      summary.message = buffer;
      return finish(IntegrationStatus::kMaxSteps, t);
    }
    const double h_min =
        std::max(options.min_step, 10.0 * (std::nextafter(t, std::numeric_limits<double>::infinity()) - t));
    if (h < h_min) {
      std::snprintf(buffer, sizeof buffer,
                    "step size underflow at t = %.17g: h = %.3g below the minimum %.3g", t, h, h_min);
      summary.message = buffer;
      return finish(IntegrationStatus::kStepSizeUnderflow, t);
    }
    // The last step lands exactly on t_end; it may stretch the proposed step by up to 1 %.
    const bool last = t + h >= t_end || (t + 1.01 * h >= t_end && t_end - t <= options.max_step);
    if (last) h = t_end - t;
    ++attempts;

    x_stage = x + h * (a21 * k1);
    rhs(t + c2 * h, static_cast<const Vector&>(x_stage), k2);
    x_stage = x + h * (a31 * k1 + a32 * k2);
    rhs(t + c3 * h, static_cast<const Vector&>(x_stage), k3);
    x_stage = x + h * (a41 * k1 + a42 * k2 + a43 * k3);
    rhs(t + c4 * h, static_cast<const Vector&>(x_stage), k4);
    x_stage = x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    rhs(t + c5 * h, static_cast<const Vector&>(x_stage), k5);
    x_stage = x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    const double t_new = last ? t_end : t + h;
    rhs(t_new, static_cast<const Vector&>(x_stage), k6);
    x_new = x + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    rhs(t_new, static_cast<const Vector&>(x_new), k7);
    summary.rhs_evaluations += 6;

    x_stage = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);  // error estimate
    const double err = error_norm(x_stage, h);
    if (!std::isfinite(err) || !x_new.allFinite() || !k2.allFinite()) {
      std::snprintf(buffer, sizeof buffer,
                    "non-finite state or derivative in the step from t = %.9g (h = %.3g)", t, h);
      summary.message = buffer;
      return finish(IntegrationStatus::kNonFiniteState, t);
    }

    const double err_pow = std::pow(err, exponent);
    if (err <= 1.0) {
      ++summary.steps;
      const double ratio = std::clamp(options.safety / (err_pow * std::pow(err_old, -options.beta)),
                                      options.min_factor, options.max_factor);
      err_old = std::max(err, 1e-4);
      const bool go_on = observer(Rk45Step<N>(t, t_new, x, x_new, k1, k3, k4, k5, k6, k7));
      x = x_new;
      k1 = k7;
      t = t_new;
      if (!go_on) {
        std::snprintf(buffer, sizeof buffer, "stopped by the observer at t = %.9g after %ld steps", t,
                      summary.steps);
        summary.message = buffer;
        return finish(IntegrationStatus::kStopped, t);
      }
      double h_next = std::min(h * ratio, options.max_step);
      if (rejected_last) h_next = std::min(h_next, h);
      rejected_last = false;
      h = h_next;
    } else {
      ++summary.rejected_steps;
      h *= std::max(options.min_factor, options.safety / err_pow);
      rejected_last = true;
    }
  }
  std::snprintf(buffer, sizeof buffer, "reached t = %.9g in %ld steps (%ld rejected, %ld rhs evaluations)", t,
                summary.steps, summary.rejected_steps, summary.rhs_evaluations);
  summary.message = buffer;
  return finish(IntegrationStatus::kSuccess, t);
}

/// rk45_integrate without a rounding bound (r = 0).
template <int N, class Rhs, class Observer>
IntegrationSummary rk45_integrate(Rhs&& rhs, double t0, double t_end, Eigen::Matrix<double, N, 1>& x,
                                  const Rk45Options& options, Observer&& observer) {
  return rk45_integrate(
      std::forward<Rhs>(rhs), t0, t_end, x, options, std::forward<Observer>(observer),
      [](const Eigen::Matrix<double, N, 1>&, Eigen::Matrix<double, N, 1>& r) { r.setZero(); });
}

/// rk45_integrate without an observer: integrates from t0 to t_end and returns the summary.
template <int N, class Rhs>
IntegrationSummary rk45_integrate(Rhs&& rhs, double t0, double t_end, Eigen::Matrix<double, N, 1>& x,
                                  const Rk45Options& options) {
  return rk45_integrate(std::forward<Rhs>(rhs), t0, t_end, x, options,
                        [](const Rk45Step<N>&) { return true; });
}

}  // namespace liftdyn::numerics
