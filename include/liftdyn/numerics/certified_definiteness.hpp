#pragma once
/// \file certified_definiteness.hpp
/// Proven definiteness of a symmetric matrix known only to within entrywise bounds: for a computed
/// symmetric S and a bound matrix R, certified_definiteness() answers
///  - kPositiveDefinite when every symmetric X with |X - S| <= R (entrywise) is positive definite,
///  - kIndefinite when every such X has a negative eigenvalue (a vector v with v^T X v < 0 is exhibited),
///  - kUnresolved otherwise (an eigenvalue within the bounds and the rounding of 0, or non-finite input).
/// Both answers are proofs in floating point, with every rounding error bounded:
///
/// 1. Scaling. H = G S G and R_H = G R G with G = diag(2^-k_i), S_ii 2^-2k_i in [1/2, 2): exact (powers of
///    two), and X is positive definite or has a negative eigenvalue exactly when G X G does.
/// 2. Positive definite (Rump, "Verification of positive definiteness", BIT 46, 2006). If the Cholesky
///    factorisation in floating point of H~ = fl(H - c I) runs to completion (every pivot > 0), its factor
///    F satisfies F^T F = H~ + dH with |dH| <= gamma_(n+1) |F^T| |F| (Demmel; Higham, Accuracy and
///    Stability of Numerical Algorithms, 2nd ed., Thm. 10.3), so ||dH||_2 <= gamma_(n+1) ||F||_F^2 <=
///    gamma_(n+1) / (1 - gamma_(n+1)) tr(H~). Every X' = G X G then is F^T F - dH + (H - c I - H~) + c I +
///    (X' - H), whose smallest eigenvalue is at least c - ||dH||_2 - max_i |H~_ii - (H_ii - c)| -
///    ||R_H||_inf > 0 when c exceeds the three terms: c = gamma_(n+1) / (1 - gamma_(n+1)) tr(H) + u max_i
///    H_ii + ||R_H||_inf, plus n^2 eta for underflow (eta = 2^-1074), rounded up (bound_real.hpp).
/// 3. Indefinite. The LDL^T factorisation of H without pivoting stops at its first negative pivot d_k;
///    v solving L^T v = e_k (v_j = 0 for j > k) has v^T H v = d_k in exact arithmetic. Its form q =
///    v^T X' v is evaluated with the bound |fl(v^T H v) - v^T H v| <= gamma_(2n) |v|^T |H| |v| and the data's
///    |v|^T R_H |v|: q + bound < 0 proves the negative eigenvalue.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "liftdyn/numerics/bounded_real.hpp"

namespace liftdyn::numerics {

enum class Definiteness { kPositiveDefinite, kIndefinite, kUnresolved };

namespace definiteness_detail {

/// gamma_k = k u / (1 - k u) (Higham, Sec. 3.1), rounded up.
inline double gamma(int k) {
  const double ku = k * kUnitRoundoff;
  return bound_up(ku / (1.0 - ku));
}

/// Positive definiteness of every X' with |X' - H| <= R (step 2 of the file comment).
template <int N>
bool certainly_positive_definite(const Eigen::Matrix<double, N, N>& H, const Eigen::Matrix<double, N, N>& R) {
  const double g = gamma(N + 1);
  double trace = 0.0, largest = 0.0;
  for (int i = 0; i < N; ++i) {
    trace += H(i, i);
    largest = std::max(largest, H(i, i));
  }
  // 2 N + 6 roundings: the trace and a row sum (N - 1 each), g / (1 - g) and the product, the sums.
  const double shift = bound_up(g / (1.0 - g) * trace + kUnitRoundoff * largest +
                                    R.rowwise().sum().maxCoeff() + N * N * kSmallestSubnormal,
                                2 * N + 6);
  Eigen::Matrix<double, N, N> F = H;  // lower triangle becomes the Cholesky factor F^T
  for (int j = 0; j < N; ++j) {
    double pivot = F(j, j) - shift;
    for (int k = 0; k < j; ++k) pivot -= F(j, k) * F(j, k);
    if (!(pivot > 0.0)) return false;  // also catches NaN
    F(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < N; ++i) {
      double s = F(i, j);
      for (int k = 0; k < j; ++k) s -= F(i, k) * F(j, k);
      F(i, j) = s / F(j, j);
    }
  }
  return std::isfinite(F.diagonal().sum());
}

/// A negative eigenvalue of every X' with |X' - H| <= R (step 3 of the file comment).
template <int N>
bool certainly_indefinite(const Eigen::Matrix<double, N, N>& H, const Eigen::Matrix<double, N, N>& R) {
  Eigen::Matrix<double, N, N> L = Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, 1> d;
  for (int j = 0; j < N; ++j) {
    double pivot = H(j, j);
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k) * d(k);
    d(j) = pivot;
    if (pivot < 0.0) {
      Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();
      v(j) = 1.0;
      for (int i = j - 1; i >= 0; --i) {
        double s = 0.0;
        for (int k = i + 1; k <= j; ++k) s -= L(k, i) * v(k);
        v(i) = s;
      }
      const Eigen::Matrix<double, N, 1> w = v.cwiseAbs();
      const double q = v.dot(H * v);
      // 2 N roundings in each non-negative form, 4 in the products and the sum.
      const double bound = bound_up(
          gamma(2 * N) * w.dot(H.cwiseAbs() * w) + w.dot(R * w) + 2 * N * N * kSmallestSubnormal, 2 * N + 4);
      return std::isfinite(bound) && q + bound < 0.0;
    }
    if (!(pivot > 0.0)) return false;  // a zero pivot (or NaN): no direction to show
    for (int i = j + 1; i < N; ++i) {
      double s = H(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k) * d(k);
      L(i, j) = s / pivot;
    }
  }
  return false;  // every pivot positive: not indefinite, though not certified positive definite
}

}  // namespace definiteness_detail

/// The definiteness of every symmetric X with |X - S| <= R entrywise (file comment). S must be symmetric
/// and R symmetric and >= 0.
template <int N>
Definiteness certified_definiteness(const Eigen::Matrix<double, N, N>& S,
                                    const Eigen::Matrix<double, N, N>& R) {
  if (!S.allFinite() || !R.allFinite()) return Definiteness::kUnresolved;
  Eigen::Matrix<double, N, 1> scale;
  for (int i = 0; i < N; ++i) {
    int exponent = 0;
    if (S(i, i) > 0.0) std::frexp(S(i, i), &exponent);  // S_ii = m 2^exponent, m in [1/2, 1)
    scale(i) = std::ldexp(1.0, -(exponent >= 0 ? exponent / 2 : -((1 - exponent) / 2)));
  }
  // Scaling by powers of two is exact; an entry that underflows is rounded by at most eta / 2.
  const Eigen::Matrix<double, N, N> outer = scale * scale.transpose();
  const Eigen::Matrix<double, N, N> H = S.cwiseProduct(outer);
  const Eigen::Matrix<double, N, N> RH = (R.cwiseProduct(outer).array() + kSmallestSubnormal).matrix();
  if (!H.allFinite() || !RH.allFinite()) return Definiteness::kUnresolved;
  if (definiteness_detail::certainly_positive_definite<N>(H, RH)) return Definiteness::kPositiveDefinite;
  if (definiteness_detail::certainly_indefinite<N>(H, RH)) return Definiteness::kIndefinite;
  return Definiteness::kUnresolved;
}

}  // namespace liftdyn::numerics
