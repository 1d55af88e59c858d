#include "liftdyn/crane/optimal_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "internal/argument_checks.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/optimal_arcs.hpp"
#include "liftdyn/crane/time_optimal.hpp"

namespace liftdyn::crane {
namespace {

/// Relative margin by which the dual lower bound on the peak acceleration must exceed u_max before the
/// problem is refused as infeasible: the bound is computed to ~1e-12 relative (time_optimal.cpp), so a
/// u_max equal to it (T the shortest feasible time) is not refused for rounding.
constexpr double kInfeasibleSlack = 1e-9;

}  // namespace

using numerics::IntegrationStatus;
using numerics::IntegrationSummary;
using numerics::rk45_integrate;
using numerics::Rk45Options;
using numerics::Rk45Step;

void OptimalControlProblem::validate() const {
  detail::require_positive("g", model.g);
  detail::require_non_negative("V", V);
  detail::require_positive("T", T);
  if (u_max) detail::require_positive("u_max", *u_max);
  const double L_min = model.length.min_length(T);
  if (!(L_min > 0.0))
    throw std::invalid_argument(fmt::format(
        "OptimalControlProblem: the rope length must stay > 0 over T = {} s, reaches {} m", T, L_min));
}

double optimal_control_law(const OptimalControlProblem& problem, double t, const ControlState& X) {
  const double c = problem.model.nonlinear ? std::cos(X[0]) : 1.0;
  const double u = X[5] - X[4] * c / problem.model.length.length(t);
  return problem.u_max ? std::clamp(u, -*problem.u_max, *problem.u_max) : u;
}

ControlState optimal_control_rhs(const OptimalControlProblem& problem, double t, const ControlState& X) {
  const SwayModel& model = problem.model;
  const double u = optimal_control_law(problem, t, X);
  const double L = model.length.length(t);
  const double Ld = model.length.rate(t);
  const double dsin = model.nonlinear ? std::cos(X[0]) : 1.0;   // d sin(psi) / d psi
  const double dcos = model.nonlinear ? -std::sin(X[0]) : 0.0;  // d cos(psi) / d psi
  ControlState d;
  d[0] = X[1];
  d[1] = sway_acceleration(model, t, X[0], X[1], u);
  d[2] = u;
  d[3] = X[4] * (model.g * dsin + u * dcos) / L + X[0];
  d[4] = -X[3] + 2.0 * Ld * X[4] / L + X[1];
  d[5] = 0.0;
  d[6] = 0.5 * (X[0] * X[0] + X[1] * X[1] + u * u);
  return d;
}

namespace {

/// [0, 0, v_start, lambda0, 0].
ControlState start_state(double v_start, const Eigen::Vector3d& lambda0) {
  ControlState X;
  X << 0.0, 0.0, v_start, lambda0, 0.0;
  return X;
}

}  // namespace

ControlState optimal_control_start(const OptimalControlProblem& problem, const Eigen::Vector3d& lambda0) {
  return start_state(velocity_change(problem.task, problem.V).v_start, lambda0);
}

IntegrationSummary trace_optimal_control(
    const OptimalControlProblem& problem, const Eigen::Vector3d& lambda0, const Rk45Options& rk45,
    const std::function<void(double, const ControlState&, double)>& visit) {
  ControlState X = optimal_control_start(problem, lambda0);
  visit(0.0, X, optimal_control_law(problem, 0.0, X));
  const auto rhs = [&](double t, const ControlState& x, ControlState& dxdt) {
    dxdt = optimal_control_rhs(problem, t, x);
  };
  const auto observer = [&](const Rk45Step<7>& step) {
    const double mid = 0.5 * (step.t_begin() + step.t_end());
    const ControlState Xm = step.interpolate(mid);
    visit(mid, Xm, optimal_control_law(problem, mid, Xm));
    visit(step.t_end(), step.x_end(), optimal_control_law(problem, step.t_end(), step.x_end()));
    return true;
  };
  return rk45_integrate(rhs, 0.0, problem.T, X, rk45, observer);
}

ControlState optimal_control_state_at(const OptimalControl& solution, double t) {
  const OptimalControlProblem& problem = solution.problem;
  ControlState X = optimal_control_start(problem, solution.lambda0);
  const auto rhs = [&](double s, const ControlState& x, ControlState& dxdt) {
    dxdt = optimal_control_rhs(problem, s, x);
  };
  rk45_integrate(rhs, 0.0, std::clamp(t, 0.0, problem.T), X, OptimalControlOptions{}.rk45);
  return X;
}

namespace {

// Peak |u| of the exact linear solution, sampled at 256 points.
double linear_peak(const OptimalSolution& linear) {
  constexpr int kPoints = 256;
  const CostateMatrix step = (state_costate_matrix(linear.pendulum) * (linear.T / kPoints)).exp();
  const ControlRow c = control_row(linear.pendulum);
  CostateVector X = linear.initial;
  double peak = 0.0;
  for (int i = 0; i <= kPoints; ++i, X = step * X) peak = std::max(peak, std::abs(c * X));
  return peak;
}

// Shooting with the RK45 (or CVODE) flow and difference Jacobian: the nonlinear or varying-length model.
numerics::ShootingResult<7, 3> shoot_integrated(const OptimalControlProblem& problem,
                                                const Eigen::Vector3d& guess,
                                                const OptimalControlOptions& options,
                                                IntegrationStatus& last) {
  const VelocityChange bc = velocity_change(problem.task, problem.V);  // once per shooting, not per iteration
  const auto rhs = [&](double t, const ControlState& x, ControlState& dxdt) {
    dxdt = optimal_control_rhs(problem, t, x);
  };
  const numerics::OdeRhs cvode_rhs = [&](double t, const double* x, double* dxdt) {
    Eigen::Map<ControlState> out(dxdt);
    out = optimal_control_rhs(problem, t, Eigen::Map<const ControlState>(x));
  };
  const auto flow = [&](const ControlState& x0, ControlState& x1) {
    if (options.use_cvode) {
      const numerics::CvodeOdeResult r = numerics::cvode_solve(
          cvode_rhs, std::vector<double>(x0.data(), x0.data() + 7), 0.0, problem.T, options.cvode);
      last = r.summary.status;
      x1 = Eigen::Map<const ControlState>(r.x.data());
    } else {
      x1 = x0;
      last = rk45_integrate(rhs, 0.0, problem.T, x1, options.rk45).status;
    }
    return last == IntegrationStatus::kSuccess;
  };
  const auto initial_state = [&](const Eigen::Vector3d& lambda0) { return start_state(bc.v_start, lambda0); };
  const auto residual = [&](const ControlState& x1) {
    return Eigen::Vector3d(x1[0], x1[1], x1[2] - bc.v_end);
  };
  return numerics::shoot<7, 3>(flow, initial_state, residual, guess, options.shooting);
}

// Shooting with the exact arc flow and its exact Jacobian: the paper model. The seventh state (the
// cost) is left 0 here; it is integrated once for the solution.
numerics::ShootingResult<7, 3> shoot_arcs(const OptimalControlProblem& problem, const ArcPropagator& arcs,
                                          const Eigen::Vector3d& guess, const OptimalControlOptions& options,
                                          IntegrationStatus& last) {
  const VelocityChange bc = velocity_change(problem.task, problem.V);  // once per shooting, not per iteration
  const auto evaluate = [&](const Eigen::Vector3d& lambda0, ControlState& x0, ControlState& x1,
                            Eigen::Vector3d& r, Eigen::Matrix3d& dr_dlambda0) {
    x0 = start_state(bc.v_start, lambda0);
    const ArcFlow flow = arcs.flow(x0.head<6>(), problem.u_max, false);
    last = flow.status;
    x1 << flow.X_end, 0.0;
    r = Eigen::Vector3d(x1[0], x1[1], x1[2] - bc.v_end);
    dr_dlambda0 = flow.dX_dlambda0.topRows<3>();
    return last == IntegrationStatus::kSuccess;
  };
  return numerics::shoot_with_jacobian<7, 3>(evaluate, guess, options.shooting);
}

}  // namespace

OptimalSolution linear_start(const OptimalControlProblem& problem) {
  return solve_optimal_exact(problem.model.pendulum_at(0.0), problem.task, problem.V, problem.T);
}

OptimalControl solve_optimal_control(const OptimalControlProblem& problem, const OptimalSolution& linear,
                                     const OptimalControlOptions& options) {
  problem.validate();
  OptimalControl out;
  out.problem = problem;
  const Pendulum p0 = problem.model.pendulum_at(0.0);
  if (linear.pendulum.L != p0.L || linear.pendulum.g != p0.g || linear.T != problem.T)
    throw std::invalid_argument(fmt::format(
        "optimal control: the linear start is for L = {} m, g = {} m/s^2, T = {} s; the problem has "
        "L(0) = {} m, g = {} m/s^2, T = {} s",
        linear.pendulum.L, linear.pendulum.g, linear.T, p0.L, p0.g, problem.T));
  if (problem.u_max && problem.model.is_paper_model() &&
      minimum_peak_acceleration(p0, problem.V, problem.T).u_min > *problem.u_max * (1.0 + kInfeasibleSlack)) {
    out.status = OptimalControlStatus::kInfeasible;
    out.shortest_feasible_T = shortest_feasible_time(p0, problem.V, *problem.u_max);
    return out;
  }
  Eigen::Vector3d guess = linear.initial.tail<3>();
  if (!guess.allFinite()) guess.setZero();
  const double peak = problem.u_max && guess.allFinite() ? linear_peak(linear) : 0.0;
  const bool exact = problem.model.is_paper_model();
  const std::optional<ArcPropagator> arcs =
      exact ? std::optional<ArcPropagator>(std::in_place, p0, problem.T) : std::nullopt;
  for (const int n : options.continuation_steps) {
    Eigen::Vector3d lambda = guess / n;
    bool converged = true;
    for (int j = 1; j <= n && converged; ++j) {
      const double s = static_cast<double>(j) / n;
      OptimalControlProblem sub = problem;
      sub.V = s * problem.V;
      if (problem.u_max) sub.u_max = s * (*problem.u_max + (1.0 - s) * std::max(0.0, peak - *problem.u_max));
      if (j > 1) lambda *= s / ((j - 1.0) / n);
      out.report = exact ? shoot_arcs(sub, *arcs, lambda, options, out.last_integration)
                         : shoot_integrated(sub, lambda, options, out.last_integration);
      converged = out.report.status == numerics::ShootingStatus::kConverged;
      lambda = out.report.unknowns;
    }
    if (converged) {
      out.status = OptimalControlStatus::kConverged;
      out.continuation_steps = n;
      out.lambda0 = lambda;
      if (exact) {
        const ArcFlow flow = arcs->flow(out.report.initial_state.head<6>(), problem.u_max, true);
        out.report.terminal_state[6] = flow.cost;
        out.cost = flow.cost;
        out.u_peak = flow.u_peak;
        return out;
      }
      out.cost = out.report.terminal_state[6];
      trace_optimal_control(problem, lambda, options.rk45, [&](double, const ControlState&, double u) {
        out.u_peak = std::max(out.u_peak, std::abs(u));
      });
      return out;
    }
  }
  out.status = OptimalControlStatus::kNotConverged;
  return out;
}

}  // namespace liftdyn::crane

namespace liftdyn {

template <>
const FieldTable<crane::OptimalControl>& field_table<crane::OptimalControl>() {
  using R = const crane::OptimalControl&;
  static const FieldTable<crane::OptimalControl> table = {
      {"status", "", [](R c) { return field_enum(c.status); }},
      {"continuation_steps", "", [](R c) -> FieldValue { return std::int64_t{c.continuation_steps}; }},
      {"iterations", "", [](R c) -> FieldValue { return std::int64_t{c.report.iterations}; }},
      {"flow_evaluations", "", [](R c) -> FieldValue { return std::int64_t{c.report.flow_evaluations}; }},
      {"residual_norm", "SI", [](R c) { return field_number(c.report.residual_norm); }},
  };
  return table;
}

}  // namespace liftdyn
