#pragma once
// Private to src/shiplift/: the eigenvalue bounds of one Schur form of the balanced state matrix B,
// shared by bounded_spectrum() (stability.hpp) and the verdict screen (verdict_screen.hpp), which
// differ only in the Schur form they start from and in the coupling they accept.

#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn::detail {

/// The backward error 14 u ||B||_F [1/s] of a real Schur form of B computed by orthogonal
/// transformations (Golub & Van Loan, 4th ed., Sec. 7.5.6).
double schur_backward_error(const StateMatrix& B);

/// beta_i = b_i (1 + c_i) with b_i = backward_error * kappa_i (`conditions`) and the second-order
/// coupling c_i = sum_{j != i} b_j / |lambda_i - lambda_j| over the finite b_j; infinite where b_i is,
/// or where c_i is not below `coupling_limit` (the discs of a cluster touch, the expansion says nothing).
StateVector second_order_bounds(const ComplexStateVector& lambda, const StateVector& conditions,
                                double backward_error, double coupling_limit);

}  // namespace liftdyn::detail
