#pragma once
/// \file optimal_control.hpp
/// Paper 2's optimal damping problem, cost (8) with the boundary conditions (6) / (7), generalised to
/// a bound |u| <= u_max, the nonlinear pendulum and a varying rope length (sway_model.hpp), solved by
/// shooting on the initial costates: for paper 2's linear constant-length model with the exact arc
/// flow and its exact Jacobian (optimal_arcs.hpp), for the others with liftdyn's RK45 (or CVODE) and a
/// difference Jacobian.
///
/// Pontryagin (paper 2, Eqs. 9-12, with the model's f2 = psi''): H = lambda1 psi' + lambda2 f2 +
/// lambda3 u - (psi^2 + psi'^2 + u^2)/2 is maximised over |u| <= u_max by the saturation of the
/// unconstrained law, u = sat(lambda3 - lambda2 cos(psi) / L(t)) (Eq. 12 when psi is small and L
/// constant), and the costates follow
///   lambda1' = lambda2 (g cos psi - u sin psi) / L + psi,   lambda2' = -lambda1 + 2 L' lambda2 / L + psi',
///   lambda3' = 0
/// (for the linear model cos psi = 1, sin psi = 0 in these). The right-hand side is continuous in the
/// costates (the saturation only has kinks), so the boundary-value problem stays smooth enough for
/// Newton. The running cost is integrated as a seventh state.

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/sway_model.hpp"
#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/cvode_ode.hpp"
#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/numerics/rk45.hpp"
#include "liftdyn/numerics/shooting.hpp"

namespace liftdyn::crane {

/// [psi, psi', v, lambda1, lambda2, lambda3, J]: state, costates and the cost accumulated so far.
using ControlState = Eigen::Matrix<double, 7, 1>;

/// One problem: the model, the task of Eq. (6) / (7) with speed V [m/s] >= 0, the time T [s] > 0, and
/// optionally the bound u_max [m/s^2] > 0.
struct OptimalControlProblem {
  SwayModel model;
  Task task = Task::kBrake;
  double V = 0.0;
  double T = 0.0;
  std::optional<double> u_max;

  /// Throws std::invalid_argument naming the value for V < 0, T <= 0, u_max <= 0, or a rope length
  /// that reaches 0 within [0, T].
  void validate() const;
};

/// The control of the state-costate vector X at time t, the saturated law above [m/s^2].
double optimal_control_law(const OptimalControlProblem& problem, double t, const ControlState& X);

/// X' of the state-costate system at time t.
ControlState optimal_control_rhs(const OptimalControlProblem& problem, double t, const ControlState& X);

/// Outcome of solve_optimal_control().
enum class OptimalControlStatus {
  kConverged,     ///< The terminal conditions hold to the shooting tolerance.
  kInfeasible,    ///< No control with |u| <= u_max ends without sway at this T (linear, constant L:
                  ///< proven by the dual bound of time_optimal.hpp); see shortest_feasible_T.
  kNotConverged,  ///< Shooting did not converge (see report and last_integration).
};

/// Options: RK45 tolerances, Newton, and the number of continuation steps tried when Newton from the
/// linear constant-length solution does not converge directly. The integrator options (rk45,
/// use_cvode, cvode) apply to the nonlinear and varying-length models; the linear constant-length
/// model is always flowed exactly (optimal_arcs.hpp).
struct OptimalControlOptions {
  numerics::Rk45Options rk45 = [] {
    numerics::Rk45Options o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    return o;
  }();
  numerics::ShootingOptions shooting = [] {
    numerics::ShootingOptions o;
    o.max_iterations = 30;
    o.residual_tolerance = 1e-9;
    return o;
  }();
  /// Integrate the flow with SUNDIALS CVODE (Adams, numerics/cvode_ode.hpp) instead of RK45: an
  /// independent solve to cross-check the RK45 one (slower: CVODE is set up for every flow).
  bool use_cvode = false;
  numerics::CvodeOdeOptions cvode = [] {
    numerics::CvodeOdeOptions o;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    return o;
  }();
  /// Continuation in the speed and the bound: s = 1/n, 2/n, ..., 1 with V(s) = s V and
  /// u_max(s) = s (u_max + (1 - s)(u_peak of the linear solution - u_max)), for each n in turn.
  std::vector<int> continuation_steps{1, 4, 16};
};

/// The solution and its report.
struct OptimalControl {
  OptimalControlProblem problem;
  OptimalControlStatus status = OptimalControlStatus::kNotConverged;
  Eigen::Vector3d lambda0 = Eigen::Vector3d::Zero();  ///< lambda(0) found.
  /// Eq. (8) [-]: exact on the arcs for the linear constant-length model, else the RK45 quadrature of
  /// the seventh state (also in report.terminal_state[6]).
  double cost = 0.0;
  /// Peak |u| [m/s^2]: the exact maximum for the linear constant-length model, else the largest on
  /// the RK45 steps and their midpoints.
  double u_peak = 0.0;
  /// Shortest T [s] at which the bound is feasible (kInfeasible, linear constant-length model only;
  /// NaN otherwise).
  double shortest_feasible_T = std::numeric_limits<double>::quiet_NaN();
  int continuation_steps = 0;             ///< n of the continuation that converged (1: Newton directly).
  numerics::ShootingResult<7, 3> report;  ///< Of the last Newton solve.
  numerics::IntegrationStatus last_integration = numerics::IntegrationStatus::kSuccess;
};

/// The exact solution of the linear constant-length problem for the rope length L(0) of the problem
/// (optimal.hpp's solve_optimal_exact() with the problem's task, V and T): the start of
/// solve_optimal_control(). Throws like solve_optimal_exact().
OptimalSolution linear_start(const OptimalControlProblem& problem);

/// Solves the problem by shooting (see the file comment) from `linear`, which must be linear_start() of
/// the problem: its lambda(0) is the guess and its peak |u| starts the continuation. The caller passes
/// it because it has it (a plan computes the exact solution first, manoeuvre.hpp), so it is computed
/// once. Numerical outcomes are statuses; a bad problem throws as validate() does, and a `linear` of
/// another rope length, gravity or T throws std::invalid_argument.
OptimalControl solve_optimal_control(const OptimalControlProblem& problem, const OptimalSolution& linear,
                                     const OptimalControlOptions& options = {});

/// Integrates the state-costate system from [y(0), lambda0, 0] over [0, T], calling
/// visit(t, X, u) at t = 0 and at every accepted RK45 step end and step midpoint (dense output).
/// Returns the integration summary.
numerics::IntegrationSummary trace_optimal_control(
    const OptimalControlProblem& problem, const Eigen::Vector3d& lambda0, const numerics::Rk45Options& rk45,
    const std::function<void(double, const ControlState&, double)>& visit);

/// X(t) of a converged solution for 0 <= t <= T, by RK45 from t = 0 (the default tolerances).
ControlState optimal_control_state_at(const OptimalControl& solution, double t);

/// Initial state-costate vector [y(0), lambda0, 0] of the problem.
ControlState optimal_control_start(const OptimalControlProblem& problem, const Eigen::Vector3d& lambda0);

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::OptimalControlStatus (enum_names.hpp).
template <>
struct EnumNames<crane::OptimalControlStatus> {
  static constexpr const char* kWhat = "optimal-control status";
  static constexpr std::array kEntries{
      std::pair{crane::OptimalControlStatus::kConverged, "converged"},
      std::pair{crane::OptimalControlStatus::kInfeasible, "infeasible"},
      std::pair{crane::OptimalControlStatus::kNotConverged, "not-converged"}};
};

/// The entries of a bounded solution (the `bounded` group of `pendulum brake|accelerate`): status,
/// continuation_steps, iterations and flow_evaluations (of the last Newton solve), residual_norm [SI].
template <>
const FieldTable<crane::OptimalControl>& field_table<crane::OptimalControl>();

}  // namespace liftdyn
