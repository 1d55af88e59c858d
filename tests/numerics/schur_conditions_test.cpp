// Tests of the eigenvalue condition numbers from a real Schur form
// (include/liftdyn/numerics/schur_conditions.hpp).
#include "liftdyn/numerics/schur_conditions.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>

namespace liftdyn::numerics {
namespace {

using Complex = std::complex<double>;

TEST(SchurConditions, TriangularTwoByTwoHasTheClosedForm) {
  // T = [1 t; 0 2]: x1 = (1, 0), y1 = (1, -t) for lambda = 1, so kappa = sqrt(1 + t^2); the same for 2.
  const double t = 3.0;
  Eigen::Matrix2d T;
  T << 1.0, t, 0.0, 2.0;
  const SchurConditions<2> c = schur_conditions<2>(T);
  EXPECT_EQ(c.eigenvalues(0), Complex(1.0));
  EXPECT_EQ(c.eigenvalues(1), Complex(2.0));
  EXPECT_NEAR(c.conditions(0), std::sqrt(1.0 + t * t), 1e-14);
  EXPECT_NEAR(c.conditions(1), std::sqrt(1.0 + t * t), 1e-14);
}

TEST(SchurConditions, ADefectiveEigenvalueIsInfinitelyIllConditioned) {
  Eigen::Matrix2d T;
  T << 1.0, 1.0, 0.0, 1.0;
  const SchurConditions<2> c = schur_conditions<2>(T);
  EXPECT_TRUE(std::isinf(c.conditions(0)));
  EXPECT_TRUE(std::isinf(c.conditions(1)));
}

TEST(SchurConditions, ANormalMatrixHasConditionOne) {
  // A rotation-dilation block and a real eigenvalue: normal, every kappa = 1.
  Eigen::Matrix3d A;
  A << -0.1, 2.0, 0.0, -2.0, -0.1, 0.0, 0.0, 0.0, -3.0;
  bool converged = false;
  const SchurConditions<3> c = eigenvalue_conditions<3>(A, converged);
  ASSERT_TRUE(converged);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.conditions(i), 1.0, 1e-13) << i;
}

/// kappa_i from the eigenvector matrix V and its inverse (rows: left eigenvectors), matched by value.
template <int N>
void expect_equal_to_eigenvector_conditions(const Eigen::Matrix<double, N, N>& A) {
  using ComplexMatrix = Eigen::Matrix<Complex, N, N>;
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(A, true);
  const ComplexMatrix V = solver.eigenvectors();
  const ComplexMatrix W = V.inverse();
  bool converged = false;
  const SchurConditions<N> c = eigenvalue_conditions<N>(A, converged);
  ASSERT_TRUE(converged);
  for (int i = 0; i < N; ++i) {
    int best = 0;
    for (int j = 1; j < N; ++j)
      if (std::abs(solver.eigenvalues()(j) - c.eigenvalues(i)) <
          std::abs(solver.eigenvalues()(best) - c.eigenvalues(i)))
        best = j;
    EXPECT_NEAR(std::abs(solver.eigenvalues()(best) - c.eigenvalues(i)), 0.0, 1e-10 * A.norm());
    const double expected = V.col(best).norm() * W.row(best).norm();
    EXPECT_NEAR(c.conditions(i), expected, 1e-7 * expected) << "eigenvalue " << c.eigenvalues(i);
    EXPECT_GE(c.conditions(i), 1.0 - 1e-12);
  }
}

TEST(SchurConditions, EqualTheConditionsFromTheEigenvectorMatrixOnRandomMatrices) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 14, 14> A;
    for (int i = 0; i < 14; ++i)
      for (int j = 0; j < 14; ++j) A(i, j) = normal(rng) * (j > i ? 1.0 + trial : 1.0);  // non-normal
    SCOPED_TRACE(trial);
    expect_equal_to_eigenvector_conditions<14>(A);
  }
}

// pairs_once: the second eigenvalue of each complex pair takes the first's condition, which must equal
// the one its own substitution gives (conjugate eigenvectors), and the real eigenvalues keep theirs.
TEST(SchurConditions, PairsOnceGivesEachPartnerTheSameCondition) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  int pairs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 14, 14> A;
    for (int i = 0; i < 14; ++i)
      for (int j = 0; j < 14; ++j) A(i, j) = normal(rng) * (j > i ? 1.0 + trial : 1.0);
    const Eigen::RealSchur<Eigen::Matrix<double, 14, 14>> schur(A, false);
    const SchurConditions<14> full = schur_conditions<14>(schur.matrixT());
    const SchurConditions<14> once = schur_conditions<14>(schur.matrixT(), /*pairs_once=*/true);
    EXPECT_EQ(once.eigenvalues, full.eigenvalues);
    for (int i = 0; i < 14; ++i) {
      EXPECT_NEAR(once.conditions(i), full.conditions(i), 1e-9 * full.conditions(i)) << trial << " " << i;
      if (i > 0 && once.eigenvalues(i) == std::conj(once.eigenvalues(i - 1)) &&
          once.eigenvalues(i).imag() != 0) {
        EXPECT_EQ(once.conditions(i), once.conditions(i - 1));
        ++pairs;
      }
    }
  }
  EXPECT_GT(pairs, 20);
}

}  // namespace
}  // namespace liftdyn::numerics
