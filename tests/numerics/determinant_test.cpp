#include "liftdyn/numerics/determinant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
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

}  // namespace
}  // namespace liftdyn::numerics
