// Tests of certified_definiteness() (include/liftdyn/numerics/certified_definiteness.hpp) on matrices
// whose inertia is known exactly: X = L D L^T with small-integer L and D is exact in double, and by
// Sylvester's law of inertia X has as many negative eigenvalues as D has negative entries. Widely
// scaled (by powers of two, exact), nearly singular and uncertain versions check that it proves what is
// true, says nothing where the bounds or the rounding leave the sign open, and never the wrong answer.
#include "liftdyn/numerics/certified_definiteness.hpp"

#include <gtest/gtest.h>

#include <random>

namespace liftdyn::numerics {
namespace {

constexpr int kN = 7;
using Matrix = Eigen::Matrix<double, kN, kN>;
using Vector = Eigen::Matrix<double, kN, 1>;

/// L D L^T with L unit lower triangular of integers in [-3, 3]: exact in double.
Matrix ldlt_product(std::mt19937_64& rng, const Vector& d) {
  std::uniform_int_distribution<int> entry(-3, 3);
  Matrix L = Matrix::Identity();
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < i; ++j) L(i, j) = entry(rng);
  }
  return L * d.asDiagonal() * L.transpose();
}

/// The same matrix congruent under a diagonal of powers of two between 2^-40 and 2^40 (exact).
Matrix widely_scaled(std::mt19937_64& rng, const Matrix& X) {
  std::uniform_int_distribution<int> exponent(-40, 40);
  Vector g;
  for (int i = 0; i < kN; ++i) g(i) = std::ldexp(1.0, exponent(rng));
  return g.asDiagonal() * X * g.asDiagonal();
}

TEST(CertifiedDefiniteness, ProvesTheKnownInertia) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> magnitude(1, 9), negatives(0, kN);
  int indefinite = 0, definite = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Vector d;
    for (int i = 0; i < kN; ++i) d(i) = magnitude(rng);
    const int n = trial % 2 == 0 ? 0 : 1 + negatives(rng) % kN;
    for (int i = 0; i < n; ++i) d((trial + 3 * i) % kN) *= -1.0;
    const int count = static_cast<int>((d.array() < 0.0).count());
    Matrix X = ldlt_product(rng, d);
    if (trial % 3 == 0) X = widely_scaled(rng, X);
    const Definiteness got = certified_definiteness<kN>(X, Matrix::Zero());
    if (count == 0) {
      EXPECT_EQ(got, Definiteness::kPositiveDefinite) << "trial " << trial;
      ++definite;
    } else {
      EXPECT_EQ(got, Definiteness::kIndefinite) << "trial " << trial << ", " << count << " negative";
      ++indefinite;
    }
  }
  EXPECT_GT(definite, 100);
  EXPECT_GT(indefinite, 100);
}

TEST(CertifiedDefiniteness, NearlySingularMatricesAreLeftOpen) {
  // D = (1, ..., 1, +-1e-17): the smallest eigenvalue is below the rounding of the factorisation, so
  // neither sign is certain; at +-1e-6 both are.
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    for (double last : {1e-17, -1e-17, 1e-6, -1e-6}) {
      Vector d = Vector::Ones();
      d(kN - 1) = last;
      std::mt19937_64 copy = rng;
      const Matrix X = ldlt_product(copy, d);
      const Definiteness got = certified_definiteness<kN>(X, Matrix::Zero());
      if (std::abs(last) < 1e-10) {
        // X is not exact here (1e-17 is lost beside the integers), so only "no wrong answer" is checked
        // for the positive case: a computed X may be singular or slightly indefinite.
        EXPECT_NE(got, last > 0.0 ? Definiteness::kIndefinite : Definiteness::kPositiveDefinite)
            << "trial " << trial;
      } else {
        EXPECT_EQ(got, last > 0.0 ? Definiteness::kPositiveDefinite : Definiteness::kIndefinite)
            << "trial " << trial;
      }
    }
    ldlt_product(rng, Vector::Ones());
  }
  Matrix singular = Matrix::Ones();  // rank one, eigenvalues 7 and 0
  EXPECT_EQ(certified_definiteness<kN>(singular, Matrix::Zero()), Definiteness::kUnresolved);
}

TEST(CertifiedDefiniteness, TheDataBoundsCount) {
  // diag(1, ..., 1, 1e-3) is positive definite, but not every matrix within 1e-2 of it is; -1e-3 likewise.
  Matrix X = Matrix::Identity();
  X(kN - 1, kN - 1) = 1e-3;
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Zero()), Definiteness::kPositiveDefinite);
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Constant(1e-4 / kN)), Definiteness::kPositiveDefinite);
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Constant(1e-2)), Definiteness::kUnresolved);
  X(kN - 1, kN - 1) = -1e-3;
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Constant(1e-5)), Definiteness::kIndefinite);
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Constant(1e-2)), Definiteness::kUnresolved);
}

TEST(CertifiedDefiniteness, NonFiniteInputIsUnresolved) {
  Matrix X = Matrix::Identity();
  X(2, 3) = X(3, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Zero()), Definiteness::kUnresolved);
  X = Matrix::Identity();
  EXPECT_EQ(certified_definiteness<kN>(X, Matrix::Constant(std::numeric_limits<double>::infinity())),
            Definiteness::kUnresolved);
}

}  // namespace
}  // namespace liftdyn::numerics
