#pragma once
/// \file schur_conditions.hpp
/// Eigenvalues of a real matrix with the condition number of each, from one real Schur decomposition
/// B = Q T Q^T and without Q: the condition of an eigenvalue is invariant under the orthogonal
/// similarity, so it is computed from the right and left eigenvectors of the quasi-triangular T,
/// found by back and forward substitution (LAPACK's dtrsna does the same; Golub & Van Loan, 4th ed.,
/// Sec. 7.2.2 and 7.6.4). About twice as fast as an eigenvector decomposition plus the inverse of its
/// eigenvector matrix.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace liftdyn::numerics {

/// Eigenvalues and their condition numbers, in the order of T's diagonal blocks.
template <int N>
struct SchurConditions {
  Eigen::Matrix<std::complex<double>, N, 1> eigenvalues;
  /// kappa_i = ||x_i|| ||y_i|| / |y_i^H x_i| >= 1 (1 / s_i of Wilkinson) [-]: a perturbation E moves
  /// eigenvalue i by at most kappa_i ||E||_2 to first order. Infinite for an eigenvalue that another
  /// diagonal block repeats to the last bit (a defective or exactly repeated eigenvalue).
  Eigen::Matrix<double, N, 1> conditions;
};

namespace detail {

using Complex = std::complex<double>;

/// a / b by a conj(b) / |b|^2 where |b|^2 neither underflows nor overflows (std::complex's division,
/// with its scaling, elsewhere): the substitutions divide about 200 times per matrix.
inline Complex divide(Complex a, Complex b) {
  const double n = std::norm(b);
  return n > 1e-290 && n < 1e290 ? a * std::conj(b) / n : a / b;
}

/// Solves z (M - lambda I) = r (left = true) or (M - lambda I) z = r for the 1x1 or 2x2 diagonal
/// block M of T at rows [k, k + size). Returns false when the shifted block is exactly singular.
template <int N>
bool solve_shifted_block(const Eigen::Matrix<double, N, N>& T, int k, int size, Complex lambda, bool left,
                         Complex (&r)[2]) {
  if (size == 1) {
    const Complex d = T(k, k) - lambda;
    if (d == 0.0) return false;
    r[0] = divide(r[0], d);
    return true;
  }
  const Complex a = T(k, k) - lambda, d = T(k + 1, k + 1) - lambda;
  const Complex b = left ? T(k + 1, k) : T(k, k + 1);  // the transposed block for a row vector
  const Complex c = left ? T(k, k + 1) : T(k + 1, k);
  const Complex det = a * d - b * c;
  if (det == 0.0) return false;
  const Complex r0 = r[0], r1 = r[1];
  r[0] = divide(d * r0 - b * r1, det);
  r[1] = divide(a * r1 - c * r0, det);
  return true;
}

}  // namespace detail

/// Eigenvalues and condition numbers of the real quasi-upper-triangular T of a real Schur form (1x1
/// and 2x2 diagonal blocks, as Eigen::RealSchur returns it). N: the fixed size. With `pairs_once`, the
/// second eigenvalue of each complex pair gets the condition of the first (its eigenvectors are the
/// conjugates, so the condition is the same in exact arithmetic), which halves the substitutions.
template <int N>
SchurConditions<N> schur_conditions(const Eigen::Matrix<double, N, N>& T, bool pairs_once = false) {
  using detail::Complex;
  using ComplexVector = Eigen::Matrix<Complex, N, 1>;
  SchurConditions<N> out;
  int block_start[N], block_size[N], blocks = 0;
  for (int k = 0; k < N;) {
    const int size = k + 1 < N && T(k + 1, k) != 0.0 ? 2 : 1;
    block_start[blocks] = k;
    block_size[blocks++] = size;
    k += size;
  }
  int index = 0;
  for (int b = 0; b < blocks; ++b) {
    const int k = block_start[b], size = block_size[b];
    Complex roots[2];
    if (size == 1) {
      roots[0] = T(k, k);
    } else {  // a +- i sqrt(-bc) of the standardised block, as Eigen::EigenSolver computes them
      const double p = 0.5 * (T(k, k) - T(k + 1, k + 1));
      const double z = std::sqrt(std::abs(p * p + T(k + 1, k) * T(k, k + 1)));
      roots[0] = Complex(T(k + 1, k + 1) + p, z);
      roots[1] = Complex(T(k + 1, k + 1) + p, -z);
    }
    for (int e = 0; e < size; ++e, ++index) {
      const Complex lambda = roots[e];
      out.eigenvalues(index) = lambda;
      if (pairs_once && e == 1) {
        out.conditions(index) = out.conditions(index - 1);
        continue;
      }
      // The block's own eigenvectors: (M - lambda I) v = 0 and w (M - lambda I) = 0.
      ComplexVector x = ComplexVector::Zero(), y = ComplexVector::Zero();
      if (size == 1) {
        x(k) = 1.0;
        y(k) = 1.0;
      } else {
        const Complex a = T(k, k) - lambda, bb = T(k, k + 1), c = T(k + 1, k);
        x(k) = bb;
        x(k + 1) = -a;
        y(k) = c;
        y(k + 1) = -a;
      }
      bool singular = false;
      // Right eigenvector: the blocks above, bottom-up, (T_mm - lambda I) x_m = -T_m,(m+1:) x_(m+1:).
      for (int m = b - 1; m >= 0 && !singular; --m) {
        const int s = block_start[m], n = block_size[m];
        Complex r[2];
        for (int i = 0; i < n; ++i) {
          r[i] = 0.0;
          for (int j = s + n; j < k + size; ++j) r[i] -= T(s + i, j) * x(j);
        }
        singular = !detail::solve_shifted_block(T, s, n, lambda, false, r);
        for (int i = 0; i < n; ++i) x(s + i) = r[i];
      }
      // Left eigenvector (a row vector): the blocks below, top-down,
      // y_m (T_mm - lambda I) = -y_(k:m-1) T_(k:m-1),m.
      for (int m = b + 1; m < blocks && !singular; ++m) {
        const int s = block_start[m], n = block_size[m];
        Complex r[2];
        for (int j = 0; j < n; ++j) {
          r[j] = 0.0;
          for (int i = k; i < s; ++i) r[j] -= y(i) * T(i, s + j);
        }
        singular = !detail::solve_shifted_block(T, s, n, lambda, true, r);
        for (int j = 0; j < n; ++j) y(s + j) = r[j];
      }
      Complex dot = 0.0;
      for (int i = k; i < k + size; ++i) dot += y(i) * x(i);
      const double overlap = std::abs(dot);
      out.conditions(index) = singular || !(overlap > 0.0) ? std::numeric_limits<double>::infinity()
                                                           : x.norm() * y.norm() / overlap;
    }
  }
  return out;
}

/// Eigenvalues and condition numbers of A by Eigen::RealSchur (no Q); `converged` false when the QR
/// iteration did not converge (then both vectors are unspecified).
template <int N>
SchurConditions<N> eigenvalue_conditions(const Eigen::Matrix<double, N, N>& A, bool& converged) {
  const Eigen::RealSchur<Eigen::Matrix<double, N, N>> schur(A, /*computeU=*/false);
  converged = schur.info() == Eigen::Success;
  return schur_conditions<N>(schur.matrixT());
}

}  // namespace liftdyn::numerics
