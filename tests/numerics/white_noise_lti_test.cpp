#include "liftdyn/numerics/white_noise_lti.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace liftdyn::numerics {
namespace {

/// A random stable matrix with complex and real eigenvalues: V diag-blocks V^-1, the blocks
/// [[-s, w], [-w, -s]] and [-s], s in (0.05, 3), w in (0.1, 20).
Eigen::MatrixXd stable_matrix(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> s(0.05, 3.0), w(0.1, 20.0), v(-1.0, 1.0);
  Eigen::MatrixXd blocks = Eigen::MatrixXd::Zero(n, n);
  int i = 0;
  for (; i + 1 < n; i += 2) {
    const double decay = s(rng), freq = w(rng);
    blocks(i, i) = blocks(i + 1, i + 1) = -decay;
    blocks(i, i + 1) = freq;
    blocks(i + 1, i) = -freq;
  }
  if (i < n) blocks(i, i) = -s(rng);
  Eigen::MatrixXd V = Eigen::MatrixXd::Identity(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) V(r, c) += 0.4 * v(rng);
  return V * blocks * V.inverse();
}

Eigen::MatrixXd random_covariance(int n, std::mt19937& rng) {
  std::normal_distribution<double> z;
  Eigen::MatrixXd G(n, 2);
  for (int r = 0; r < n; ++r) G(r, 0) = z(rng), G(r, 1) = z(rng);
  return G * G.transpose();
}

TEST(WhiteNoiseLti, LyapunovSolutionIsTheKroneckerSolutionAndHasASmallResidual) {
  std::mt19937 rng(11);
  for (int n : {1, 2, 3, 5, 8, 16, 18}) {
    const Eigen::MatrixXd F = stable_matrix(n, rng), Q = random_covariance(n, rng);
    const Eigen::MatrixXd P = solve_lyapunov(F, Q);
    const Eigen::MatrixXd residual = F * P + P * F.transpose() + Q;
    EXPECT_LT(residual.norm(), 1e-11 * (F.norm() * P.norm() + Q.norm())) << n;
    EXPECT_EQ(P, P.transpose());
    // (I (x) F + F (x) I) vec P = -vec Q, solved densely.
    const int m = n * n;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m, m);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        K.block(a * n, a * n, n, n) += (a == b) ? F : Eigen::MatrixXd::Zero(n, n);
        K.block(a * n, b * n, n, n).diagonal().array() += F(a, b);
      }
    const Eigen::VectorXd vecP = K.partialPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(Q.data(), m));
    const Eigen::MatrixXd kron = Eigen::Map<const Eigen::MatrixXd>(vecP.data(), n, n);
    EXPECT_LT((P - kron).norm(), 1e-10 * P.norm()) << n;
  }
}

TEST(WhiteNoiseLti, VanLoanStepIsTheQuadratureAndKeepsTheStationaryCovariance) {
  std::mt19937 rng(5);
  for (int n : {2, 4, 6}) {
    const Eigen::MatrixXd F = stable_matrix(n, rng), Q = random_covariance(n, rng);
    const double h = 0.07;
    const WhiteNoiseStep step = white_noise_step(F, Q, h);
    EXPECT_LT((step.phi - (F * h).exp()).norm(), 1e-13 * step.phi.norm());
    // Simpson's rule for int_0^h exp(F s) Q exp(F' s) ds on 400 panels.
    constexpr int N = 400;
    Eigen::MatrixXd integral = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k <= N; ++k) {
      const double s = h * k / N, w = (k == 0 || k == N) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      const Eigen::MatrixXd E = (F * s).exp();
      integral += (w * h / (3.0 * N)) * E * Q * E.transpose();
    }
    EXPECT_LT((step.covariance - integral).norm(), 1e-9 * integral.norm()) << n;
    // The stationary covariance is a fixed point of the discrete step: P = phi P phi' + Q_h.
    const Eigen::MatrixXd P = solve_lyapunov(F, Q);
    EXPECT_LT((step.phi * P * step.phi.transpose() + step.covariance - P).norm(), 1e-11 * P.norm()) << n;
  }
}

TEST(WhiteNoiseLti, BadArgumentsThrow) {
  EXPECT_THROW(solve_lyapunov(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(white_noise_step(-Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2), 0.0),
               std::invalid_argument);
  // F = diag(1, -1): eigenvalues summing to zero, no unique solution.
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(2, 2);
  F(0, 0) = 1.0;
  F(1, 1) = -1.0;
  EXPECT_THROW(solve_lyapunov(F, Eigen::MatrixXd::Identity(2, 2)), std::domain_error);
}

}  // namespace
}  // namespace liftdyn::numerics
