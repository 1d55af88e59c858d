#pragma once
/// \file verdict_screen.hpp
/// The fast first stage of spectral_verdict(A) (stability.hpp): the same certification, from a Schur
/// form of our own (numerics/fixed_schur.hpp, no allocation) instead of Eigen::RealSchur, deciding only
/// where its bounds leave a wide margin, so that the full bounded_spectrum() would decide the same way.
///
/// The screen computes what bounded_spectrum() computes before its refinement: the eigenvalues of the
/// balanced matrix B from one real Schur form, each with the bound beta_i = b_i (1 + c_i), b_i = 14 u
/// ||B||_F kappa_i (kappa_i from the Schur form, numerics/schur_conditions.hpp) and c_i = sum_j b_j /
/// |lambda_i - lambda_j|. It answers
///  - kUnstable when some Re(lambda_i) > kScreenMargin beta_i,
///  - kStable when every Re(lambda_i) < -kScreenMargin beta_i,
/// both only where every c_i < kScreenCoupling, and leaves every other case (an eigenvalue within the
/// margin of the axis, a cluster, a QR that did not converge, a non-finite A) to bounded_spectrum().
///
/// Why the verdicts are those of bounded_spectrum(). Both Schur forms are backward stable for B, so to
/// first order each computed eigenvalue lies within b_i of the exact one, the two computed eigenvalues
/// within 2 b_i of each other, and the two computed conditions differ by a relative amount of the order
/// of c_i (the perturbation of an eigenvector by E is ||E|| kappa / gap). With c_i < 1/16 and the margin
/// 4: where the screen says Re(lambda_i) < -4 beta_i, bounded_spectrum() finds Re(lambda_i) < -(4 - 2)
/// beta_i <= -(2 / 1.07) beta_i^full < -beta_i^full (c_i < 1/2 as well, so its bound is finite): the same
/// eigenvalue decided the same way, with no refinement; likewise for Re(lambda_i) > 4 beta_i. The
/// comparison over random and boundary designs is tests/shiplift/verdict_screen_test.cpp.

#include <optional>

#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

/// The factor between an eigenvalue's distance to the imaginary axis and its bound beta_i beyond which
/// the screen decides.
inline constexpr double kScreenMargin = 4.0;
/// The largest second-order coupling c_i with which the screen decides.
inline constexpr double kScreenCoupling = 1.0 / 16.0;

/// kStable or kUnstable where the screen decides (the verdict of spectral_verdict(A)), std::nullopt
/// where it leaves the case to bounded_spectrum() (never kMarginal).
std::optional<Verdict> screened_verdict(const StateMatrix& A);

}  // namespace liftdyn
