// Tests of the verified eigenvalue discs (include/liftdyn/numerics/eigenvalue_enclosure.hpp): matrices
// built exactly in double as L D L^-1 (L unit lower triangular with entries -1, 0, 1, so L^-1 is an
// integer matrix and every product is exact), whose eigenvalues are therefore known exactly.
#include "liftdyn/numerics/eigenvalue_enclosure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "liftdyn/numerics/schur_conditions.hpp"

namespace liftdyn::numerics {
namespace {

using Complex = std::complex<double>;
constexpr int kN = 8;
using Matrix = Eigen::Matrix<double, kN, kN>;

/// L D L^-1 with a fixed unit lower triangular L of entries in {-1, 0, 1}; D block diagonal (the
/// caller's). Asserts that the product is exact: L^-1 (L D L^-1) L == D to the bit.
Matrix similar(const Matrix& D) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> entry(-1, 1);
  Matrix L = Matrix::Identity();
  for (int i = 1; i < kN; ++i)
    for (int j = 0; j < i; ++j) L(i, j) = entry(rng);
  const Matrix L_inverse = L.inverse().array().round().matrix();  // integer: unit triangular
  EXPECT_EQ(L * L_inverse, Matrix::Identity());
  const Matrix A = L * D * L_inverse;
  EXPECT_EQ(L_inverse * A * L, D);
  return A;
}

/// Diagonal blocks [[a, b], [-b, a]] (eigenvalues a +- i b) for the given (a, b), then real ones.
Matrix blocks(const std::vector<std::pair<double, double>>& pairs, const std::vector<double>& reals) {
  Matrix D = Matrix::Zero();
  int k = 0;
  for (const auto& [a, b] : pairs) {
    D(k, k) = D(k + 1, k + 1) = a;
    D(k, k + 1) = b;
    D(k + 1, k) = -b;
    k += 2;
  }
  for (double r : reals) D(k, k) = r, ++k;
  EXPECT_EQ(k, kN);
  return D;
}

/// The first-order bound of the QR's eigenvalues: 14 u ||A||_F kappa_i, as bounded_spectrum() uses it.
double first_order_bound(const Matrix& A, Complex lambda) {
  bool converged = false;
  const SchurConditions<kN> c = eigenvalue_conditions<kN>(A, converged);
  EXPECT_TRUE(converged);
  int best = 0;
  for (int i = 1; i < kN; ++i)
    if (std::abs(c.eigenvalues(i) - lambda) < std::abs(c.eigenvalues(best) - lambda)) best = i;
  return kN * 0.5 * std::numeric_limits<double>::epsilon() * A.norm() * c.conditions(best);
}

TEST(EigenvalueEnclosure, ContainsTheExactEigenvalueAndDecidesASignTheFirstOrderBoundCannot) {
  // A weakly damped pair Re = -2^-36 beside stiff modes of size 2^10: ||A|| is about 1e4, so the
  // first-order bound 14 u ||A|| kappa exceeds |Re|; the refined disc is some 1e-20 wide.
  const double re = -std::ldexp(1.0, -36);
  const Matrix A = similar(blocks({{re, 1.0}, {-3.0, 1024.0}, {-0.5, 40.0}}, {-2048.0, -0.25}));
  const Eigen::EigenSolver<Matrix> qr(A, false);
  int slow = 0;
  for (int i = 0; i < kN; ++i)
    if (std::abs(qr.eigenvalues()(i) - Complex(re, 1.0)) <
        std::abs(qr.eigenvalues()(slow) - Complex(re, 1.0)))
      slow = i;
  const Complex guess = qr.eigenvalues()(slow);
  ASSERT_GT(first_order_bound(A, guess), std::abs(re));  // the cheap bound leaves the sign open
  const EigenvalueEnclosure e = enclose_eigenvalue<kN>(A, guess);
  ASSERT_TRUE(std::isfinite(e.radius));
  EXPECT_TRUE(e.unique);
  EXPECT_LE(std::abs(e.center - Complex(re, 1.0)), e.radius);  // the exact eigenvalue is inside
  EXPECT_LT(e.radius, 1e-3 * std::abs(re));
  EXPECT_LT(e.center.real() + e.radius, 0.0);  // certified in the left half-plane
}

TEST(EigenvalueEnclosure, EveryEigenvalueOfAWellSeparatedSpectrumIsEnclosed) {
  const std::vector<Complex> exact{{-1.0, 2.0}, {-1.0, -2.0}, {0.5, 3.0},  {0.5, -3.0},
                                   {-7.0, 0.0}, {4.0, 0.0},   {-0.125, 0}, {16.0, 0.0}};
  const Matrix A = similar(blocks({{-1.0, 2.0}, {0.5, 3.0}}, {-7.0, 4.0, -0.125, 16.0}));
  const Eigen::EigenSolver<Matrix> qr(A, false);
  for (int i = 0; i < kN; ++i) {
    const EigenvalueEnclosure e = enclose_eigenvalue<kN>(A, qr.eigenvalues()(i));
    ASSERT_TRUE(std::isfinite(e.radius)) << i;
    double distance = 1e300;
    Complex nearest;
    for (const Complex& z : exact) {
      if (std::abs(e.center - z) < distance) distance = std::abs(e.center - z), nearest = z;
    }
    EXPECT_LE(distance, e.radius) << qr.eigenvalues()(i);
    // The rounding of the centre to double, u (|re| + |im|), plus a proven radius of the order of the
    // extended unit roundoff times kappa ||A|| (1e-30 here).
    const double u = 0.5 * std::numeric_limits<double>::epsilon();
    EXPECT_LT(e.radius, u * (std::abs(nearest.real()) + std::abs(nearest.imag())) * 1.01 + 1e-25) << i;
  }
}

TEST(EigenvalueEnclosure, APureImaginaryPairStaysOnTheAxis) {
  // Re = 0 exactly (an undamped mode): the disc must contain points of both half-planes, whatever the
  // computed centre's real part.
  const Matrix A = similar(blocks({{0.0, 5.0}, {-1.0, 1.0}, {-2.0, 9.0}}, {-1.0, -4.0}));
  const Eigen::EigenSolver<Matrix> qr(A, false);
  for (int i = 0; i < kN; ++i) {
    const Complex l = qr.eigenvalues()(i);
    if (std::abs(std::abs(l.imag()) - 5.0) > 1e-6) continue;
    const EigenvalueEnclosure e = enclose_eigenvalue<kN>(A, l);
    ASSERT_TRUE(std::isfinite(e.radius));
    EXPECT_LE(std::abs(e.center.real()), e.radius);
    EXPECT_LE(std::abs(e.center - Complex(0.0, l.imag() > 0 ? 5.0 : -5.0)), e.radius);
  }
}

TEST(EigenvalueEnclosure, ADefectiveEigenvalueIsNotEnclosed) {
  // A Jordan block of -1 (the Newton matrix is singular there): no verified disc.
  Matrix D = blocks({{-2.0, 1.0}, {-3.0, 2.0}, {-4.0, 3.0}}, {-1.0, -1.0});
  D(6, 7) = 1.0;
  const Matrix A = similar(D);
  const EigenvalueEnclosure e = enclose_eigenvalue<kN>(A, Complex(-1.0, 0.0));
  EXPECT_TRUE(std::isinf(e.radius));
}

TEST(EigenvalueEnclosure, NonFiniteInputGivesNoDisc) {
  Matrix A = Matrix::Identity();
  A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isinf(enclose_eigenvalue<kN>(A, Complex(1.0, 0.0)).radius));
  EXPECT_TRUE(std::isinf(enclose_eigenvalue<kN>(Matrix::Identity(), Complex(std::nan(""), 0.0)).radius));
}

}  // namespace
}  // namespace liftdyn::numerics
