#include "liftdyn/crane/transcription.hpp"

#include <nlopt.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "internal/argument_checks.hpp"

namespace liftdyn::crane {
namespace {

/// SLSQP's tolerance on each of the three terminal conditions C u = d [rad, rad/s, m/s], which are
/// O(1): four decades below the violation a solved run may keep (kSolvedViolation).
constexpr double kConditionTolerance = 1e-12;
/// SLSQP's relative stopping tolerances on the cost and on the controls: tight, so that the costs of
/// N and 2 N intervals, which the Richardson extrapolation combines, differ by their discretisation
/// error, not by the solver's.
constexpr double kCostTolerance = 1e-15;
constexpr double kControlTolerance = 1e-12;
/// SLSQP's evaluation limit per solve.
constexpr int kMaxEvaluations = 2000;
/// Largest terminal-condition violation [rad, rad/s, m/s] of a run reported as solved.
constexpr double kSolvedViolation = 1e-8;

// The quadratic programme of one N.
struct Programme {
  Eigen::MatrixXd H;  // cost = u^T H u
  Eigen::MatrixXd C;  // 3 x N: C u = d are the terminal conditions
  Eigen::Vector3d d;  //
};

Programme assemble(const Pendulum& p, double dv, double T, int N) {
  const double h = T / N;
  // Sway over one interval: z' = Phi z + gamma u (z = [psi, psi']), and the interval's cost as the
  // quadratic form [z; u]^T M [z; u], both from the exact single-stage formulas by polarisation.
  const auto sway = [&](double psi, double psi_dot, double u) {
    return propagate_constant_acceleration(p, SwayState(psi, psi_dot, 0.0), u, h).head<2>().eval();
  };
  const auto cost = [&](const Eigen::Vector3d& z) {
    return constant_acceleration_cost(p, SwayState(z[0], z[1], 0.0), z[2], h);
  };
  Eigen::Matrix2d Phi;
  Phi.col(0) = sway(1.0, 0.0, 0.0);
  Phi.col(1) = sway(0.0, 1.0, 0.0);
  const Eigen::Vector2d gamma = sway(0.0, 0.0, 1.0);
  Eigen::Matrix3d M;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) M(i, i) = cost(I.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) M(i, j) = M(j, i) = 0.5 * (cost(I.col(i) + I.col(j)) - M(i, i) - M(j, j));
  Programme q;
  q.H = Eigen::MatrixXd::Zero(N, N);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2, N);  // z_i = S u
  Eigen::MatrixXd E(3, N);
  for (int i = 0; i < N; ++i) {
    E.topRows<2>() = S;
    E.row(2).setZero();
    E(2, i) = 1.0;
    q.H.noalias() += E.transpose() * M * E;
    S = (Phi * S).eval();
    S.col(i) += gamma;
  }
  q.C.resize(3, N);
  q.C.topRows<2>() = S;
  q.C.row(2).setConstant(h);
  q.d << 0.0, 0.0, dv;
  return q;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  const Programme& q = *static_cast<const Programme*>(data);
  const Eigen::Map<const Eigen::VectorXd> u(x, n);
  const Eigen::VectorXd Hu = q.H * u;
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = 2.0 * Hu;
  return u.dot(Hu);
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const Programme& q = *static_cast<const Programme*>(data);
  const Eigen::Map<const Eigen::VectorXd> u(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = q.C * u - q.d;
  if (grad != nullptr)  // row-major m x n
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) = q.C;
}

struct Run {
  int result = 0;
  double cost = 0.0;
  double violation = 0.0;
  std::vector<double> u;
};

Run solve(const Programme& q, double dv, double T, double u_max, int N) {
  Run run;
  run.u.assign(N, std::clamp(dv / T, -u_max, u_max));
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(N));
  std::vector<double> lower(N, -u_max), upper(N, u_max);
  if (std::isfinite(u_max)) {
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
  }
  nlopt_set_min_objective(opt, objective, const_cast<Programme*>(&q));
  const double tolerances[3] = {kConditionTolerance, kConditionTolerance, kConditionTolerance};
  nlopt_add_equality_mconstraint(opt, 3, constraints, const_cast<Programme*>(&q), tolerances);
  nlopt_set_ftol_rel(opt, kCostTolerance);
  nlopt_set_xtol_rel(opt, kControlTolerance);
  nlopt_set_maxeval(opt, kMaxEvaluations);
  double value = 0.0;
  run.result = static_cast<int>(nlopt_optimize(opt, run.u.data(), &value));
  nlopt_destroy(opt);
  const Eigen::Map<const Eigen::VectorXd> u(run.u.data(), N);
  run.cost = u.dot(q.H * u);
  run.violation = (q.C * u - q.d).cwiseAbs().maxCoeff();
  return run;
}

}  // namespace

Transcription transcribe_optimal(const Pendulum& pendulum, Task task, double V, double T, double u_max,
                                 int N) {
  pendulum.validate();
  const VelocityChange bc = velocity_change(task, V);
  detail::require_positive("T", T);
  if (!(u_max > 0.0))
    throw std::invalid_argument(fmt::format("transcribe_optimal: u_max must be > 0, got {}", u_max));
  if (N < 4 || N > 4000)
    throw std::invalid_argument(fmt::format("transcribe_optimal: N must be in [4, 4000], got {}", N));
  const double dv = bc.v_end - bc.v_start;
  const Run coarse = solve(assemble(pendulum, dv, T, N), dv, T, u_max, N);
  const Run fine = solve(assemble(pendulum, dv, T, 2 * N), dv, T, u_max, 2 * N);
  Transcription out;
  out.nlopt_result = fine.result;
  out.cost_coarse = coarse.cost;
  out.cost_fine = fine.cost;
  out.cost = (4.0 * fine.cost - coarse.cost) / 3.0;
  out.max_violation = fine.violation;
  out.u = fine.u;
  out.solved =
      coarse.result > 0 && fine.result > 0 && std::max(coarse.violation, fine.violation) <= kSolvedViolation;
  return out;
}

}  // namespace liftdyn::crane
