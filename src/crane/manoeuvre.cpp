#include "liftdyn/crane/manoeuvre.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "crane/count_slack.hpp"
#include "internal/argument_checks.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/numerics/grid.hpp"

namespace liftdyn::crane {

bool ManoeuvreSummary::finite() const {
  return std::isfinite(T) && std::isfinite(cost) && std::isfinite(psi_max) && std::isfinite(u_peak) &&
         std::isfinite(F_max) && std::isfinite(residual_psi) && std::isfinite(residual_psi_dot);
}

namespace {

// Number of sampling points for a span of `duration` seconds: kSummaryPointsPerPeriod intervals per
// natural period (so a span of whole periods is sampled at every 1/512 of a period), both ends.
// The count is capped at kMaxSamples (a double above INT_MAX must not be converted to int).
int span_points(double duration, double period) {
  const double n = std::ceil(kSummaryPointsPerPeriod * duration / period * (1.0 - detail::kCountSlack));
  return 1 + static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxSamples)));
}

// Calls visit(t, x, u) at sampling points of every stage, both ends included.
template <class Visit>
void visit_stages(const Manoeuvre& m, Visit&& visit) {
  const Pendulum& p = m.request.pendulum;
  SwayState x = m.start;
  double t0 = 0.0;
  for (const ControlStage& stage : m.stages) {
    const int n = span_points(stage.duration, p.period());
    for (int i = 0; i < n; ++i) {
      const double tau = numerics::grid_point(0.0, stage.duration, i, n);
      visit(t0 + tau, propagate_constant_acceleration(p, x, stage.u, tau), stage.u);
    }
    x = propagate_constant_acceleration(p, x, stage.u, stage.duration);
    t0 += stage.duration;
  }
}

MotionPoint make_point(const Manoeuvre& m, const TrolleyData& trolley, double t, const SwayState& x,
                       double u) {
  return {t, x[0], x[1], x[2], u, drive_force(trolley, m.request.pendulum, x, u)};
}

// kOptimal: the exact solution of (13); the bounded or non-paper problem by shooting from it.
void plan_optimal(Manoeuvre& m) {
  const ManoeuvreRequest& request = m.request;
  if (!request.T) throw std::invalid_argument("the optimal method needs T");
  m.T = *request.T;  // solve_optimal_exact() checks it
  m.optimal = solve_optimal_exact(request.pendulum, request.task, request.V, m.T);
  if (!m.optimal.well_conditioned()) {
    m.status = PlanStatus::kIllConditioned;
    return;
  }
  const bool paper_model = !request.model || request.model->is_paper_model();
  if (paper_model && !(request.u_max && summarize(m, TrolleyData{}).u_peak > *request.u_max)) return;
  OptimalControlProblem problem{request.model ? *request.model : SwayModel::linear(request.pendulum),
                                request.task, request.V, m.T, request.u_max};
  // The plan's exact solution starts the shooting, unless a length profile starts at another length.
  const Pendulum p0 = problem.model.pendulum_at(0.0);
  const bool same_start = p0.L == request.pendulum.L && p0.g == request.pendulum.g;
  OptimalControl solution = solve_optimal_control(problem, same_start ? m.optimal : linear_start(problem));
  if (solution.status == OptimalControlStatus::kInfeasible) {
    m.status = PlanStatus::kInfeasible;
    m.shortest_feasible_T = solution.shortest_feasible_T;
  } else if (solution.status == OptimalControlStatus::kNotConverged) {
    m.status = PlanStatus::kNotConverged;
  }
  m.controlled = std::move(solution);
}

}  // namespace

Manoeuvre plan_manoeuvre(const ManoeuvreRequest& request) {
  request.pendulum.validate();
  const VelocityChange bc = velocity_change(request.task, request.V);
  if (request.u_max) detail::require_positive("u_max", *request.u_max);
  Manoeuvre m;
  m.request = request;
  m.start = SwayState(0.0, 0.0, bc.v_start);
  const double dv = bc.v_end - bc.v_start;
  const Pendulum& p = request.pendulum;
  switch (request.method) {
    case Method::kAdaptive:
      m.stages = adaptive_damping(p, dv, request.u_max);
      break;
    case Method::kDigital:
      m.stages = digital_damping(p, dv, request.u_max);
      break;
    case Method::kZv:
      m.stages = shaped_command(Shaper::kZv, p, dv, request.u_max);
      break;
    case Method::kZvd:
      m.stages = shaped_command(Shaper::kZvd, p, dv, request.u_max);
      break;
    case Method::kEi:
      m.stages = shaped_command(Shaper::kEi, p, dv, request.u_max);
      break;
    case Method::kTimeOptimal: {
      if (!request.u_max) throw std::invalid_argument("the time-optimal method needs u_max");
      const TimeOptimal fastest = time_optimal(p, request.task, request.V, *request.u_max);
      if (!fastest.found()) m.status = PlanStatus::kInfeasible;
      m.stages = fastest.stages;
      break;
    }
    case Method::kOptimal:
      plan_optimal(m);
      return m;
  }
  m.T = total_duration(m.stages);
  return m;
}

void require_planned(const Manoeuvre& m) {
  const ManoeuvreRequest& q = m.request;
  const std::string T = q.T ? fmt::format("{}", *q.T) : std::string("?");
  switch (m.status) {
    case PlanStatus::kPlanned:
      return;
    case PlanStatus::kIllConditioned:
      throw std::invalid_argument(m.optimal.message);
    case PlanStatus::kInfeasible:
      if (q.method == Method::kTimeOptimal)
        throw std::invalid_argument(
            fmt::format("no time-optimal solution found for V = {} m/s and u_max = {} m/s^2", q.V,
                        q.u_max ? *q.u_max : 0.0));
      throw std::invalid_argument(
          fmt::format("u_max = {} m/s^2 cannot be met in T = {} s (L = {} m, V = {} m/s): the shortest "
                      "feasible T for that "
                      "bound is {}",
                      q.u_max ? *q.u_max : 0.0, T, q.pendulum.L, q.V,
                      std::isnan(m.shortest_feasible_T)
                          ? fmt::format("beyond {:.6g} s", kMaxDualPhase / q.pendulum.omega())
                          : fmt::format("{:.6g} s", m.shortest_feasible_T)));
    case PlanStatus::kNotConverged:
      throw std::invalid_argument(fmt::format(
          "the optimal control for L = {} m, V = {} m/s, T = {} s did not converge ({})", q.pendulum.L, q.V,
          T, m.controlled ? m.controlled->report.brief_report() : std::string("no report")));
  }
}

MotionPoint motion_at(const Manoeuvre& m, const TrolleyData& trolley, double t) {
  if (m.controlled) {
    const OptimalControlProblem& problem = m.controlled->problem;
    const ControlState X = optimal_control_state_at(*m.controlled, t);
    const double u = optimal_control_law(problem, t, X);
    return {t, X[0], X[1], X[2], u, drive_force(trolley, problem.model, t, X.head<3>(), u)};
  }
  if (m.request.method == Method::kOptimal) {
    const CostateVector X = optimal_state_at(m.optimal, t);
    return make_point(m, trolley, t, X.head<3>(), control_row(m.request.pendulum) * X);
  }
  SwayState x = m.start;
  double t0 = 0.0;
  for (std::size_t i = 0; i < m.stages.size(); ++i) {
    const ControlStage& stage = m.stages[i];
    if (t < t0 + stage.duration || i + 1 == m.stages.size())
      return make_point(m, trolley, t,
                        propagate_constant_acceleration(m.request.pendulum, x, stage.u, t - t0), stage.u);
    x = propagate_constant_acceleration(m.request.pendulum, x, stage.u, stage.duration);
    t0 += stage.duration;
  }
  return make_point(m, trolley, t, x, 0.0);  // an empty command (V = 0 never gets here: stages exist)
}

std::vector<MotionPoint> sample_manoeuvre(const Manoeuvre& m, const TrolleyData& trolley, double dt) {
  detail::require_positive("dt", dt);
  const double count = std::ceil(m.T / dt);
  if (count >= kMaxSamples)
    throw std::invalid_argument(
        fmt::format("dt = {} s gives {} points over T = {} s (at most {})", dt, count, m.T, kMaxSamples));
  std::vector<MotionPoint> points;
  // Relative margin so that a T that is a multiple of dt up to rounding is not sampled twice.
  for (long i = 0; i * dt < m.T * (1.0 - detail::kCountSlack); ++i)
    points.push_back(motion_at(m, trolley, i * dt));
  points.push_back(motion_at(m, trolley, m.T));
  return points;
}

SwayState terminal_state(const Manoeuvre& m, const Pendulum& actual) {
  actual.validate();
  if (m.request.method != Method::kOptimal) return terminal_state(actual, m.stages, m.start);
  if (m.controlled) {
    // [X, psi_a, psi_a']: the planned state-costate system drives the actual linear pendulum.
    using Vector9 = Eigen::Matrix<double, 9, 1>;
    const OptimalControlProblem& problem = m.controlled->problem;
    Vector9 z = Vector9::Zero();
    z.head<7>() = optimal_control_start(problem, m.controlled->lambda0);
    const auto rhs = [&](double t, const Vector9& x, Vector9& dxdt) {
      const ControlState X = x.head<7>();
      const double u = optimal_control_law(problem, t, X);
      dxdt.head<7>() = optimal_control_rhs(problem, t, X);
      dxdt[7] = x[8];
      dxdt[8] = -(actual.g * x[7] + u) / actual.L;
    };
    numerics::rk45_integrate(rhs, 0.0, m.T, z, OptimalControlOptions{}.rk45);
    return SwayState(z[7], z[8], z[2]);
  }
  // Z = [X, psi_a, psi_a']: the planned state-costate system (13) drives the actual pendulum by u = c X.
  using Matrix8 = Eigen::Matrix<double, 8, 8>;
  Matrix8 M = Matrix8::Zero();
  M.block<6, 6>(0, 0) = state_costate_matrix(m.request.pendulum);
  M(6, 7) = 1.0;
  M(7, 6) = -actual.g / actual.L;
  M.block<1, 6>(7, 0) = -control_row(m.request.pendulum) / actual.L;
  Eigen::Matrix<double, 8, 1> z0 = Eigen::Matrix<double, 8, 1>::Zero();
  z0.head<6>() = m.optimal.initial;
  z0.tail<2>() = m.start.head<2>();
  const Eigen::Matrix<double, 8, 1> z = (M * m.T).exp() * z0;
  return SwayState(z[6], z[7], z[2]);
}

double residual_sway(const Manoeuvre& m, double length_error) {
  if (!(std::isfinite(length_error) && length_error > -1.0))
    throw std::invalid_argument(fmt::format("length_error must be > -1, got {}", length_error));
  Pendulum actual = m.request.pendulum;
  actual.L *= 1.0 + length_error;
  return sway_amplitude(actual, terminal_state(m, actual));
}

ManoeuvreSummary summarize(const Manoeuvre& m, const TrolleyData& trolley) {
  ManoeuvreSummary s;
  s.T = m.T;
  const auto visit = [&](double t, const SwayState& x, double u) {
    const MotionPoint point = make_point(m, trolley, t, x, u);
    s.psi_max = std::max(s.psi_max, std::abs(point.psi));
    s.u_peak = std::max(s.u_peak, std::abs(point.u));
    s.F_max = std::max(s.F_max, std::abs(point.F_d));
  };
  const Pendulum& p = m.request.pendulum;
  if (m.controlled) {
    const OptimalControl& c = *m.controlled;
    s.cost = c.cost;
    trace_optimal_control(
        c.problem, c.lambda0, OptimalControlOptions{}.rk45, [&](double t, const ControlState& X, double u) {
          s.psi_max = std::max(s.psi_max, std::abs(X[0]));
          s.u_peak = std::max(s.u_peak, std::abs(u));
          s.F_max = std::max(s.F_max, std::abs(drive_force(trolley, c.problem.model, t, X.head<3>(), u)));
        });
    s.residual_psi = c.report.terminal_state[0];
    s.residual_psi_dot = c.report.terminal_state[1];
    return s;
  }
  if (m.request.method == Method::kOptimal) {
    s.cost = optimal_cost(m.optimal);
    const int n = span_points(m.T, p.period());
    const CostateMatrix step = (state_costate_matrix(p) * (m.T / (n - 1))).exp();
    const ControlRow c = control_row(p);
    CostateVector X = m.optimal.initial;
    for (int i = 0; i < n; ++i, X = step * X) visit(numerics::grid_point(0.0, m.T, i, n), X.head<3>(), c * X);
  } else {
    s.cost = control_cost(p, m.stages, m.start);
    visit_stages(m, visit);
  }
  const SwayState end = terminal_state(m, p);
  s.residual_psi = end[0];
  s.residual_psi_dot = end[1];
  return s;
}

ManoeuvreSummary checked_summary(const Manoeuvre& m, const TrolleyData& trolley, OptionSpelling spelling) {
  const ManoeuvreSummary s = summarize(m, trolley);
  if (!s.finite())
    throw std::invalid_argument(fmt::format(
        "{} {} m with {} {} m/s is out of range: the manoeuvre's cost or peaks overflow",
        option_name("L", spelling), m.request.pendulum.L, option_name("V", spelling), m.request.V));
  return s;
}

}  // namespace liftdyn::crane

namespace liftdyn {

template <>
const FieldTable<crane::MotionPoint>& field_table<crane::MotionPoint>() {
  using R = const crane::MotionPoint&;
  static const FieldTable<crane::MotionPoint> table = {
      {"t", "s", [](R q) { return field_number(q.t); }},
      {"psi", "rad", [](R q) { return field_number(q.psi); }},
      {"psi_dot", "rad/s", [](R q) { return field_number(q.psi_dot); }},
      {"v", "m/s", [](R q) { return field_number(q.v); }},
      {"u", "m/s^2", [](R q) { return field_number(q.u); }},
      {"F_d", "N", [](R q) { return field_number(q.F_d); }},
  };
  return table;
}

template <>
const FieldTable<crane::ManoeuvreSummary>& field_table<crane::ManoeuvreSummary>() {
  using R = const crane::ManoeuvreSummary&;
  static const FieldTable<crane::ManoeuvreSummary> table = {
      {"T", "s", [](R s) { return field_number(s.T); }},
      {"cost", "-", [](R s) { return field_number(s.cost); }},
      {"psi_max", "rad", [](R s) { return field_number(s.psi_max); }},
      {"u_peak", "m/s^2", [](R s) { return field_number(s.u_peak); }},
      {"residual_psi", "rad", [](R s) { return field_number(s.residual_psi); }},
      {"residual_psi_dot", "rad/s", [](R s) { return field_number(s.residual_psi_dot); }},
      {"F_max", "N", [](R s) { return field_number(s.F_max); }},
  };
  return table;
}

}  // namespace liftdyn
