#pragma once
/// \file fixed_schur.hpp
/// The real Schur form T = Q^T A Q of a fixed-size real matrix, in place, without Q and without
/// allocation: Householder reduction to upper Hessenberg form, then the Francis double-shift QR
/// iteration applied to the whole matrix (T is the complete quasi-triangular factor, as
/// numerics/schur_conditions.hpp needs it, not only its diagonal blocks). The deflation test, the
/// shifts (Wilkinson's exceptional shift at iteration 10, MATLAB's at 30) and the split of a 2x2 block
/// with real eigenvalues by a Givens rotation are those of Eigen::RealSchur, itself after EISPACK's
/// hqr2 (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 7.4.2, 7.5.1 and 7.5.2). Every
/// transformation is an orthogonal reflector or rotation, so the computed T is the exact Schur form of
/// A + E with ||E||_2 of the order of u ||A||_F (Golub & Van Loan, Sec. 7.5.6), the backward error that
/// bounded_spectrum() assumes.
///
/// The difference from Eigen::RealSchur is the code, not the method: compile-time sizes, loops over
/// contiguous columns, no Q accumulated, no dynamic blocks and no scaling of A (callers pass a balanced
/// matrix; see balance()). Timings against Eigen::RealSchur: docs/benchmarks.md.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace liftdyn::numerics {

namespace fixed_schur_detail {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kTiny = std::numeric_limits<double>::min();

/// The reflector H = I - tau v v^T, v = (1, e1, e2), with H x = (beta, 0, 0) (Golub & Van Loan
/// Alg. 5.1.1 in Eigen's sign convention); tau = 0 when x(1:) is negligible. e2 = 0 for a 2-vector.
struct Reflector {
  double e1 = 0.0, e2 = 0.0, tau = 0.0, beta = 0.0;
};
inline Reflector make_reflector(double x0, double x1, double x2) {
  Reflector h;
  const double tail = x1 * x1 + x2 * x2;
  if (tail <= kTiny) {
    h.beta = x0;
    return h;
  }
  h.beta = std::sqrt(x0 * x0 + tail);
  if (x0 >= 0.0) h.beta = -h.beta;
  const double scale = 1.0 / (x0 - h.beta);
  h.e1 = x1 * scale;
  h.e2 = x2 * scale;
  h.tau = (h.beta - x0) / h.beta;
  return h;
}

/// Householder reduction of `a` to upper Hessenberg form in place (the entries below the subdiagonal
/// set to zero).
template <int N>
void reduce_to_hessenberg(Eigen::Matrix<double, N, N>& a) {
  for (int i = 0; i < N - 2; ++i) {
    const int r0 = i + 1;
    double tail = 0.0;
    for (int r = r0 + 1; r < N; ++r) tail += a(r, i) * a(r, i);
    if (tail <= kTiny) {
      for (int r = r0 + 1; r < N; ++r) a(r, i) = 0.0;
      continue;
    }
    const double c0 = a(r0, i);
    double beta = std::sqrt(c0 * c0 + tail);
    if (c0 >= 0.0) beta = -beta;
    const double tau = (beta - c0) / beta;
    double v[N] = {};
    v[r0] = 1.0;
    const double scale = 1.0 / (c0 - beta);
    for (int r = r0 + 1; r < N; ++r) {
      v[r] = a(r, i) * scale;
      a(r, i) = 0.0;
    }
    a(r0, i) = beta;
    // From the left on rows r0.., columns i+1..: a -= tau v (v^T a).
    for (int j = i + 1; j < N; ++j) {
      double w = 0.0;
      for (int r = r0; r < N; ++r) w += v[r] * a(r, j);
      w *= tau;
      for (int r = r0; r < N; ++r) a(r, j) -= w * v[r];
    }
    // From the right on columns r0.., every row: a -= tau (a v) v^T.
    double w[N] = {};
    for (int c = r0; c < N; ++c)
      for (int r = 0; r < N; ++r) w[r] += a(r, c) * v[c];
    for (int c = r0; c < N; ++c) {
      const double f = tau * v[c];
      for (int r = 0; r < N; ++r) a(r, c) -= f * w[r];
    }
  }
}

/// Applies the reflector of h to rows k, k+1 (and k+2 when `three`) of columns [k0, N) from the left
/// and to columns k, k+1 (, k+2) of rows [0, last] from the right.
template <int N, bool three>
void apply_reflector(Eigen::Matrix<double, N, N>& a, const Reflector& h, int k, int k0, int last) {
  for (int j = k0; j < N; ++j) {
    double t = a(k, j) + h.e1 * a(k + 1, j);
    if constexpr (three) t += h.e2 * a(k + 2, j);
    t *= h.tau;
    a(k, j) -= t;
    a(k + 1, j) -= t * h.e1;
    if constexpr (three) a(k + 2, j) -= t * h.e2;
  }
  double* c0 = &a(0, k);
  double* c1 = &a(0, k + 1);
  double* c2 = three ? &a(0, k + 2) : nullptr;
  for (int r = 0; r <= last; ++r) {
    double t = c0[r] + h.e1 * c1[r];
    if constexpr (three) t += h.e2 * c2[r];
    t *= h.tau;
    c0[r] -= t;
    c1[r] -= t * h.e1;
    if constexpr (three) c2[r] -= t * h.e2;
  }
}

}  // namespace fixed_schur_detail

/// Replaces `a` (N x N, finite) by its real Schur form T: quasi-upper-triangular with 1x1 blocks for
/// the real eigenvalues and 2x2 blocks (T(k+1, k) != 0) for the complex pairs, zeros below. Returns
/// false when the iteration has not converged after 40 N steps (then `a` is unspecified).
template <int N>
bool real_schur_form(Eigen::Matrix<double, N, N>& a) {
  static_assert(N >= 3, "real_schur_form: N >= 3");
  using fixed_schur_detail::apply_reflector;
  using fixed_schur_detail::kEpsilon;
  using fixed_schur_detail::kTiny;
  using fixed_schur_detail::make_reflector;
  using fixed_schur_detail::Reflector;
  fixed_schur_detail::reduce_to_hessenberg<N>(a);
  double norm = 0.0;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i <= std::min(N - 1, j + 1); ++i) norm += std::abs(a(i, j));
  if (norm == 0.0) return true;
  const double negligible = std::max(norm * kEpsilon * kEpsilon, kTiny);
  int iu = N - 1, iter = 0, total = 0;
  double exshift = 0.0;
  while (iu >= 0) {
    int il = iu;  // the start of the active window: the last negligible subdiagonal entry
    for (; il > 0; --il) {
      const double s = std::max((std::abs(a(il - 1, il - 1)) + std::abs(a(il, il))) * kEpsilon, negligible);
      if (std::abs(a(il, il - 1)) <= s) break;
    }
    if (il == iu) {  // one real eigenvalue
      a(iu, iu) += exshift;
      if (iu > 0) a(iu, iu - 1) = 0.0;
      --iu;
      iter = 0;
      continue;
    }
    if (il == iu - 1) {  // a 2x2 block: split by a rotation when its eigenvalues are real
      const double p = 0.5 * (a(iu - 1, iu - 1) - a(iu, iu));
      const double q = p * p + a(iu, iu - 1) * a(iu - 1, iu);
      a(iu, iu) += exshift;
      a(iu - 1, iu - 1) += exshift;
      if (q >= 0.0) {
        const double z = std::sqrt(std::abs(q));
        const double x = p >= 0.0 ? p + z : p - z, y = a(iu, iu - 1);
        double c = 1.0, s = 0.0;  // Givens: [c -s; s c] [x; y] = [r; 0] (Eigen's makeGivens)
        if (y == 0.0) {
          c = x < 0.0 ? -1.0 : 1.0;
        } else if (x == 0.0) {
          c = 0.0;
          s = y < 0.0 ? 1.0 : -1.0;
        } else if (std::abs(x) > std::abs(y)) {
          const double t = y / x;
          double u = std::sqrt(1.0 + t * t);
          if (x < 0.0) u = -u;
          c = 1.0 / u;
          s = -t * c;
        } else {
          const double t = x / y;
          double u = std::sqrt(1.0 + t * t);
          if (y < 0.0) u = -u;
          s = -1.0 / u;
          c = -t * s;
        }
        for (int j = iu - 1; j < N; ++j) {
          const double r0 = a(iu - 1, j), r1 = a(iu, j);
          a(iu - 1, j) = c * r0 - s * r1;
          a(iu, j) = s * r0 + c * r1;
        }
        for (int r = 0; r <= iu; ++r) {
          const double c0 = a(r, iu - 1), c1 = a(r, iu);
          a(r, iu - 1) = c * c0 - s * c1;
          a(r, iu) = s * c0 + c * c1;
        }
        a(iu, iu - 1) = 0.0;
      }
      if (iu > 1) a(iu - 1, iu - 2) = 0.0;
      iu -= 2;
      iter = 0;
      continue;
    }
    // The shift: the eigenvalues of the trailing 2x2 block (x, y, w: its trace and determinant terms).
    double x = a(iu, iu), y = a(iu - 1, iu - 1), w = a(iu, iu - 1) * a(iu - 1, iu);
    if (iter == 10) {  // Wilkinson's exceptional shift
      exshift += x;
      for (int i = 0; i <= iu; ++i) a(i, i) -= x;
      const double s = std::abs(a(iu, iu - 1)) + std::abs(a(iu - 1, iu - 2));
      x = y = 0.75 * s;
      w = -0.4375 * s * s;
    }
    if (iter == 30) {  // MATLAB's exceptional shift
      double s = 0.5 * (y - x);
      s = s * s + w;
      if (s > 0.0) {
        s = std::sqrt(s);
        if (y < x) s = -s;
        s = x - w / (s + 0.5 * (y - x));
        exshift += s;
        for (int i = 0; i <= iu; ++i) a(i, i) -= s;
        x = y = w = 0.964;
      }
    }
    ++iter;
    if (++total > 40 * N) return false;
    // The first column of (H - s1 I)(H - s2 I), from the lowest row im where two consecutive small
    // subdiagonal entries make the step start there.
    int im = iu - 2;
    double v0 = 0.0, v1 = 0.0, v2 = 0.0;
    for (; im >= il; --im) {
      const double tmm = a(im, im), r = x - tmm, s = y - tmm;
      v0 = (r * s - w) / a(im + 1, im) + a(im, im + 1);
      v1 = a(im + 1, im + 1) - tmm - r - s;
      v2 = a(im + 2, im + 1);
      if (im == il) break;
      const double lhs = a(im, im - 1) * (std::abs(v1) + std::abs(v2));
      const double rhs = v0 * (std::abs(a(im - 1, im - 1)) + std::abs(tmm) + std::abs(a(im + 1, im + 1)));
      if (std::abs(lhs) < kEpsilon * rhs) break;
    }
    // The double-shift step: chase the bulge from row im to iu.
    for (int k = im; k <= iu - 2; ++k) {
      const bool first = k == im;
      const Reflector h =
          first ? make_reflector(v0, v1, v2) : make_reflector(a(k, k - 1), a(k + 1, k - 1), a(k + 2, k - 1));
      if (h.beta == 0.0) continue;
      if (first && k > il)
        a(k, k - 1) = -a(k, k - 1);
      else if (!first)
        a(k, k - 1) = h.beta;
      apply_reflector<N, true>(a, h, k, k, std::min(iu, k + 3));
    }
    const Reflector h = make_reflector(a(iu - 1, iu - 2), a(iu, iu - 2), 0.0);
    if (h.beta != 0.0) {
      a(iu - 1, iu - 2) = h.beta;
      apply_reflector<N, false>(a, h, iu - 1, iu - 1, iu);
    }
    for (int i = im + 2; i <= iu; ++i) {  // the bulge's rounding residue
      a(i, i - 2) = 0.0;
      if (i > im + 2) a(i, i - 3) = 0.0;
    }
  }
  return true;
}

}  // namespace liftdyn::numerics
