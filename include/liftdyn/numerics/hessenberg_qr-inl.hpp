#pragma once
/// \file hessenberg_qr-inl.hpp
/// Template bodies of hessenberg_qr.hpp. Include this file (not only the declaration) where the
/// function is instantiated; the stability analysis does so for the 14x14 state matrix.

#include <algorithm>
#include <cmath>
#include <utility>

#include "liftdyn/numerics/hessenberg_qr.hpp"

namespace liftdyn::numerics {

namespace hessenberg_qr_internal {

inline double sign_of(double magnitude, double sign) {
  return sign >= 0.0 ? std::abs(magnitude) : -std::abs(magnitude);
}

/// Reduction to upper Hessenberg form by Gaussian elimination with pivoting (eigenvalue-preserving).
template <int n>
void reduce_to_hessenberg(Eigen::Matrix<double, n, n>& a) {
  for (int m = 1; m < n - 1; ++m) {
    double x = 0.0;
    int pivot = m;
    for (int j = m; j < n; ++j) {
      if (std::abs(a(j, m - 1)) > std::abs(x)) {
        x = a(j, m - 1);
        pivot = j;
      }
    }
    if (pivot != m) {
      for (int j = m - 1; j < n; ++j) std::swap(a(pivot, j), a(m, j));
      for (int j = 0; j < n; ++j) std::swap(a(j, pivot), a(j, m));
    }
    if (x == 0.0) continue;
    for (int i = m + 1; i < n; ++i) {
      double y = a(i, m - 1);
      if (y == 0.0) continue;
      y /= x;
      a(i, m - 1) = 0.0;
      for (int j = m; j < n; ++j) a(i, j) -= y * a(m, j);
      for (int j = 0; j < n; ++j) a(j, m) += y * a(j, i);
    }
  }
}

}  // namespace hessenberg_qr_internal

template <int n>
bool hessenberg_qr_eigenvalues(Eigen::Matrix<double, n, n> a,
                               Eigen::Matrix<std::complex<double>, n, 1>& lambda) {
  using hessenberg_qr_internal::sign_of;
  hessenberg_qr_internal::reduce_to_hessenberg<n>(a);
  double norm = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(i - 1, 0); j < n; ++j) norm += std::abs(a(i, j));
  }
  int nn = n - 1;
  double shift = 0.0;  // accumulated exceptional shifts
  while (nn >= 0) {
    int iterations = 0;
    int l = 0;
    do {
      // Look for a single small subdiagonal element to split the matrix.
      for (l = nn; l >= 1; --l) {
        double s = std::abs(a(l - 1, l - 1)) + std::abs(a(l, l));
        if (s == 0.0) s = norm;
        if (std::abs(a(l, l - 1)) + s == s) {
          a(l, l - 1) = 0.0;
          break;
        }
      }
      double x = a(nn, nn);
      if (l == nn) {  // one root found
        lambda(nn) = {x + shift, 0.0};
        --nn;
      } else {
        double y = a(nn - 1, nn - 1);
        double w = a(nn, nn - 1) * a(nn - 1, nn);
        if (l == nn - 1) {  // two roots found
          const double p = 0.5 * (y - x);
          const double q = p * p + w;
          double z = std::sqrt(std::abs(q));
          x += shift;
          if (q >= 0.0) {  // a real pair
            z = p + sign_of(z, p);
            lambda(nn - 1) = {x + z, 0.0};
            lambda(nn) = {z != 0.0 ? x - w / z : x + z, 0.0};
          } else {  // a complex pair
            lambda(nn - 1) = {x + p, z};
            lambda(nn) = {x + p, -z};
          }
          nn -= 2;
        } else {  // no roots found yet: a double-shift QR step
          if (iterations == 30) return false;
          if (iterations == 10 || iterations == 20) {  // exceptional shift
            shift += x;
            for (int i = 0; i <= nn; ++i) a(i, i) -= x;
            const double s = std::abs(a(nn, nn - 1)) + std::abs(a(nn - 1, nn - 2));
            y = x = 0.75 * s;
            w = -0.4375 * s * s;
          }
          ++iterations;
          int m = nn - 2;
          double p = 0.0, q = 0.0, r = 0.0, z = 0.0;
          for (; m >= l; --m) {  // two consecutive small subdiagonal elements
            z = a(m, m);
            r = x - z;
            const double s0 = y - z;
            p = (r * s0 - w) / a(m + 1, m) + a(m, m + 1);
            q = a(m + 1, m + 1) - z - r - s0;
            r = a(m + 2, m + 1);
            const double s = std::abs(p) + std::abs(q) + std::abs(r);
            p /= s;
            q /= s;
            r /= s;
            if (m == l) break;
            const double u = std::abs(a(m, m - 1)) * (std::abs(q) + std::abs(r));
            const double v =
                std::abs(p) * (std::abs(a(m - 1, m - 1)) + std::abs(z) + std::abs(a(m + 1, m + 1)));
            if (u + v == v) break;
          }
          for (int i = m + 2; i <= nn; ++i) {
            a(i, i - 2) = 0.0;
            if (i != m + 2) a(i, i - 3) = 0.0;
          }
          for (int k = m; k <= nn - 1; ++k) {  // the double QR step on rows l..nn, columns m..nn
            if (k != m) {
              p = a(k, k - 1);
              q = a(k + 1, k - 1);
              r = k != nn - 1 ? a(k + 2, k - 1) : 0.0;
              x = std::abs(p) + std::abs(q) + std::abs(r);
              if (x != 0.0) {
                p /= x;
                q /= x;
                r /= x;
              }
            }
            const double s = sign_of(std::sqrt(p * p + q * q + r * r), p);
            if (s == 0.0) continue;
            if (k == m) {
              if (l != m) a(k, k - 1) = -a(k, k - 1);
            } else {
              a(k, k - 1) = -s * x;
            }
            p += s;
            x = p / s;
            y = q / s;
            z = r / s;
            q /= p;
            r /= p;
            for (int j = k; j <= nn; ++j) {
              double t = a(k, j) + q * a(k + 1, j);
              if (k != nn - 1) {
                t += r * a(k + 2, j);
                a(k + 2, j) -= t * z;
              }
              a(k + 1, j) -= t * y;
              a(k, j) -= t * x;
            }
            const int last = nn < k + 3 ? nn : k + 3;
            for (int i = l; i <= last; ++i) {
              double t = x * a(i, k) + y * a(i, k + 1);
              if (k != nn - 1) {
                t += z * a(i, k + 2);
                a(i, k + 2) -= t * r;
              }
              a(i, k + 1) -= t * q;
              a(i, k) -= t;
            }
          }
        }
      }
    } while (l < nn - 1);
  }
  return true;
}

}  // namespace liftdyn::numerics
