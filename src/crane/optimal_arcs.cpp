#include "liftdyn/crane/optimal_arcs.hpp"

#include <algorithm>
#include <cmath>

#include "liftdyn/numerics/root_finding.hpp"

namespace liftdyn::crane {

using numerics::IntegrationStatus;

namespace {

constexpr int kDegree = kArcTaylorDegree;
// Steps are at most this long in units of 1 / ||A||_inf: the Taylor series of exp(M tau) converges
// like 4^-k / k!, and no mode of the arcs turns by more than 1/4 rad within a step.
constexpr double kStepNorm = 0.25;
// Brent's tolerance on a switching time or a critical point within a step [s].
constexpr double kTimeTolerance = 4e-16;
constexpr int kBrentIterations = 100;

using Coefficients = Eigen::Matrix<double, kDegree + 1, 1>;  // q_k of sum_k q_k tau^k
using Vector7 = Eigen::Matrix<double, 7, 1>;
// [[X, dX/dlambda0], [1, 0 0 0]]: the state and its sensitivity, augmented for the affine arcs.
using Block = Eigen::Matrix<double, 7, 4>;

enum Mode : int { kFree = 0, kUpper = 1, kLower = 2 };

double polynomial(const Coefficients& q, double tau) {
  double p = q[kDegree];
  for (int k = kDegree - 1; k >= 0; --k) p = p * tau + q[k];
  return p;
}

double derivative(const Coefficients& q, double tau) {
  double p = kDegree * q[kDegree];
  for (int k = kDegree - 1; k >= 1; --k) p = p * tau + k * q[k];
  return p;
}

// exp(M tau) Y by the Taylor series of degree kDegree in Horner form (||M tau|| <= 1/4).
template <class Matrix>
Matrix taylor_step(const Eigen::Matrix<double, 7, 7>& M, double tau, const Matrix& Y) {
  Matrix R = Y;
  for (int k = kDegree; k >= 1; --k) R = Y + (tau / k) * (M * R);
  return R;
}

// int_0^span (sum_k q_k tau^k)^2 dtau, the terms of the squared polynomial up to degree kDegree (the
// rest are below the series' own truncation error: sum_{k+l=m} b_k b_l <= (2 ||M tau||)^m / m! relative).
double integral_of_square(const Coefficients& q, double span) {
  Coefficients b;
  double power = 1.0;
  for (int k = 0; k <= kDegree; ++k, power *= span) b[k] = q[k] * power;
  double sum = 0.0;
  for (int m = 0; m <= kDegree; ++m) {
    double term = 0.0;  // sum_{k + l = m} b_k b_l
    for (int k = 0; 2 * k < m; ++k) term += 2.0 * b[k] * b[m - k];
    if (m % 2 == 0) term += b[m / 2] * b[m / 2];
    sum += term / (m + 1);
  }
  return span * sum;
}

// A zero of the derivative of the polynomial q strictly inside (0, span), or -1. A step holds at most
// one (no mode turns by more than 1/4 rad in it).
double critical_point(const Coefficients& q, double span) {
  const double d0 = derivative(q, 0.0);
  const double d1 = derivative(q, span);
  if (!((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0))) return -1.0;
  const auto dq = [&](double tau) { return derivative(q, tau); };
  return numerics::brent(dq, 0.0, span, d0, d1, kTimeTolerance, kBrentIterations).root;
}

// Bound on |w(tau) - w(0)| over [0, span]: sum_{k >= 1} |q_k| span^k.
double reach(const Coefficients& q, double span) {
  double r = 0.0;
  for (int k = kDegree; k >= 1; --k) r = (r + std::abs(q[k])) * span;
  return r;
}

// The first tau in [0, span] at which e(tau) = sign w(tau) + offset turns negative (the arc ends there),
// or -1; `variation` is reach(q, span). e is monotone on both sides of its critical point.
double first_exit(const Coefficients& q, double sign, double offset, double span, double variation) {
  if (sign * q[0] + offset > variation) return -1.0;  // e stays > 0 on the step
  const auto e = [&](double tau) { return sign * polynomial(q, tau) + offset; };
  const double tc = critical_point(q, span);
  const std::array<double, 3> ends{0.0, tc < 0.0 ? span : tc, span};
  for (int i = 0; i < (tc < 0.0 ? 1 : 2); ++i) {
    const double ea = e(ends[i]);
    const double eb = e(ends[i + 1]);
    if (eb >= 0.0) continue;
    if (ea <= 0.0) return ends[i];  // already outside (a tangential entry): leave at once
    return numerics::brent(e, ends[i], ends[i + 1], ea, eb, kTimeTolerance, kBrentIterations).root;
  }
  return -1.0;
}

}  // namespace

ArcPropagator::Arc ArcPropagator::make_arc(const Matrix7& M, double h) const {
  Arc arc;
  arc.M = M;
  arc.step = taylor_step(M, h, Matrix7(Matrix7::Identity()));
  Eigen::Matrix<double, 1, 7> w = Eigen::Matrix<double, 1, 7>::Zero();
  w.head<6>() = free_row_;
  Eigen::Matrix<double, 1, 7> psi = Eigen::Matrix<double, 1, 7>::Unit(0);
  Eigen::Matrix<double, 1, 7> psi_dot = Eigen::Matrix<double, 1, 7>::Unit(1);
  for (int k = 0; k <= kDegree; ++k) {
    arc.w.row(k) = w;
    arc.psi.row(k) = psi;
    arc.psi_dot.row(k) = psi_dot;
    w = w * M / (k + 1.0);
    psi = psi * M / (k + 1.0);
    psi_dot = psi_dot * M / (k + 1.0);
  }
  return arc;
}

ArcPropagator::ArcPropagator(const Pendulum& pendulum, double T) : T_(T), free_row_(control_row(pendulum)) {
  const CostateMatrix A = state_costate_matrix(pendulum);
  CostateVector b;
  b << 0.0, -1.0 / pendulum.L, 1.0, 0.0, 0.0, 0.0;
  const CostateMatrix A0 = A - b * free_row_;
  const double norm =
      std::max(A.cwiseAbs().rowwise().sum().maxCoeff(), A0.cwiseAbs().rowwise().sum().maxCoeff());
  const double steps = std::ceil(T * norm / kStepNorm);
  steps_ =
      steps <= static_cast<double>(kMaxArcSteps) ? std::max(1L, static_cast<long>(steps)) : kMaxArcSteps + 1;
  h_ = T / static_cast<double>(steps_);
  Matrix7 M = Matrix7::Zero();
  M.topLeftCorner<6, 6>() = A;
  free_ = make_arc(M, h_);
  M.topLeftCorner<6, 6>() = A0;
  M.block<6, 1>(0, 6) = b;
  unit_ = make_arc(M, h_);
}

ArcPropagator::Arc ArcPropagator::saturated(double u_s) const {
  Arc arc = unit_;  // every affine term is proportional to the constant control
  arc.M.col(6) *= u_s;
  arc.step.block<6, 1>(0, 6) *= u_s;
  arc.w.col(6) *= u_s;
  arc.psi.col(6) *= u_s;
  arc.psi_dot.col(6) *= u_s;
  return arc;
}

namespace {

// Adds the cost (8) of a step of `span` seconds from Z = [X, 1] and its peak |u| to `out`.
template <class Arc>
void add_step(const Arc& arc, bool free, const Coefficients& w, const Vector7& Z, double span, double bound,
              ArcFlow& out) {
  double u_squared = bound * bound * span;
  double peak = bound;
  if (free) {
    u_squared = integral_of_square(w, span);
    peak = std::max(std::abs(w[0]), std::abs(polynomial(w, span)));
    const double tc = critical_point(w, span);
    if (tc >= 0.0) peak = std::max(peak, std::abs(polynomial(w, tc)));
  }
  const Coefficients psi = arc.psi * Z;
  const Coefficients psi_dot = arc.psi_dot * Z;
  out.cost += 0.5 * (integral_of_square(psi, span) + integral_of_square(psi_dot, span) + u_squared);
  out.u_peak = std::max(out.u_peak, peak);
}

}  // namespace

ArcFlow ArcPropagator::flow(const CostateVector& X0, std::optional<double> u_max,
                            bool with_cost_and_peak) const {
  ArcFlow out;
  if (steps_ > kMaxArcSteps) {
    out.status = IntegrationStatus::kMaxSteps;
    return out;
  }
  std::array<Arc, 2> bounded;
  if (u_max) bounded = {saturated(*u_max), saturated(-*u_max)};
  const std::array<const Arc*, 3> arcs{&free_, &bounded[0], &bounded[1]};
  const double bound = u_max ? *u_max : 0.0;
  Block Y = Block::Zero();
  Y.col(0) << X0, 1.0;
  Y.block<3, 3>(3, 1).setIdentity();
  const double w0 = free_row_.dot(X0);
  int mode = !u_max || std::abs(w0) <= bound ? kFree : w0 > 0.0 ? kUpper : kLower;
  double t = 0.0;
  long node = 0;
  bool at_node = true;
  while (node < steps_) {
    const double t_next = node + 1 == steps_ ? T_ : static_cast<double>(node + 1) * h_;
    const double span = std::max(0.0, t_next - t);
    const Arc& arc = *arcs[mode];
    const Coefficients w = arc.w * Y.col(0);
    if (!w.allFinite()) {
      out.status = IntegrationStatus::kNonFiniteState;
      return out;
    }
    double tau = -1.0;
    int next = kFree;
    const double variation = u_max ? reach(w, span) : 0.0;
    if (u_max && mode == kFree) {
      const double up = first_exit(w, -1.0, bound, span, variation);   // w reaches +u_max
      const double down = first_exit(w, 1.0, bound, span, variation);  // w reaches -u_max
      if (up >= 0.0 && (down < 0.0 || up <= down)) {
        tau = up;
        next = kUpper;
      } else if (down >= 0.0) {
        tau = down;
        next = kLower;
      }
    } else if (u_max) {
      tau = first_exit(w, mode == kUpper ? 1.0 : -1.0, -bound, span, variation);  // |w| falls below u_max
    }
    const bool switches = tau >= 0.0;
    const double length = switches ? tau : span;
    if (with_cost_and_peak) add_step(arc, mode == kFree, w, Y.col(0), length, bound, out);
    Y = !switches && at_node ? Block(arc.step * Y) : taylor_step(arc.M, length, Y);
    if (!switches) {
      t = t_next;
      ++node;
      at_node = true;
      continue;
    }
    if (out.switches == kMaxArcSwitches) {
      out.status = IntegrationStatus::kMaxSteps;
      return out;
    }
    t += tau;
    out.switching_times[out.switches++] = t;
    mode = next;
    at_node = false;
  }
  out.X_end = Y.col(0).head<6>();
  out.dX_dlambda0 = Y.block<6, 3>(0, 1);
  if (!Y.allFinite()) out.status = IntegrationStatus::kNonFiniteState;
  return out;
}

}  // namespace liftdyn::crane
