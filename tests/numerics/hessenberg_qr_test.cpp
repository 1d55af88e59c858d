#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "liftdyn/numerics/hessenberg_qr-inl.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "support/test_utils.hpp"

namespace liftdyn::numerics {
namespace {

/// Both algorithms are backward stable; eigenvalues of a balanced matrix agree to a few hundred ulps
/// of the matrix norm (multiple eigenvalues excepted, none in these matrices).
constexpr double kAgreement = 1e-10;

void expect_same_spectrum(const StateMatrix& A) {
  ComplexStateVector ours;
  ASSERT_TRUE(hessenberg_qr_eigenvalues(A, ours));
  const ComplexStateVector reference = Eigen::EigenSolver<StateMatrix>(A, false).eigenvalues();
  const double scale = std::max(1.0, A.norm());
  std::vector<bool> used(kNumStates, false);
  for (int i = 0; i < kNumStates; ++i) {
    int best = -1;
    for (int j = 0; j < kNumStates; ++j) {
      if (!used[j] && (best < 0 || std::abs(reference(j) - ours(i)) < std::abs(reference(best) - ours(i))))
        best = j;
    }
    used[best] = true;
    EXPECT_LT(std::abs(reference(best) - ours(i)), kAgreement * scale)
        << ours(i) << " vs " << reference(best);
  }
}

TEST(HessenbergQr, MatchesEigenOnTheLiftAtManyDistances) {
  const LiftParameters p = test::goupitan();
  for (double a : {3.0, 10.0, 17.0, 18.0225, 25.0, 36.2, 100.0, 900.0}) {
    expect_same_spectrum(balance(state_matrix(p, a)));
    expect_same_spectrum(balance(state_matrix(p.undamped(), a)));
  }
}

TEST(HessenbergQr, MatchesEigenOnSeededRandomMatrices) {
  std::mt19937 rng(7);  // fixed seed
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    StateMatrix A;
    for (int i = 0; i < kNumStates; ++i) {
      for (int j = 0; j < kNumStates; ++j) A(i, j) = normal(rng);
    }
    expect_same_spectrum(A);
  }
}

TEST(HessenbergQr, ExactOnATriangularMatrixWithKnownEigenvalues) {
  StateMatrix A = StateMatrix::Zero();
  for (int i = 0; i < kNumStates; ++i) {
    A(i, i) = i - 6.5;
    for (int j = i + 1; j < kNumStates; ++j) A(i, j) = 0.1 * (i + j);
  }
  ComplexStateVector lambda;
  ASSERT_TRUE(hessenberg_qr_eigenvalues(A, lambda));
  std::vector<double> re;
  for (int i = 0; i < kNumStates; ++i) {
    EXPECT_EQ(lambda(i).imag(), 0.0);
    re.push_back(lambda(i).real());
  }
  std::sort(re.begin(), re.end());
  for (int i = 0; i < kNumStates; ++i) EXPECT_NEAR(re[i], i - 6.5, 1e-12);
}

}  // namespace
}  // namespace liftdyn::numerics
