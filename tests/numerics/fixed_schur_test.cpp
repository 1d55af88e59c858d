// Tests of the fixed-size real Schur form (include/liftdyn/numerics/fixed_schur.hpp): its eigenvalues
// against Eigen's QR, the invariants of an orthogonal similarity (trace, Frobenius norm), the shape of T
// (quasi-triangular, 2x2 blocks only for complex pairs), and condition numbers against Eigen's Schur form.
#include "liftdyn/numerics/fixed_schur.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <vector>

#include "liftdyn/numerics/schur_conditions.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "support/test_utils.hpp"

namespace liftdyn::numerics {
namespace {

using Complex = std::complex<double>;

/// T is quasi-upper-triangular: zeros below the subdiagonal, no two consecutive nonzero subdiagonal
/// entries, and every 2x2 block has a complex pair (a real pair is split).
template <int N>
void expect_real_schur_shape(const Eigen::Matrix<double, N, N>& T) {
  for (int j = 0; j < N; ++j)
    for (int i = j + 2; i < N; ++i) EXPECT_EQ(T(i, j), 0.0) << i << "," << j;
  for (int k = 0; k + 1 < N; ++k) {
    if (T(k + 1, k) == 0.0) continue;
    if (k + 2 < N) {
      EXPECT_EQ(T(k + 2, k + 1), 0.0) << k;
    }
    const double p = 0.5 * (T(k, k) - T(k + 1, k + 1));
    EXPECT_LT(p * p + T(k + 1, k) * T(k, k + 1), 0.0) << "a real pair left in a 2x2 block at " << k;
  }
}

/// The eigenvalues of T (N x N) matched one to one with Eigen's eigenvalues of A: each within tol.
template <int N>
void expect_same_eigenvalues(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, N>& T,
                             double tol) {
  const auto ours = schur_conditions<N>(T).eigenvalues;
  const auto reference = Eigen::EigenSolver<Eigen::Matrix<double, N, N>>(A, false).eigenvalues();
  std::vector<bool> used(N, false);
  for (int i = 0; i < N; ++i) {
    int best = -1;
    for (int j = 0; j < N; ++j)
      if (!used[j] && (best < 0 || std::abs(reference(j) - ours(i)) < std::abs(reference(best) - ours(i))))
        best = j;
    used[best] = true;
    EXPECT_LT(std::abs(reference(best) - ours(i)), tol) << ours(i) << " vs " << reference(best);
  }
}

/// The invariants of an orthogonal similarity: trace and Frobenius norm, to rounding.
template <int N>
void expect_orthogonal_invariants(const Eigen::Matrix<double, N, N>& A,
                                  const Eigen::Matrix<double, N, N>& T) {
  const double scale = A.norm();
  EXPECT_NEAR(T.trace(), A.trace(), 1e-13 * N * scale);
  EXPECT_NEAR(T.norm(), A.norm(), 1e-13 * N * scale);
}

TEST(FixedSchur, MatchesEigenOnSeededRandomMatricesOfSeveralSizes) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  auto check = [&](auto zero) {
    constexpr int N = decltype(zero)::RowsAtCompileTime;
    for (int trial = 0; trial < 40; ++trial) {
      Eigen::Matrix<double, N, N> A;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) A(i, j) = normal(rng);
      Eigen::Matrix<double, N, N> T = A;
      ASSERT_TRUE(real_schur_form<N>(T));
      expect_real_schur_shape<N>(T);
      expect_orthogonal_invariants<N>(A, T);
      expect_same_eigenvalues<N>(A, T, 1e-10 * A.norm());
    }
  };
  check(Eigen::Matrix<double, 3, 3>());
  check(Eigen::Matrix<double, 5, 5>());
  check(Eigen::Matrix<double, 8, 8>());
  check(Eigen::Matrix<double, 14, 14>());
}

TEST(FixedSchur, MatchesEigenOnTheLiftAndTheConditionsAgree) {
  const LiftParameters p = test::goupitan();
  for (double a : {3.0, 10.0, 17.0, 18.0225, 25.0, 36.2, 100.0, 900.0}) {
    for (const LiftParameters& q : {p, p.undamped()}) {
      const StateMatrix B = balance(state_matrix(q, a));
      StateMatrix T = B;
      ASSERT_TRUE(real_schur_form<kNumStates>(T));
      expect_real_schur_shape<kNumStates>(T);
      expect_orthogonal_invariants<kNumStates>(B, T);
      expect_same_eigenvalues<kNumStates>(B, T, 1e-10 * B.norm());
      // kappa_i is a property of B: the same from either Schur form (to the eigenvectors' rounding).
      bool converged = false;
      const auto eigen = eigenvalue_conditions<kNumStates>(B, converged);
      ASSERT_TRUE(converged);
      const auto ours = schur_conditions<kNumStates>(T);
      for (int i = 0; i < kNumStates; ++i) {
        int best = 0;
        for (int j = 1; j < kNumStates; ++j)
          if (std::abs(eigen.eigenvalues(j) - ours.eigenvalues(i)) <
              std::abs(eigen.eigenvalues(best) - ours.eigenvalues(i)))
            best = j;
        EXPECT_TRUE(test::RelNear(ours.conditions(i), eigen.conditions(best), 1e-6)) << "a = " << a;
      }
    }
  }
}

TEST(FixedSchur, ExactOnTriangularAndZeroMatrices) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> T = A;
  ASSERT_TRUE(real_schur_form<6>(T));
  EXPECT_EQ(T, A);
  for (int i = 0; i < 6; ++i) {
    A(i, i) = i - 2.5;
    for (int j = i + 1; j < 6; ++j) A(i, j) = 0.25 * (i + j);
  }
  T = A;
  ASSERT_TRUE(real_schur_form<6>(T));
  EXPECT_EQ(T, A);  // already triangular: every reflector is the identity
}

TEST(FixedSchur, ConvergesOnAJordanBlockAndARotation) {
  // A 5x5 Jordan block (eigenvalue 2, defective) and a rotation by 90 degrees with a shift (+-i + 1).
  Eigen::Matrix<double, 5, 5> J = 2.0 * Eigen::Matrix<double, 5, 5>::Identity();
  for (int i = 0; i + 1 < 5; ++i) J(i, i + 1) = 1.0;
  Eigen::Matrix<double, 5, 5> T = J;
  ASSERT_TRUE(real_schur_form<5>(T));
  EXPECT_NEAR(T.trace(), 10.0, 1e-12);
  Eigen::Matrix<double, 4, 4> R = Eigen::Matrix<double, 4, 4>::Zero();
  R(0, 1) = R(2, 3) = -1.0;
  R(1, 0) = R(3, 2) = 1.0;
  R += Eigen::Matrix<double, 4, 4>::Identity();
  Eigen::Matrix<double, 4, 4> S = R;
  ASSERT_TRUE(real_schur_form<4>(S));
  expect_real_schur_shape<4>(S);
  for (const Complex l : schur_conditions<4>(S).eigenvalues) {
    EXPECT_NEAR(l.real(), 1.0, 1e-14);
    EXPECT_NEAR(std::abs(l.imag()), 1.0, 1e-14);
  }
}

}  // namespace
}  // namespace liftdyn::numerics
