#include "liftdyn/numerics/white_noise_lti.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "internal/argument_checks.hpp"

namespace liftdyn::numerics {
namespace {

void require_sizes(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q) {
  if (F.rows() != F.cols() || Q.rows() != F.rows() || Q.cols() != F.rows())
    throw std::invalid_argument(fmt::format("F must be square and Q of its size, got F {} x {} and Q {} x {}",
                                            F.rows(), F.cols(), Q.rows(), Q.cols()));
}

/// The eigenvalues of the quasi-triangular T, from its 1 x 1 and 2 x 2 diagonal blocks.
std::vector<std::complex<double>> schur_eigenvalues(const Eigen::MatrixXd& T) {
  std::vector<std::complex<double>> lambda;
  for (Eigen::Index i = 0; i < T.rows();) {
    if (i + 1 < T.rows() && T(i + 1, i) != 0.0) {
      const double mean = 0.5 * (T(i, i) + T(i + 1, i + 1)), half = 0.5 * (T(i, i) - T(i + 1, i + 1));
      const std::complex<double> root =
          std::sqrt(std::complex<double>(half * half + T(i, i + 1) * T(i + 1, i)));
      lambda.push_back(mean + root);
      lambda.push_back(mean - root);
      i += 2;
    } else {
      lambda.emplace_back(T(i, i));
      ++i;
    }
  }
  return lambda;
}

/// Throws std::domain_error when two eigenvalues of F sum to zero (to rounding, 1e-13 of the largest
/// |lambda|): then T Y + Y T' = R is singular.
void require_unique_solution(const Eigen::MatrixXd& T) {
  const std::vector<std::complex<double>> lambda = schur_eigenvalues(T);
  double largest = 0.0;
  for (const auto& l : lambda) largest = std::max(largest, std::abs(l));
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    for (std::size_t j = i; j < lambda.size(); ++j) {
      if (std::abs(lambda[i] + lambda[j]) <= 1e-13 * largest)
        throw std::domain_error(
            fmt::format("solve_lyapunov: the eigenvalues {} and {} of F sum to zero (no unique solution)",
                        lambda[i].real(), lambda[j].real()));
    }
  }
}

}  // namespace

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q) {
  require_sizes(F, Q);
  const Eigen::Index n = F.rows();
  if (n == 0) return Eigen::MatrixXd(0, 0);
  // F = U T U' with T upper quasi-triangular: T Y + Y T' = -U' Q U =: R, P = U Y U'. Column block J
  // of Y T' is sum_{K >= J} Y_K T_JK', so the blocks are solved from the last: T Y_J + Y_J T_JJ' =
  // R_J - sum_{K > J} Y_K T_JK' (a 1 x 1 T_JJ: one shifted solve; 2 x 2: a Kronecker system of 2n).
  const Eigen::RealSchur<Eigen::MatrixXd> schur(F);
  if (schur.info() != Eigen::Success) throw std::domain_error("solve_lyapunov: the real Schur form failed");
  const Eigen::MatrixXd& T = schur.matrixT();
  const Eigen::MatrixXd& U = schur.matrixU();
  require_unique_solution(T);
  const Eigen::MatrixXd R = -(U.transpose() * Q * U);
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index j = n;
  while (j > 0) {
    const Eigen::Index size = (j >= 2 && T(j - 1, j - 2) != 0.0) ? 2 : 1;
    const Eigen::Index J = j - size;
    Eigen::MatrixXd rhs = R.middleCols(J, size);
    if (j < n) rhs.noalias() -= Y.rightCols(n - j) * T.block(J, j, size, n - j).transpose();
    if (size == 1) {
      const Eigen::MatrixXd shifted = T + T(J, J) * Eigen::MatrixXd::Identity(n, n);
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(shifted);
      Y.col(J) = lu.solve(rhs);
    } else {
      // vec(T Y_J + Y_J S') = (I2 (x) T + S (x) I_n) vec(Y_J), S = T_JJ.
      const Eigen::Matrix2d S = T.block<2, 2>(J, J);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
      for (int a = 0; a < 2; ++a) {
        K.block(a * n, a * n, n, n) = T;
        for (int c = 0; c < 2; ++c) K.block(a * n, c * n, n, n).diagonal().array() += S(a, c);
      }
      Eigen::VectorXd v(2 * n);
      v << rhs.col(0), rhs.col(1);
      const Eigen::VectorXd solved = K.partialPivLu().solve(v);
      Y.col(J) = solved.head(n);
      Y.col(J + 1) = solved.tail(n);
    }
    j = J;
  }
  const Eigen::MatrixXd P = U * Y * U.transpose();
  return 0.5 * (P + P.transpose());
}

WhiteNoiseStep white_noise_step(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q, double h) {
  require_sizes(F, Q);
  detail::require_positive("h", h);
  const Eigen::Index n = F.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = -F * h;
  M.topRightCorner(n, n) = Q * h;
  M.bottomRightCorner(n, n) = F.transpose() * h;
  const Eigen::MatrixXd E = M.exp();
  WhiteNoiseStep step;
  step.phi = E.bottomRightCorner(n, n).transpose();
  const Eigen::MatrixXd covariance = step.phi * E.topRightCorner(n, n);
  step.covariance = 0.5 * (covariance + covariance.transpose());
  return step;
}

}  // namespace liftdyn::numerics
