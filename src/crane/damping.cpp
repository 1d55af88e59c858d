#include "liftdyn/crane/damping.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crane/count_slack.hpp"
#include "internal/argument_checks.hpp"

namespace liftdyn::crane {

double total_duration(const PiecewiseControl& control) {
  double T = 0.0;
  for (const ControlStage& stage : control) T += stage.duration;
  return T;
}

double peak_acceleration(const PiecewiseControl& control) {
  double peak = 0.0;
  for (const ControlStage& stage : control) peak = std::max(peak, std::abs(stage.u));
  return peak;
}

SwayState terminal_state(const Pendulum& pendulum, const PiecewiseControl& control, const SwayState& x0) {
  SwayState x = x0;
  for (const ControlStage& stage : control)
    x = propagate_constant_acceleration(pendulum, x, stage.u, stage.duration);
  return x;
}

double control_cost(const Pendulum& pendulum, const PiecewiseControl& control, const SwayState& x0) {
  SwayState x = x0;
  double cost = 0.0;
  for (const ControlStage& stage : control) {
    cost += constant_acceleration_cost(pendulum, x, stage.u, stage.duration);
    x = propagate_constant_acceleration(pendulum, x, stage.u, stage.duration);
  }
  return cost;
}

PiecewiseControl shape_ramp(const std::vector<ShaperImpulse>& impulses, double dv, double t_ramp) {
  detail::require_positive("t_ramp", t_ramp);
  // Breakpoints: every impulse starts a ramp at t_i and ends it at t_i + t_ramp.
  std::vector<double> breaks;
  for (const ShaperImpulse& impulse : impulses) {
    breaks.push_back(impulse.time);
    breaks.push_back(impulse.time + t_ramp);
  }
  std::sort(breaks.begin(), breaks.end());
  const double u_ramp = dv / t_ramp;
  PiecewiseControl control;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double duration = breaks[i + 1] - breaks[i];
    if (duration <= 0.0) continue;  // coincident breakpoints
    const double mid = 0.5 * (breaks[i] + breaks[i + 1]);
    double u = 0.0;
    for (const ShaperImpulse& impulse : impulses)
      if (impulse.time <= mid && mid < impulse.time + t_ramp) u += impulse.amplitude * u_ramp;
    control.push_back({duration, u});
  }
  return control;
}

std::vector<ShaperImpulse> shaper_impulses(Shaper shaper, const Pendulum& pendulum) {
  pendulum.validate();
  const double half = 0.5 * pendulum.period();
  switch (shaper) {
    case Shaper::kZv:
      return {{0.5, 0.0}, {0.5, half}};
    case Shaper::kZvd:
      return {{0.25, 0.0}, {0.5, half}, {0.25, 2.0 * half}};
    case Shaper::kEi: {
      const double v = kEiVibrationTolerance;
      return {{0.25 * (1.0 + v), 0.0}, {0.5 * (1.0 - v), half}, {0.25 * (1.0 + v), 2.0 * half}};
    }
  }
  throw std::invalid_argument("unknown shaper");
}

namespace {

void check_limit(const std::optional<double>& u_max) {
  if (u_max) detail::require_positive("u_max", *u_max);
}

}  // namespace

PiecewiseControl adaptive_damping(const Pendulum& pendulum, double dv, std::optional<double> u_max) {
  pendulum.validate();
  check_limit(u_max);
  const double Tn = pendulum.period();
  double periods = 1.0;
  if (u_max) periods = std::max(1.0, std::ceil(std::abs(dv) / (Tn * *u_max) * (1.0 - detail::kCountSlack)));
  return shape_ramp({{1.0, 0.0}}, dv, periods * Tn);
}

PiecewiseControl digital_damping(const Pendulum& pendulum, double dv, std::optional<double> u_max) {
  pendulum.validate();
  check_limit(u_max);
  const double Tn = pendulum.period();
  double t_stage = 0.25 * Tn;  // (pi/2) sqrt(L/g), Eq. (24)
  if (u_max) {
    t_stage = std::max(t_stage, std::abs(dv) / (2.0 * *u_max));
    if (t_stage > 0.5 * Tn)
      throw std::invalid_argument(fmt::format(
          "|u| <= u_max = {} m/s^2 needs stages of |dv| / (2 u_max) = {:.6g} s, "
          "longer than half the natural period T_n/2 = {:.6g} s (use adaptive or an input shaper)",
          *u_max, t_stage, 0.5 * Tn));
  }
  return shape_ramp(shaper_impulses(Shaper::kZv, pendulum), dv, t_stage);
}

PiecewiseControl shaped_command(Shaper shaper, const Pendulum& pendulum, double dv,
                                std::optional<double> u_max) {
  pendulum.validate();
  check_limit(u_max);
  double t_ramp = 0.25 * pendulum.period();
  if (u_max) t_ramp = std::max(t_ramp, std::abs(dv) / *u_max);
  return shape_ramp(shaper_impulses(shaper, pendulum), dv, t_ramp);
}

Eigen::Vector2d stage_equation_residual(double x, double y, double K) {
  const double t3 = K * x;
  return {K * std::cos(x + y + t3) - K * std::cos(y + t3) + std::cos(t3) - 1.0,
          K * std::sin(x + y + t3) - K * std::sin(y + t3) + std::sin(t3)};
}

namespace {

// Jacobian of stage_equation_residual with respect to (x, y).
Eigen::Matrix2d stage_equation_jacobian(double x, double y, double K) {
  const double t3 = K * x;
  const double s_all = std::sin(x + y + t3);
  const double c_all = std::cos(x + y + t3);
  const double s_23 = std::sin(y + t3);
  const double c_23 = std::cos(y + t3);
  Eigen::Matrix2d J;
  J(0, 0) = -K * (1.0 + K) * s_all + K * K * s_23 - K * std::sin(t3);
  J(0, 1) = -K * s_all + K * s_23;
  J(1, 0) = K * (1.0 + K) * c_all - K * K * c_23 + K * std::cos(t3);
  J(1, 1) = K * c_all - K * c_23;
  return J;
}

}  // namespace

DigitalStages solve_digital_stages(const Pendulum& pendulum, double K, double t1_guess, double t2_guess,
                                   const StageSolveOptions& options) {
  pendulum.validate();
  detail::require_positive("K", K);
  detail::require_positive("t1_guess", t1_guess);
  detail::require_positive("t2_guess", t2_guess);
  const double k = pendulum.omega();
  // Unknown phases w; (x, y) = P w with P = [1; 1] (t_II = t_I, paper's Eq. 21) for K = 1, else I.
  const bool equal_stages = K == 1.0;
  using Unknowns = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
  using Basis = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 2>;
  Basis P = equal_stages ? Basis(Eigen::Vector2d(1.0, 1.0)) : Basis(Eigen::Matrix2d::Identity());
  Unknowns w = equal_stages ? Unknowns::Constant(1, k * t1_guess)
                            : Unknowns(Eigen::Vector2d(k * t1_guess, k * t2_guess));
  DigitalStages result;
  Eigen::Vector2d z = P * w;
  Eigen::Vector2d r = stage_equation_residual(z[0], z[1], K);
  while (r.norm() > options.residual_tolerance && result.iterations < options.max_iterations) {
    const Basis J = stage_equation_jacobian(z[0], z[1], K) * P;
    const Eigen::ColPivHouseholderQR<Basis> qr(J);
    if (qr.rank() < J.cols()) {
      result.status = StageSolveStatus::kSingularJacobian;
      break;
    }
    w -= qr.solve(r);
    z = P * w;
    r = stage_equation_residual(z[0], z[1], K);
    ++result.iterations;
  }
  result.t1 = z[0] / k;
  result.t2 = z[1] / k;
  result.t3 = K * result.t1;
  result.residual_norm = r.norm();
  if (result.status == StageSolveStatus::kSingularJacobian) return result;
  if (r.norm() > options.residual_tolerance)
    result.status = StageSolveStatus::kMaxIterations;
  else if (result.t1 <= 0.0 || result.t2 < 0.0)
    result.status = StageSolveStatus::kNonPositiveStage;
  else
    result.status = StageSolveStatus::kConverged;
  return result;
}

}  // namespace liftdyn::crane

namespace liftdyn {

template <>
const FieldTable<crane::ControlStage>& field_table<crane::ControlStage>() {
  using R = const crane::ControlStage&;
  static const FieldTable<crane::ControlStage> table = {
      {"duration", "s", [](R s) { return field_number(s.duration); }},
      {"u", "m/s^2", [](R s) { return field_number(s.u); }},
  };
  return table;
}

}  // namespace liftdyn
