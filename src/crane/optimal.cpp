#include "liftdyn/crane/optimal.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::crane {

CostateMatrix state_costate_matrix(const Pendulum& pendulum) {
  pendulum.validate();
  const double L = pendulum.L;
  const double gl = pendulum.g / L;
  CostateMatrix A = CostateMatrix::Zero();
  A(0, 1) = 1.0;  // y1' = y2
  A(1, 0) = -gl;  // y2' = -(g/L) y1 + lambda2 / L^2 - lambda3 / L
  A(1, 4) = 1.0 / (L * L);
  A(1, 5) = -1.0 / L;
  A(2, 4) = -1.0 / L;  // y3' = -lambda2 / L + lambda3
  A(2, 5) = 1.0;
  A(3, 0) = 1.0;  // lambda1' = (g/L) lambda2 + y1
  A(3, 4) = gl;
  A(4, 1) = 1.0;  // lambda2' = -lambda1 + y2
  A(4, 3) = -1.0;
  return A;  // lambda3' = 0
}

ControlRow control_row(const Pendulum& pendulum) {
  pendulum.validate();
  ControlRow c = ControlRow::Zero();
  c(4) = -1.0 / pendulum.L;
  c(5) = 1.0;
  return c;
}

namespace {

// 2-norm condition number of a 3x3 block; infinity for a singular or non-finite one. JacobiSVD leaves
// the singular values unset (uninitialised memory) for a non-finite input, so that case is decided
// before it is called: reading them made Release and Debug builds disagree for tiny L and huge T.
double condition_number(const Eigen::Matrix3d& M) {
  if (!M.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M);
  const Eigen::Vector3d sv = svd.singularValues();
  return sv[2] > 0.0 ? sv[0] / sv[2] : std::numeric_limits<double>::infinity();
}

void check_task(double V, double T) {
  detail::require_non_negative("V", V);
  detail::require_positive("T", T);
}

/// conditioning and message from condition_number (the message is what the program prints).
void set_conditioning(OptimalSolution& solution) {
  if (solution.condition_number <= kMaxBoundaryConditionNumber) {
    solution.conditioning = BoundaryConditioning::kWellConditioned;
    return;
  }
  solution.conditioning = BoundaryConditioning::kIllConditioned;
  const double L = solution.pendulum.L;
  if (!std::isfinite(solution.condition_number)) {
    solution.message = fmt::format(
        "the optimal boundary-value problem overflows for L = {} m and T = {} s (L too small or T too long)",
        L, solution.T);
    return;
  }
  solution.message = fmt::format(
      "T = {} s is too {} for L = {} m: the optimal boundary-value problem is ill-conditioned (condition "
      "number {:.3g} > {:.0e})",
      solution.T, solution.T < solution.pendulum.period() ? "short" : "long", L, solution.condition_number,
      kMaxBoundaryConditionNumber);
}

}  // namespace

OptimalSolution solve_optimal_exact(const Pendulum& pendulum, Task task, double V, double T) {
  pendulum.validate();
  check_task(V, T);
  const VelocityChange bc = velocity_change(task, V);
  const CostateMatrix Phi = (state_costate_matrix(pendulum) * T).exp();
  const Eigen::Matrix3d Phi_yl = Phi.block<3, 3>(0, 3);
  const Eigen::Vector3d y0(0.0, 0.0, bc.v_start);
  const Eigen::Vector3d yT(0.0, 0.0, bc.v_end);
  OptimalSolution solution;
  solution.pendulum = pendulum;
  solution.T = T;
  solution.condition_number = condition_number(Phi_yl);
  set_conditioning(solution);
  solution.initial << y0, Eigen::Vector3d::Zero();
  // An overflowed exponential (tiny L, huge T) has no usable costates: they stay 0.
  if (std::isfinite(solution.condition_number))
    solution.initial.tail<3>() = Phi_yl.partialPivLu().solve(yT - Phi.block<3, 3>(0, 0) * y0);
  return solution;
}

CostateVector optimal_state_at(const OptimalSolution& solution, double t) {
  return (state_costate_matrix(solution.pendulum) * t).exp() * solution.initial;
}

double optimal_cost(const OptimalSolution& solution) {
  const CostateMatrix A = state_costate_matrix(solution.pendulum);
  const ControlRow c = control_row(solution.pendulum);
  CostateMatrix Q = c.transpose() * c;
  Q(0, 0) += 1.0;
  Q(1, 1) += 1.0;
  Eigen::Matrix<double, 12, 12> van_loan = Eigen::Matrix<double, 12, 12>::Zero();
  van_loan.block<6, 6>(0, 0) = -A.transpose();
  van_loan.block<6, 6>(0, 6) = Q;
  van_loan.block<6, 6>(6, 6) = A;
  const Eigen::Matrix<double, 12, 12> F = (van_loan * solution.T).exp();
  const CostateMatrix gramian = F.block<6, 6>(6, 6).transpose() * F.block<6, 6>(0, 6);
  return 0.5 * solution.initial.dot(gramian * solution.initial);
}

ClosedFormCoefficients closed_form_coefficients(const Pendulum& pendulum) {
  pendulum.validate();
  const double L = pendulum.L;
  const double g = pendulum.g;
  ClosedFormCoefficients cf;
  const double modulus = std::sqrt(std::sqrt(1.0 + g * g) / L);  // |s|, with the corrected inner root
  // atan2 keeps the angle in (0, pi) also when 2 g L < 1.
  const double phi = 0.5 * std::atan2(std::sqrt(4.0 * L * L + 4.0 * g * L - 1.0), 2.0 * g * L - 1.0);
  cf.a = modulus * std::sin(phi);
  cf.b = modulus * std::cos(phi);
  const double a = cf.a;
  const double b = cf.b;
  cf.alpha = (a * a - b * b + g / L) * L / (g + L);
  cf.beta = 2.0 * a * b * L / (g + L);
  cf.gamma = a / (a * a + b * b);
  cf.delta = b / (a * a + b * b);
  cf.x1 = (cf.alpha - 1.0) * cf.gamma + cf.beta * cf.delta;
  cf.x2 = (cf.alpha - 1.0) * cf.delta - cf.beta * cf.gamma;
  return cf;
}

Eigen::Matrix<double, 4, 6> closed_form_basis(const Pendulum& pendulum, const ClosedFormCoefficients& cf,
                                              double t) {
  const double L = pendulum.L;
  const double g = pendulum.g;
  const double a = cf.a, b = cf.b, al = cf.alpha, be = cf.beta, ga = cf.gamma, de = cf.delta;
  const double x1 = cf.x1, x2 = cf.x2;
  const double ep = std::exp(a * t);
  const double em = std::exp(-a * t);
  const double c = std::cos(b * t);
  const double s = std::sin(b * t);
  const double p = a - g * x1 / L;  // recurring factors of Eq. (25)
  const double q = b + g * x2 / L;
  Eigen::Matrix<double, 4, 6> B;
  // Eq. (25): psi.
  B.row(0) << ep * (p * c - q * s), ep * (q * c + p * s), em * (-p * c - q * s), em * (q * c - p * s), -g / L,
      0.0;
  // Eq. (26): psi'.
  B.row(1) << ep * (al * c - be * s), ep * (be * c + al * s), em * (al * c + be * s), em * (-be * c + al * s),
      0.0, 0.0;
  // Eq. (27): v.
  const double m = x1 * ga - x2 * de;
  const double n = x1 * de + x2 * ga;
  B.row(2) << -ep * (m * c + n * s) / L, -ep * (-n * c + m * s) / L, -em * (m * c - n * s) / L,
      -em * (n * c + m * s) / L, g * g * t / L, 1.0;
  // Eq. (28): u.
  B.row(3) << -ep * (x1 * c + x2 * s) / L, -ep * (-x2 * c + x1 * s) / L, -em * (-x1 * c + x2 * s) / L,
      -em * (-x2 * c - x1 * s) / L, g * g / L, 0.0;
  return B;
}

IntegrationConstants integration_constants(const Pendulum& pendulum, Task task, double V, double T) {
  pendulum.validate();
  check_task(V, T);
  const VelocityChange bc = velocity_change(task, V);
  const ClosedFormCoefficients cf = closed_form_coefficients(pendulum);
  Eigen::Matrix<double, 6, 6> M;
  M.topRows<3>() = closed_form_basis(pendulum, cf, 0.0).topRows<3>();
  M.bottomRows<3>() = closed_form_basis(pendulum, cf, T).topRows<3>();
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << 0.0, 0.0, bc.v_start, 0.0, 0.0, bc.v_end;
  return M.fullPivLu().solve(rhs);
}

namespace {

/// RK45 tolerances for shooting the BVP (13) (optimal.hpp): states and costates are O(1) or smaller,
/// so rtol 1e-11 and atol 1e-12 leave a terminal residual of about 1e-10.
constexpr double kShootingRtol = 1e-11;
constexpr double kShootingAtol = 1e-12;

}  // namespace

numerics::Rk45Options optimal_shooting_rk45_options() {
  numerics::Rk45Options options;
  options.rtol = kShootingRtol;
  options.atol = kShootingAtol;
  return options;
}

OptimalShooting solve_optimal_shooting(const Pendulum& pendulum, Task task, double V, double T,
                                       const numerics::Rk45Options& rk45,
                                       const numerics::ShootingOptions& options) {
  pendulum.validate();
  check_task(V, T);
  const VelocityChange bc = velocity_change(task, V);
  const CostateMatrix A = state_costate_matrix(pendulum);
  OptimalShooting out;
  const auto rhs = [&A](double, const CostateVector& x, CostateVector& dxdt) { dxdt.noalias() = A * x; };
  const auto flow = [&](const CostateVector& x0, CostateVector& x1) {
    x1 = x0;
    out.last_integration = numerics::rk45_integrate(rhs, 0.0, T, x1, rk45).status;
    return out.last_integration == numerics::IntegrationStatus::kSuccess;
  };
  const auto initial_state = [&](const Eigen::Vector3d& lambda0) {
    CostateVector x0;
    x0 << 0.0, 0.0, bc.v_start, lambda0;
    return x0;
  };
  const auto residual = [&](const CostateVector& x1) {
    return Eigen::Vector3d(x1[0], x1[1], x1[2] - bc.v_end);
  };
  out.report = numerics::shoot<6, 3>(flow, initial_state, residual, Eigen::Vector3d::Zero(), options);
  out.solution.pendulum = pendulum;
  out.solution.T = T;
  out.solution.initial = out.report.initial_state;
  out.solution.condition_number = condition_number(out.report.jacobian);
  set_conditioning(out.solution);
  return out;
}

}  // namespace liftdyn::crane
