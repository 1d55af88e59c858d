#pragma once
/// \file optimal.hpp
/// Optimal damping of the constant-length pendulum by Pontryagin's principle, paper 2 Eqs. (8)-(13)
/// and (25)-(28): the linear state-costate system (13), its exact solution through the matrix
/// exponential, the closed form (25)-(28) with the integration constants C1..C6 of Tables 1-2, and
/// the exact cost of Eq. (8).
///
/// Correction to the printed paper: the printed a and b lack an inner square root. The characteristic
/// polynomial of (13) is L^2 s^4 + (2 g L - 1) s^2 + (1 + g^2) = 0, so s = +-a +- i b with
/// a = (sqrt(1 + g^2) / L)^(1/2) sin(phi), b = (sqrt(1 + g^2) / L)^(1/2) cos(phi),
/// phi = 0.5 arctan(sqrt(4 L^2 + 4 g L - 1) / (2 g L - 1)). See docs/crane.md.

#include <Eigen/Core>
#include <string>

#include "liftdyn/crane/pendulum.hpp"
#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/numerics/rk45_options.hpp"
#include "liftdyn/numerics/shooting.hpp"

namespace liftdyn::crane {

/// State-costate vector X = [y1, y2, y3, lambda1, lambda2, lambda3] of Eq. (13).
using CostateVector = Eigen::Matrix<double, 6, 1>;
/// Matrix of the linear system X' = A X, Eq. (13).
using CostateMatrix = Eigen::Matrix<double, 6, 6>;
/// Row c with u = c X, Eq. (12): u = -lambda2 / L + lambda3.
using ControlRow = Eigen::Matrix<double, 1, 6>;
/// Integration constants C1..C6 of Eqs. (25)-(28).
using IntegrationConstants = Eigen::Matrix<double, 6, 1>;

/// Largest accepted 2-norm condition number of the boundary-value problem (the 3x3 block
/// Phi_{y lambda}(T) of exp(A T) that maps the unknown initial costates to the final state). With
/// double precision (2.2e-16) the costates are then accurate to about 1e-8 relative. Short T make the
/// problem worse like T^-4, long T like exp(2 a T) (for L = 7 m the limit is reached below T = 0.12 s
/// and above T = 270 s).
inline constexpr double kMaxBoundaryConditionNumber = 1e8;

/// A of Eq. (13) for `pendulum` (validated).
CostateMatrix state_costate_matrix(const Pendulum& pendulum);
/// The control row of Eq. (12).
ControlRow control_row(const Pendulum& pendulum);

/// Whether the boundary-value problem (13) determines lambda(0) to a usable accuracy.
enum class BoundaryConditioning {
  kWellConditioned,  ///< condition_number <= kMaxBoundaryConditionNumber.
  kIllConditioned,   ///< Above it (or not finite): T too short or too long for this pendulum.
};

/// Solution of the two-point boundary-value problem (13) with (6) or (7): X(t) = exp(A t) X0.
struct OptimalSolution {
  Pendulum pendulum;
  double T = 0.0;                 ///< Manoeuvre time t_c - t_0 [s].
  CostateVector initial;          ///< X0 = [y(0), lambda(0)].
  double condition_number = 0.0;  ///< 2-norm condition number of Phi_{y lambda}(T) [-].
  BoundaryConditioning conditioning = BoundaryConditioning::kIllConditioned;
  /// Empty when well conditioned, else what the program prints, e.g. "T = 0.05 s is too short for L = 7 m:
  /// the optimal boundary-value problem is ill-conditioned (condition number 3.1e+09 > 1e+08)", or that
  /// it overflows (L too small or T too long).
  std::string message;
  bool well_conditioned() const { return conditioning == BoundaryConditioning::kWellConditioned; }
};

/// Solves the boundary-value problem exactly: with Phi = exp(A T), lambda(0) is the solution of
/// Phi_{y lambda} lambda(0) = y(T) - Phi_{yy} y(0), one 3x3 linear solve. Throws
/// std::invalid_argument("T must be finite and > 0, got 0") for a bad T or V;
/// an ill-conditioned problem is reported by conditioning kIllConditioned and its message.
OptimalSolution solve_optimal_exact(const Pendulum& pendulum, Task task, double V, double T);

/// X(t) = exp(A t) X0 for 0 <= t <= T.
CostateVector optimal_state_at(const OptimalSolution& solution, double t);

/// Exact cost of Eq. (8), (1/2) X0^T [int_0^T exp(A^T s) Q exp(A s) ds] X0 with
/// Q = diag(1, 1, 0, 0, 0, 0) + c^T c, the integral by Van Loan's block-matrix exponential.
double optimal_cost(const OptimalSolution& solution);

/// RK45 tolerances for shooting the BVP (13): rtol = 1e-11, atol = 1e-12 (states and costates are
/// O(1) or smaller), so the terminal residual is about 1e-10.
numerics::Rk45Options optimal_shooting_rk45_options();

/// The BVP (13) solved by shooting and its convergence report.
struct OptimalShooting {
  OptimalSolution solution;  ///< initial = [y(0), lambda(0) found]; condition number of the Jacobian.
  numerics::ShootingResult<6, 3> report;
  numerics::IntegrationStatus last_integration =
      numerics::IntegrationStatus::kSuccess;  ///< Of the last flow evaluated.
};

/// Solves the BVP (13) with (6) or (7) by shooting(): unknowns lambda(0) (guess 0), flow = liftdyn's
/// RK45 over [0, T], residual y(T) - y_target. Throws like solve_optimal_exact(); numerical failures
/// are in report.status.
OptimalShooting solve_optimal_shooting(const Pendulum& pendulum, Task task, double V, double T,
                                       const numerics::Rk45Options& rk45 = optimal_shooting_rk45_options(),
                                       const numerics::ShootingOptions& options = {});

/// Constants of the printed basis functions of Eqs. (25)-(28), with the corrected a and b.
struct ClosedFormCoefficients {
  double a = 0.0, b = 0.0;  ///< Real and imaginary parts of the eigenvalues +-a +- i b [1/s].
  double alpha = 0.0, beta = 0.0, gamma = 0.0, delta = 0.0, x1 = 0.0, x2 = 0.0;
};

/// a, b, alpha, beta, gamma, delta, x1, x2 below Eq. (28) for `pendulum`.
ClosedFormCoefficients closed_form_coefficients(const Pendulum& pendulum);

/// Basis of the closed form at time t [s]: row 0..3 = psi, psi', v, u of Eqs. (25), (26), (27), (28),
/// column j = the factor of C_{j+1}.
Eigen::Matrix<double, 4, 6> closed_form_basis(const Pendulum& pendulum, const ClosedFormCoefficients& cf,
                                              double t);

/// Integration constants for the task and its conditions: the 6x6 linear system "Eqs. (25)-(27) at
/// t = 0 and at t = T equal the boundary values (6) or (7)". Throws like solve_optimal_exact().
IntegrationConstants integration_constants(const Pendulum& pendulum, Task task, double V, double T);

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::BoundaryConditioning (enum_names.hpp).
template <>
struct EnumNames<crane::BoundaryConditioning> {
  static constexpr const char* kWhat = "boundary conditioning";
  static constexpr std::array kEntries{
      std::pair{crane::BoundaryConditioning::kWellConditioned, "well-conditioned"},
      std::pair{crane::BoundaryConditioning::kIllConditioned, "ill-conditioned"}};
};

}  // namespace liftdyn
