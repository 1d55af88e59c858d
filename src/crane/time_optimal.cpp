#include "liftdyn/crane/time_optimal.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/root_finding.hpp"

namespace liftdyn::crane {

using numerics::brent;

namespace {

/// Smallest |f'(tau_z)| a zero of the integrand of Dk enters the Hessian with: a zero where f touches
/// 0 tangentially (slope 0) would divide by 0; a huge but finite term lets the regularised Newton step
/// below fall back instead of producing inf or NaN.
constexpr double kMinZeroSlope = 1e-300;
/// |m| = 2 |sin(theta / 2)| at or below which the steepest-descent direction m of the dual start is
/// taken as absent (theta a whole number of periods up to the rounding of sin and cos): start at q = 0.
constexpr double kNoDirectionNorm = 1e-14;
/// Newton on the dual stops when |grad Dk| <= kDualGradientTolerance (1 + theta): Dk and its gradient
/// are sums of O(1 + theta) terms each rounded to ~1e-16, so this is ~1e4 roundings of the value.
constexpr double kDualGradientTolerance = 1e-12;
/// Regularisation mu = kHessianRegularisation (1 + |H|) added to the Hessian's diagonal, relative to
/// its norm: invisible for a well-conditioned H, a gradient-descent fallback for a singular one.
constexpr double kHessianRegularisation = 1e-12;
/// When no step halving descends any more, a gradient within this factor of the tolerance counts as
/// converged (the rounding of Dk ends the descent there); a larger one is reported as kMaxIterations.
constexpr double kStalledGradientFactor = 1e3;
/// Most step halvings of the line search (0.5^60 ~ 1e-18: below the rounding of q).
constexpr int kMaxHalvings = 60;
/// Relative slack of the whole number of periods n >= V / (u_max T_n) that brackets the shortest
/// feasible time: a quotient equal to a whole number n, or below it by less than this, gives n + 1, so
/// that D(n T_n) = n T_n stays >= the target despite the rounding of D.
constexpr double kPeriodCountSlack = 1e-12;
/// The lower end of that bracket is halved down to this fraction of the upper end (about 30 halvings).
constexpr double kSmallestLowerFraction = 1e-9;
/// Relative tolerance of Brent's method on the shortest feasible time T [s] and its iteration limit.
constexpr double kFeasibleTimeTolerance = 1e-12;
constexpr int kMaxBrentIterations = 200;
/// |sin(c)| at or below which c = k V / (2 u_max) is a multiple of pi up to rounding: constant u over
/// whole periods (N = 0 pulses) is then time-optimal.
constexpr double kWholePeriodsSine = 1e-14;
/// Relative tolerance of Brent's method on the pulse half-width y in (0, pi) [rad] (a few ulps of pi).
constexpr double kPulseRootTolerance = 1e-15;
/// Relative slack of the condition that N - 1 periods and one pulse of width w fit in T.
constexpr double kPulseFitSlack = 1e-12;

// Value, gradient and Hessian of Dk(q) = int_0^theta |1 - q1 cos(tau) - q2 sin(tau)| dtau (tau = k t),
// exact: the integrand changes sign at the zeros of R cos(tau - phi) = 1, and between them the
// antiderivative is tau - q1 sin(tau) + q2 cos(tau). The Hessian is the sum over the interior zeros of
// 2 h h^T / |f'(tau_z)|, h = (cos, sin) (the derivative of sign(f)).
struct DualEvaluation {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

DualEvaluation evaluate_dual(const Eigen::Vector2d& q, double theta) {
  DualEvaluation e;
  const double R = q.norm();
  double zeros[4096];
  int count = 0;
  if (R > 1.0) {
    const double phi = std::atan2(q[1], q[0]);
    const double alpha = std::acos(1.0 / R);
    const double two_pi = 2.0 * kPi;
    const long m_lo = static_cast<long>(std::floor((-phi - alpha) / two_pi)) - 1;
    const long m_hi = static_cast<long>(std::ceil((theta - phi + alpha) / two_pi)) + 1;
    for (long m = m_lo; m <= m_hi && count < 4094; ++m)
      for (const double z : {phi - alpha + two_pi * m, phi + alpha + two_pi * m})
        if (z > 0.0 && z < theta) zeros[count++] = z;
    std::sort(zeros, zeros + count);
  }
  const auto F = [&](double t) { return t - q[0] * std::sin(t) + q[1] * std::cos(t); };
  double a = 0.0;
  for (int i = 0; i <= count; ++i) {
    const double b = i < count ? zeros[i] : theta;
    const double mid = 0.5 * (a + b);
    const double s = (1.0 - q[0] * std::cos(mid) - q[1] * std::sin(mid)) >= 0.0 ? 1.0 : -1.0;
    e.value += s * (F(b) - F(a));
    e.gradient -= s * Eigen::Vector2d(std::sin(b) - std::sin(a), std::cos(a) - std::cos(b));
    a = b;
  }
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d h(std::cos(zeros[i]), std::sin(zeros[i]));
    const double slope = std::abs(q[0] * std::sin(zeros[i]) - q[1] * std::cos(zeros[i]));
    e.hessian += 2.0 * h * h.transpose() / std::max(slope, kMinZeroSlope);
  }
  return e;
}

}  // namespace

PeakBound minimum_peak_acceleration(const Pendulum& pendulum, double V, double T) {
  pendulum.validate();
  detail::require_non_negative("V", V);
  detail::require_positive("T", T);
  const double k = pendulum.omega();
  const double theta = k * T;
  if (!(theta < kMaxDualPhase))
    throw std::invalid_argument(fmt::format("T must be below {} / k = {} s for L = {} m, got {}",
                                            kMaxDualPhase, kMaxDualPhase / k, pendulum.L, T));
  // Inside the unit disc the integrand is positive and Dk = theta - q . m: start on the circle R = 1.5
  // in the direction m of steepest descent there.
  const Eigen::Vector2d m(std::sin(theta), 1.0 - std::cos(theta));
  Eigen::Vector2d q =
      m.norm() > kNoDirectionNorm ? Eigen::Vector2d(1.5 * m / m.norm()) : Eigen::Vector2d::Zero();
  PeakBound bound;
  DualEvaluation e = evaluate_dual(q, theta);
  const double tolerance = kDualGradientTolerance * (1.0 + theta);
  constexpr int kMaxIterations = 100;
  bound.status = DualStatus::kMaxIterations;
  for (; bound.iterations < kMaxIterations; ++bound.iterations) {
    if (e.gradient.norm() <= tolerance) {
      bound.status = DualStatus::kConverged;
      break;
    }
    // Newton step, regularised so that a (nearly) singular Hessian falls back towards gradient descent.
    const double mu = kHessianRegularisation * (1.0 + e.hessian.norm());
    Eigen::Vector2d step = -(e.hessian + mu * Eigen::Matrix2d::Identity()).partialPivLu().solve(e.gradient);
    if (!step.allFinite() || step.dot(e.gradient) >= 0.0) step = -e.gradient;
    bool descended = false;
    for (int halving = 0; halving < kMaxHalvings && !descended; ++halving, step *= 0.5) {
      const DualEvaluation trial = evaluate_dual(q + step, theta);
      if (trial.value <= e.value) {
        q += step;
        descended = trial.value < e.value || trial.gradient.norm() < e.gradient.norm();
        e = trial;
      }
    }
    if (!descended) {
      bound.status = e.gradient.norm() <= kStalledGradientFactor * tolerance ? DualStatus::kConverged
                                                                             : DualStatus::kMaxIterations;
      break;
    }
  }
  bound.D = e.value / k;
  bound.u_min = V / bound.D;
  return bound;
}

double shortest_feasible_time(const Pendulum& pendulum, double V, double u_max) {
  pendulum.validate();
  detail::require_non_negative("V", V);
  detail::require_positive("u_max", u_max);
  if (V == 0.0) return 0.0;
  const double target = V / u_max;  // D(T) needed [s]
  // D(n T_n) = n T_n, so a whole number of periods at least V / u_max long is feasible.
  const double Tn = pendulum.period();
  const double upper = std::ceil(target / Tn * (1.0 + kPeriodCountSlack)) * Tn;
  if (!(upper * pendulum.omega() < kMaxDualPhase)) return std::numeric_limits<double>::quiet_NaN();
  const auto g = [&](double T) { return minimum_peak_acceleration(pendulum, V, T).D - target; };
  double lower = upper;
  double g_lower = 0.0;
  do {
    lower *= 0.5;
    g_lower = g(lower);
  } while (g_lower >= 0.0 && lower > kSmallestLowerFraction * upper);
  if (g_lower >= 0.0) {
    throw std::invalid_argument(fmt::format(
        "V = {} m/s with u_max = {} m/s^2 is done in less than {:.3g} s, under {:g} of the natural period "
        "{:.6g} s (L = {} m): too short a manoeuvre to resolve",
        V, u_max, lower, kSmallestLowerFraction, Tn, pendulum.L));
  }
  return brent(g, lower, upper, g_lower, g(upper), kFeasibleTimeTolerance, kMaxBrentIterations).root;
}

TimeOptimal time_optimal(const Pendulum& pendulum, Task task, double V, double u_max) {
  pendulum.validate();
  const VelocityChange bc = velocity_change(task, V);
  detail::require_positive("u_max", u_max);
  TimeOptimal best;
  best.status = TimeOptimalStatus::kFound;
  if (V == 0.0) return best;
  const double k = pendulum.omega();
  const double Tn = pendulum.period();
  const double c = k * V / (2.0 * u_max);
  best.T_min = std::numeric_limits<double>::infinity();
  if (std::abs(std::sin(c)) <= kWholePeriodsSine)
    best.T_min = V / u_max;  // N = 0: whole periods of constant u
  const double periods = V / (u_max * Tn);
  if (!(periods <= 100000.0) || !std::isfinite(c))
    throw std::invalid_argument(
        fmt::format("V / u_max = {} s spans more than 100000 natural periods of {} s", V / u_max, Tn));
  const int n_max = static_cast<int>(std::ceil(periods)) + 2;
  constexpr int kScan = 256;  // samples of y in (0, pi) per N to bracket the first root
  for (int N = 1; N <= n_max; ++N) {
    const double sign = N % 2 == 1 ? 1.0 : -1.0;
    const auto h = [&](double y) { return std::sin(c + 2.0 * N * y) - sign * 2.0 * N * std::sin(y); };
    double y0 = 0.0;
    double h0 = h(y0);
    for (int i = 1; i <= kScan; ++i) {
      const double y1 = kPi * i / kScan;
      const double h1 = h(y1);
      if (h0 != 0.0 && (h0 > 0.0) != (h1 > 0.0)) {
        const double y =
            h1 == 0.0 ? y1 : brent(h, y0, y1, h0, h1, kPulseRootTolerance, kMaxBrentIterations).root;
        const double T = (2.0 * c + 4.0 * N * y) / k;
        const double w = 2.0 * y / k;
        if ((N - 1) * Tn + w <= T * (1.0 + kPulseFitSlack) && T < best.T_min) {
          best.T_min = T;
          best.pulses = N;
          best.pulse_width = w;
        }
        break;  // the first root of this N; larger roots give longer T
      }
      y0 = y1;
      h0 = h1;
    }
  }
  if (!std::isfinite(best.T_min)) {
    best.status = TimeOptimalStatus::kNotFound;
    best.message =
        fmt::format("no pulse count N = 1..{} gives a bang-bang command that ends without sway", n_max);
    return best;
  }
  // The command: u = base except on the pulses, centred at T/2 + (j - (N - 1)/2) T_n.
  const double base = bc.v_end > bc.v_start ? u_max : -u_max;
  double t = 0.0;
  for (int j = 0; j < best.pulses; ++j) {
    const double centre = 0.5 * best.T_min + (j - 0.5 * (best.pulses - 1)) * Tn;
    const double on = std::max(0.0, centre - 0.5 * best.pulse_width);
    const double off = std::min(best.T_min, centre + 0.5 * best.pulse_width);
    if (on > t) best.stages.push_back({on - t, base});
    best.stages.push_back({off - on, -base});
    best.switching.push_back(on);
    best.switching.push_back(off);
    t = off;
  }
  if (best.T_min > t) best.stages.push_back({best.T_min - t, base});
  return best;
}

}  // namespace liftdyn::crane

namespace liftdyn {

template <>
const FieldTable<crane::TimeOptimal>& field_table<crane::TimeOptimal>() {
  using R = const crane::TimeOptimal&;
  static const FieldTable<crane::TimeOptimal> table = {
      {"T_min", "s", [](R r) { return field_number(r.T_min); }},
      {"pulses", "", [](R r) -> FieldValue { return std::int64_t{r.pulses}; }},
      {"pulse_width", "s", [](R r) { return field_number(r.pulse_width); }},
  };
  return table;
}

}  // namespace liftdyn
