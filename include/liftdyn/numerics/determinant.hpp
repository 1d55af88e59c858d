#pragma once
/// \file determinant.hpp
/// Determinant of a small dense matrix by Gaussian elimination with partial pivoting, for any scalar
/// with + - * / (double, long double, std::complex<double> for the complex step, Dual<N> for forward
/// AD). Pivots are chosen on value_of() (dual.hpp), so every scalar type takes the same elimination
/// path and the derivative parts are the exact derivatives of the double computation.
///
/// A column whose remaining entries all have value 0 (a matrix that is singular to rounding, e.g. the
/// stiffness matrix at its own critical distance) makes the value exactly 0 without ending the
/// computation: the remaining block's determinant is then its Laplace expansion down that column,
/// sum_i (-1)^i m_i0 det(minor_i0). Its value is 0 like the double computation's; of a Dual it is
/// Jacobi's formula d det = sum_i (-1)^i dm_i0 det(minor_i0), which is not 0 for a matrix of rank
/// n - 1 (its adjugate is not 0); of a complex-step matrix the analytic imaginary part.

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "liftdyn/numerics/dual.hpp"

namespace liftdyn::numerics {

/// Row-major n x n array of a scalar T (Eigen matrices need Eigen::NumTraits for T; this does not).
template <class T, std::size_t n>
using SquareArray = std::array<std::array<T, n>, n>;

namespace detail {

template <class T, std::size_t n>
T leading_determinant(SquareArray<T, n> m, std::size_t r);

/// det of rows and columns k..r-1 of m where column k has value_of() == 0 in rows k..r-1: the Laplace
/// expansion down column k. Exactly-zero entries add nothing (a double matrix returns 0 at once).
template <class T, std::size_t n>
T zero_column_determinant(const SquareArray<T, n>& m, std::size_t k, std::size_t r) {
  T sum(0.0);
  for (std::size_t i = k; i < r; ++i) {
    if (is_zero(m[i][k])) continue;
    SquareArray<T, n> minor{};
    std::size_t row = 0;
    for (std::size_t source = k; source < r; ++source) {
      if (source == i) continue;
      for (std::size_t j = k + 1; j < r; ++j) minor[row][j - k - 1] = m[source][j];
      ++row;
    }
    const T term = m[i][k] * leading_determinant(minor, r - k - 1);
    sum = (i - k) % 2 == 0 ? sum + term : sum - term;
  }
  return sum;
}

/// det of the leading r x r block of m (r <= n).
template <class T, std::size_t n>
T leading_determinant(SquareArray<T, n> m, std::size_t r) {
  T det(1.0);
  for (std::size_t k = 0; k < r; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < r; ++i) {
      if (std::abs(value_of(m[i][k])) > std::abs(value_of(m[pivot][k]))) pivot = i;
    }
    if (value_of(m[pivot][k]) == 0.0) return det * zero_column_determinant(m, k, r);
    if (pivot != k) {
      std::swap(m[pivot], m[k]);
      det = -det;
    }
    det = det * m[k][k];
    for (std::size_t i = k + 1; i < r; ++i) {
      const T factor = m[i][k] / m[k][k];
      for (std::size_t j = k + 1; j < r; ++j) m[i][j] = m[i][j] - factor * m[k][j];
    }
  }
  return det;
}

}  // namespace detail

/// det(m); its value is exactly 0 when a column has no pivot of non-zero value, its derivative (Dual)
/// or imaginary part (complex step) then still exact.
template <class T, std::size_t n>
T determinant(const SquareArray<T, n>& m) {
  return detail::leading_determinant(m, n);
}

}  // namespace liftdyn::numerics
