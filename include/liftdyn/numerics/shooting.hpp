#pragma once
/// \file shooting.hpp
/// Generic single shooting for two-point boundary-value problems x' = f(t, x) on [t0, t1]: the
/// unknown part p of the initial state is found by Newton's method on the terminal residual
/// r(x(t1; p)) = 0, with a forward-difference Jacobian or one the flow supplies. The integration is supplied
/// by the caller as a flow map x0 -> x(t1), so any integrator (liftdyn's RK45, an exact propagator) can be
/// used.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// Outcome of a shooting solve.
enum class ShootingStatus {
  kConverged,         ///< ||r|| <= residual_tolerance.
  kMaxIterations,     ///< Not converged within max_iterations Newton steps.
  kSingularJacobian,  ///< The finite-difference Jacobian is not invertible.
  kFlowFailed,        ///< The flow map (integrator) reported a failure.
  kNoDescent,         ///< Backtracking could not reduce ||r|| (noise floor of the integrator).
};

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::ShootingStatus (enum_names.hpp).
template <>
struct EnumNames<numerics::ShootingStatus> {
  static constexpr const char* kWhat = "shooting status";
  static constexpr std::array kEntries{
      std::pair{numerics::ShootingStatus::kConverged, "converged"},
      std::pair{numerics::ShootingStatus::kMaxIterations, "max-iterations"},
      std::pair{numerics::ShootingStatus::kSingularJacobian, "singular-jacobian"},
      std::pair{numerics::ShootingStatus::kFlowFailed, "flow-failed"},
      std::pair{numerics::ShootingStatus::kNoDescent, "no-descent"}};
};

}  // namespace liftdyn

namespace liftdyn::numerics {

/// Options of shoot(); defaults suit O(1) unknowns and an integrator accurate to about 1e-10.
struct ShootingOptions {
  int max_iterations = 20;
  /// Stop when the Euclidean norm of the terminal residual is <= this (units of the residual).
  double residual_tolerance = 1e-9;
  /// Forward-difference step h_j = fd_step * max(1, |p_j|). Large against the integrator's error
  /// (about 1e-10) so the Jacobian's noise (error / h, about 1e-6 relative) keeps Newton contracting;
  /// the truncation error of the difference is zero for a linear problem.
  double fd_step = 1e-4;
  /// Halvings of a Newton step tried while ||r|| does not decrease.
  int max_backtracks = 8;
};

/// Result and convergence report of shoot().
template <int N, int M>
struct ShootingResult {
  Eigen::Matrix<double, M, 1> unknowns;        ///< p at the last iterate.
  Eigen::Matrix<double, N, 1> initial_state;   ///< x(t0) assembled from p.
  Eigen::Matrix<double, N, 1> terminal_state;  ///< x(t1) by the flow.
  Eigen::Matrix<double, M, 1> residual;        ///< r(x(t1)).
  Eigen::Matrix<double, M, M> jacobian;        ///< Last Jacobian dr/dp (difference or exact; zero if none).
  double residual_norm = 0.0;                  ///< ||r||_2.
  int iterations = 0;                          ///< Newton steps taken.
  int flow_evaluations = 0;                    ///< Calls of the flow map.
  ShootingStatus status = ShootingStatus::kMaxIterations;

  /// One line, e.g. "shooting: converged after 1 iterations (5 flows), |r| = 9.8e-10".
  std::string brief_report() const {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "shooting: %s after %d iterations (%d flows), |r| = %.2g",
                  enum_name(status), iterations, flow_evaluations, residual_norm);
    return buffer;
  }
};

namespace detail {

/// Newton's method with backtracking on r(p) = 0, the core of shoot() and shoot_with_jacobian():
///  - evaluate: bool(const VectorM& p, StateN& x0, StateN& x1, VectorM& r), one flow, false on failure;
///  - jacobian: bool(ShootingResult<N, M>& at), writes dr/dp at at.unknowns into at.jacobian (adding
///    the flows it uses to at.flow_evaluations), false on failure. It is called right after the
///    evaluation at at.unknowns (the guess or the accepted Newton iterate), so a caller whose
///    evaluate also computes dr/dp can return that one.
template <int N, int M, class Evaluate, class Jacobian>
ShootingResult<N, M> newton_shoot(Evaluate&& evaluate, Jacobian&& jacobian,
                                  const Eigen::Matrix<double, M, 1>& guess, const ShootingOptions& options) {
  using StateN = Eigen::Matrix<double, N, 1>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  ShootingResult<N, M> result;
  result.unknowns = guess;
  result.jacobian.setZero();
  const auto evaluate_counted = [&](const VectorM& p, StateN& x0, StateN& x1, VectorM& r) {
    ++result.flow_evaluations;
    return evaluate(p, x0, x1, r);
  };
  if (!evaluate_counted(result.unknowns, result.initial_state, result.terminal_state, result.residual)) {
    result.status = ShootingStatus::kFlowFailed;
    return result;
  }
  result.residual_norm = result.residual.norm();
  while (result.residual_norm > options.residual_tolerance) {
    if (result.iterations == options.max_iterations) {
      result.status = ShootingStatus::kMaxIterations;
      return result;
    }
    if (!jacobian(result)) {
      result.status = ShootingStatus::kFlowFailed;
      return result;
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, M, M>> lu(result.jacobian);
    if (!lu.isInvertible()) {
      result.status = ShootingStatus::kSingularJacobian;
      return result;
    }
    const VectorM step = lu.solve(-result.residual);
    ++result.iterations;
    double scale = 1.0;
    bool descended = false;
    StateN x0;
    StateN x1;
    VectorM r;
    for (int k = 0; k <= options.max_backtracks && !descended; ++k, scale *= 0.5) {
      const VectorM p = result.unknowns + scale * step;
      if (!evaluate_counted(p, x0, x1, r)) {
        result.status = ShootingStatus::kFlowFailed;
        return result;
      }
      if (r.norm() < result.residual_norm) {
        descended = true;
        result.unknowns = p;
        result.initial_state = x0;
        result.terminal_state = x1;
        result.residual = r;
        result.residual_norm = r.norm();
      }
    }
    if (!descended) {
      result.status = ShootingStatus::kNoDescent;
      return result;
    }
  }
  result.status = ShootingStatus::kConverged;
  return result;
}

}  // namespace detail

/// Solves r(flow(initial_state(p))) = 0 for p by Newton's method with backtracking and a
/// forward-difference Jacobian (M extra flows per Newton step).
///  - flow: bool(const Eigen::Matrix<double, N, 1>& x0, Eigen::Matrix<double, N, 1>& x1), false on failure;
///  - initial_state: Eigen::Matrix<double, N, 1>(const Eigen::Matrix<double, M, 1>& p);
///  - terminal_residual: Eigen::Matrix<double, M, 1>(const Eigen::Matrix<double, N, 1>& x1).
/// Fixed sizes throughout: no heap allocation.
template <int N, int M, class Flow, class InitialState, class TerminalResidual>
ShootingResult<N, M> shoot(Flow&& flow, InitialState&& initial_state, TerminalResidual&& terminal_residual,
                           const Eigen::Matrix<double, M, 1>& guess, const ShootingOptions& options = {}) {
  using StateN = Eigen::Matrix<double, N, 1>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  const auto evaluate = [&](const VectorM& p, StateN& x0, StateN& x1, VectorM& r) {
    x0 = initial_state(p);
    if (!flow(x0, x1)) return false;
    r = terminal_residual(x1);
    return true;
  };
  const auto jacobian = [&](ShootingResult<N, M>& at) {
    StateN x0;
    StateN x1;
    VectorM r;
    for (int j = 0; j < M; ++j) {
      VectorM p = at.unknowns;
      const double h = options.fd_step * std::max(1.0, std::abs(p[j]));
      p[j] += h;
      ++at.flow_evaluations;
      if (!evaluate(p, x0, x1, r)) return false;
      at.jacobian.col(j) = (r - at.residual) / h;
    }
    return true;
  };
  return detail::newton_shoot<N, M>(evaluate, jacobian, guess, options);
}

/// As shoot(), for a flow that also gives the exact Jacobian (one flow per Newton step and no
/// difference step): evaluate is bool(const VectorM& p, StateN& x0, StateN& x1, VectorM& r,
/// Eigen::Matrix<double, M, M>& dr_dp), the initial state, the flow, the residual and dr/dp at p.
template <int N, int M, class Evaluate>
ShootingResult<N, M> shoot_with_jacobian(Evaluate&& evaluate, const Eigen::Matrix<double, M, 1>& guess,
                                         const ShootingOptions& options = {}) {
  Eigen::Matrix<double, M, M> last = Eigen::Matrix<double, M, M>::Zero();  // dr/dp of the last evaluation
  const auto value = [&](const Eigen::Matrix<double, M, 1>& p, Eigen::Matrix<double, N, 1>& x0,
                         Eigen::Matrix<double, N, 1>& x1,
                         Eigen::Matrix<double, M, 1>& r) { return evaluate(p, x0, x1, r, last); };
  const auto jacobian = [&](ShootingResult<N, M>& at) {
    at.jacobian = last;
    return true;
  };
  return detail::newton_shoot<N, M>(value, jacobian, guess, options);
}

}  // namespace liftdyn::numerics
