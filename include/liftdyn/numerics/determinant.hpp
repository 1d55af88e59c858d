#pragma once
/// \file determinant.hpp
/// Determinant of a small dense matrix by Gaussian elimination with partial pivoting, for any scalar
/// with + - * / (double, long double, std::complex<double> for the complex step, Dual<N> for forward
/// AD). Pivots are chosen on value_of() (dual.hpp), so every scalar type takes the same elimination
/// path and the derivative parts are the exact derivatives of the double computation.

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "liftdyn/numerics/dual.hpp"

namespace liftdyn::numerics {

/// Row-major n x n array of a scalar T (Eigen matrices need Eigen::NumTraits for T; this does not).
template <class T, std::size_t n>
using SquareArray = std::array<std::array<T, n>, n>;

/// det(m); exactly zero when a column has no non-zero pivot.
template <class T, std::size_t n>
T determinant(SquareArray<T, n> m) {
  T det(1.0);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < n; ++i) {
      if (std::abs(value_of(m[i][k])) > std::abs(value_of(m[pivot][k]))) pivot = i;
    }
    if (value_of(m[pivot][k]) == 0.0) return T(0.0);
    if (pivot != k) {
      std::swap(m[pivot], m[k]);
      det = -det;
    }
    det = det * m[k][k];
    for (std::size_t i = k + 1; i < n; ++i) {
      const T factor = m[i][k] / m[k][k];
      for (std::size_t j = k + 1; j < n; ++j) m[i][j] = m[i][j] - factor * m[k][j];
    }
  }
  return det;
}

}  // namespace liftdyn::numerics
