#pragma once
/// \file white_noise_lti.hpp
/// Covariances of a linear system driven by white noise, z' = F z + G w with E[w(t) w(s)'] = W delta(t -
/// s): the stationary covariance P, the solution of the Lyapunov equation F P + P F' + G W G' = 0, by
/// the Bartels-Stewart algorithm on the real Schur form (Bartels & Stewart, CACM 15, 1972), and the
/// exact discretisation over a step h, z_{k+1} = exp(F h) z_k + e_k with E[e_k e_k'] = Q_h = int_0^h
/// exp(F s) G W G' exp(F' s) ds, by Van Loan's block exponential (IEEE TAC 23, 1978).

#include <Eigen/Core>

namespace liftdyn::numerics {

/// The solution P of F P + P F' + Q = 0 (Q symmetric), returned symmetric. Unique when no two
/// eigenvalues of F sum to zero; for a stable F (every Re lambda < 0) P = int_0^inf exp(F s) Q
/// exp(F' s) ds. The caller checks stability; two eigenvalues summing to 0 (to 1e-13 of the largest
/// |lambda|) throw std::domain_error.
/// Throws std::invalid_argument unless F is square and Q of its size.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q);

/// The exact one-step transition of z' = F z + G w: phi = exp(F h) and the covariance Q_h of the noise
/// gathered over the step.
struct WhiteNoiseStep {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd covariance;
};

/// Van Loan: exp([[-F, Q], [0, F']] h) = [[., M12], [0, M22]], phi = M22', Q_h = phi M12 (symmetrised),
/// with Q = G W G'. Throws std::invalid_argument for h not finite and > 0 or mismatched sizes.
WhiteNoiseStep white_noise_step(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q, double h);

}  // namespace liftdyn::numerics
