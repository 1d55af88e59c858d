#pragma once
/// \file optimal_arcs.hpp
/// Exact flow of the bounded state-costate system of optimal_control.hpp for paper 2's linear,
/// constant-length model. With w = lambda3 - lambda2 / L (the unbounded law, Eq. 12) and
/// u = sat(w) = clamp(w, -u_max, u_max), the system X = [psi, psi', v, lambda1, lambda2, lambda3] is
/// linear on every arc:
///   free arc (|w| < u_max):             X' = A X,               A of Eq. (13);
///   saturated arc (u = s u_max, s = +-1): X' = A0 X + s u_max b,  A0 = A - b c, b = [0, -1/L, 1, 0, 0, 0]^T,
/// with c the control row of Eq. (12) (A0 is Eq. (13) with u = 0 in the state equations; the costate
/// equations (10) do not contain u). The flow runs over a uniform grid of steps h with
/// ||A h||_inf, ||A0 h||_inf <= 1/4, using the exact step matrices exp(M h) of the augmented system
/// [X, 1]' = M [X, 1]; on each step w is known as its Taylor polynomial of degree kArcTaylorDegree
/// (truncation error below 1e-17 relative), so a switching time (w crossing +-u_max) is a root of a
/// polynomial, found by Brent's method, and the step is split there by the same Taylor series. Since u
/// is continuous at a switch (both laws give u = s u_max there), the flow's sensitivity dX(T)/dX(0) is
/// the product of the arcs' transition matrices (the saltation matrix is the identity): the shooting
/// Jacobian is exact. The cost (8) is the exact integral of the squared Taylor polynomials of psi, psi'
/// and u over every step.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/numerics/integration_summary.hpp"

namespace liftdyn::crane {

/// Degree of the Taylor polynomials of a step (||M tau|| <= 1/4: the next term is below 2e-18).
inline constexpr int kArcTaylorDegree = 14;
/// Largest number of switches of one flow (more: the flow fails with kMaxSteps).
inline constexpr int kMaxArcSwitches = 64;
/// Largest number of grid steps (T ||A|| / (1/4), more: the flow fails with kMaxSteps).
inline constexpr long kMaxArcSteps = 1000000;

/// Outcome of ArcPropagator::flow().
struct ArcFlow {
  numerics::IntegrationStatus status = numerics::IntegrationStatus::kSuccess;
  CostateVector X_end = CostateVector::Zero();  ///< X(T).
  /// dX(T) / dlambda(0), the sensitivity to the initial costates.
  Eigen::Matrix<double, 6, 3> dX_dlambda0 = Eigen::Matrix<double, 6, 3>::Zero();
  int switches = 0;                                       ///< Number of switching times found.
  std::array<double, kMaxArcSwitches> switching_times{};  ///< Times [s] where u enters or leaves +-u_max.
  double cost = 0.0;                                      ///< Eq. (8) [-] (only when asked for).
  double u_peak = 0.0;  ///< max |u| over [0, T] [m/s^2] (only when asked for).
};

/// The exact flow of the (bounded) state-costate system for one pendulum and manoeuvre time.
class ArcPropagator {
 public:
  /// Precomputes the grid (T [s] > 0) and the arcs' step matrices and Taylor rows for u_max = 1.
  ArcPropagator(const Pendulum& pendulum, double T);

  /// Flows X0 = [y(0), lambda(0)] over [0, T] under u = sat(w) (no bound: u = w, one free arc);
  /// with_cost_and_peak also integrates the cost (8) and the peak |u|. No heap allocation.
  ArcFlow flow(const CostateVector& X0, std::optional<double> u_max, bool with_cost_and_peak) const;

 private:
  using Matrix7 = Eigen::Matrix<double, 7, 7>;
  using Rows = Eigen::Matrix<double, kArcTaylorDegree + 1, 7>;
  /// One kind of arc: the augmented matrix M, its step matrix exp(M h), and the rows giving the
  /// Taylor coefficients of w, psi and psi' at the start of a step (row k: e^T M^k / k!).
  struct Arc {
    Matrix7 M;
    Matrix7 step;
    Rows w;
    Rows psi;
    Rows psi_dot;
  };
  Arc make_arc(const Matrix7& M, double h) const;
  /// The saturated arc for u = u_s: the affine last columns of the unit arc scaled by u_s.
  Arc saturated(double u_s) const;

  double T_ = 0.0;
  ControlRow free_row_;  ///< c of Eq. (12): w = c X.
  double h_ = 0.0;
  long steps_ = 0;
  Arc free_;
  Arc unit_;  ///< Saturated at u = +1 m/s^2.
};

}  // namespace liftdyn::crane
