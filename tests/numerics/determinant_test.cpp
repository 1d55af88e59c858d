#include "liftdyn/numerics/determinant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>

namespace liftdyn::numerics {
namespace {

TEST(Determinant, MatchesEigenOnARandomMatrix) {
  const Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Random();
  SquareArray<double, 6> a;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a[i][j] = m(i, j);
  EXPECT_NEAR(determinant(a), m.determinant(), 1e-13 * std::abs(m.determinant()) + 1e-15);
  a[2] = a[4];
  EXPECT_NEAR(determinant(a), 0.0, 1e-14);
}

TEST(Determinant, DualGivesJacobisFormulaAndComplexStepAgrees) {
  // d det(M + t E) / dt = det(M) tr(M^-1 E).
  const Eigen::Matrix3d m = (Eigen::Matrix3d() << 4, 1, 2, 0, 3, 1, 1, 1, 5).finished();
  const Eigen::Matrix3d e = (Eigen::Matrix3d() << 0, 1, 0, 2, 0, 0, 0, 0, 1).finished();
  SquareArray<Dual<1>, 3> a;
  SquareArray<std::complex<double>, 3> c;
  const double h = 1e-30;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      a[i][j] = Dual<1>(m(i, j));
      a[i][j].d[0] = e(i, j);
      c[i][j] = {m(i, j), h * e(i, j)};
    }
  }
  const double expected = m.determinant() * (m.inverse() * e).trace();
  const Dual<1> d = determinant(a);
  EXPECT_NEAR(d.v, m.determinant(), 1e-13);
  EXPECT_NEAR(d.d[0], expected, 1e-13 * std::abs(expected));
  EXPECT_NEAR(determinant(c).imag() / h, expected, 1e-13 * std::abs(expected));
}

/// sum_ij C_ij E_ij with C the cofactors of m (Eigen determinants of the minors): d det(m + t E) / dt
/// at t = 0 for any m, singular or not (Jacobi's formula with the adjugate).
double cofactor_derivative(const Eigen::MatrixXd& m, const Eigen::MatrixXd& e) {
  const Eigen::Index n = m.rows();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::MatrixXd minor(n - 1, n - 1);
      for (Eigen::Index r = 0, mr = 0; r < n; ++r) {
        if (r == i) continue;
        for (Eigen::Index c = 0, mc = 0; c < n; ++c) {
          if (c != j) minor(mr, mc++) = m(r, c);
        }
        ++mr;
      }
      sum += ((i + j) % 2 == 0 ? 1.0 : -1.0) * minor.determinant() * e(i, j);
    }
  }
  return sum;
}

TEST(Determinant, SingularMatrixKeepsItsDerivative) {
  // Exactly singular in double: the last pivot is exactly 0 (2 - 2 * 1), a middle column is 0, and a
  // matrix of rank n - 2 (two zero columns), whose adjugate and so derivative is 0.
  const Eigen::MatrixXd last = (Eigen::MatrixXd(2, 2) << 2, 1, 4, 2).finished();
  const Eigen::MatrixXd middle = (Eigen::MatrixXd(3, 3) << 2, 0, 1, 4, 0, 3, 1, 0, 5).finished();
  const Eigen::MatrixXd rank2 =
      (Eigen::MatrixXd(4, 4) << 1, 0, 2, 0, 3, 0, 1, 0, 2, 0, 7, 0, 5, 0, 1, 0).finished();
  for (const Eigen::MatrixXd& m : {last, middle, rank2}) {
    const Eigen::Index n = m.rows();
    Eigen::MatrixXd e(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) e(i, j) = 1.0 + static_cast<double>((3 * i + 5 * j) % 7);
    const double expected = cofactor_derivative(m, e);
    if (n < 4) {
      EXPECT_NE(expected, 0.0) << m;  // rank n - 1: the adjugate is not 0
    }
    SquareArray<Dual<1>, 4> a{};
    SquareArray<std::complex<double>, 4> c{};
    const double h = 1e-30;
    for (Eigen::Index i = 0; i < 4; ++i) {  // the unused rows and columns make an identity block
      a[i][i] = Dual<1>(1.0);
      c[i][i] = 1.0;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        a[i][j] = Dual<1>(m(i, j));
        a[i][j].d[0] = e(i, j);
        c[i][j] = {m(i, j), h * e(i, j)};
      }
    }
    const Dual<1> d = determinant(a);
    EXPECT_EQ(d.v, 0.0) << m;
    EXPECT_NEAR(d.d[0], expected, 1e-13 * std::max(1.0, std::abs(expected))) << m;
    EXPECT_NEAR(determinant(c).imag() / h, expected, 1e-13 * std::max(1.0, std::abs(expected))) << m;
    SquareArray<double, 4> v{};
    for (Eigen::Index i = 0; i < 4; ++i)
      for (Eigen::Index j = 0; j < 4; ++j) v[i][j] = a[i][j].v;
    EXPECT_EQ(determinant(v), 0.0) << m;
  }
}

}  // namespace
}  // namespace liftdyn::numerics
