#pragma once
/// \file eigenvalue_enclosure.hpp
/// A verified disc around one simple eigenvalue of a real matrix, from an approximate eigenvalue: the
/// eigenpair is refined by Newton's method with residuals in extended precision (__float128 where the
/// compiler has it, else long double) and corrections solved in double (mixed-precision refinement,
/// Dongarra, Moler & Wilkinson, SIAM J. Numer. Anal. 20, 1983), then a Krawczyk-type existence test on
/// the refined pair (Rump, BIT 41, 2001, Sec. 2; Brouwer's fixed-point theorem) proves that A has an
/// eigenvalue in the disc. The disc's radius is of the order of the extended unit roundoff times the
/// eigenvalue's condition and ||A||, so a real part that double precision computes to 1e-9 of ||A|| is
/// decided where the first-order bound 14 u ||A|| kappa of bounded_spectrum() is not.
///
/// The test. Write an eigenpair as (l + mu, x + y) with x_s = 1 (s: the largest component of x) and
/// y_s = 0, r = A x - l x, and z = y with z_s replaced by mu. Then A (x + y) = (l + mu)(x + y) reads
///   M z = -r + z_s (z - z_s e_s),   M = A - l I with column s replaced by -x.
/// For any matrix R, g(z) = -R r + (I - R M) z + R z_s (z - z_s e_s) has these z as fixed points, and
/// on the ball ||z||_inf <= rho, ||g(z)||_inf <= alpha + beta rho + gamma rho^2 with alpha = ||R r||,
/// beta = ||I - R M||, gamma = ||R|| (infinity norms). Where that is <= rho, g maps the ball into
/// itself and has a fixed point there (Brouwer): A has an eigenvalue within rho of l. Where also
/// beta + 2 gamma rho < 1, g contracts and the fixed point is unique. R = M^-1 computed in double makes
/// beta of the order of u cond(M) and alpha of the order of ||M^-1|| |r|; rounding errors of every
/// computed quantity are bounded above (Higham, Accuracy and Stability, 2nd ed., Sec. 3.1 and 3.5) and
/// added, so alpha, beta and gamma are upper bounds and rho is a proven radius.

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>

namespace liftdyn::numerics {

/// The extended type of the residuals and its unit roundoff.
#if defined(__SIZEOF_FLOAT128__)
using ExtendedReal = __float128;
inline constexpr double kExtendedUnitRoundoff = 0x1p-113;
#else
using ExtendedReal = long double;
inline constexpr double kExtendedUnitRoundoff = 0.5 * std::numeric_limits<long double>::epsilon();
#endif

/// A disc {z : |z - center| <= radius} proven to hold an eigenvalue; radius infinite when the test
/// failed (a multiple or nearly multiple eigenvalue, or the refinement did not converge).
struct EigenvalueEnclosure {
  std::complex<double> center;
  double radius = std::numeric_limits<double>::infinity();
  /// The fixed point is unique in the ball (beta + 2 gamma rho < 1): no second eigenpair within rho.
  bool unique = false;
};

namespace enclosure_detail {

struct ExtendedComplex {
  ExtendedReal re = 0, im = 0;
};

inline double modulus(std::complex<double> z) { return std::hypot(z.real(), z.imag()); }

}  // namespace enclosure_detail

/// Refines the eigenvalue near `lambda` of A (N x N, real, finite) and encloses it. At most
/// `iterations` Newton steps.
template <int N>
EigenvalueEnclosure enclose_eigenvalue(const Eigen::Matrix<double, N, N>& A, std::complex<double> lambda,
                                       int iterations = 8) {
  using Complex = std::complex<double>;
  using ComplexMatrix = Eigen::Matrix<Complex, N, N>;
  using ComplexVector = Eigen::Matrix<Complex, N, 1>;
  using enclosure_detail::ExtendedComplex;
  using enclosure_detail::modulus;
  constexpr double u = 0.5 * std::numeric_limits<double>::epsilon();
  constexpr double uq = kExtendedUnitRoundoff;
  EigenvalueEnclosure out;
  out.center = lambda;
  const double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  if (!std::isfinite(norm) || !std::isfinite(lambda.real()) || !std::isfinite(lambda.imag())) return out;

  // Start: two steps of inverse iteration with a shift a few ulps of ||A|| off lambda (so that
  // A - shift I is not exactly singular), normalised to x_s = 1.
  const Complex shift = lambda + Complex(4.0 * u * norm, 4.0 * u * norm);
  const Eigen::PartialPivLU<ComplexMatrix> shifted(A.template cast<Complex>() -
                                                   shift * ComplexMatrix::Identity());
  ComplexVector x = ComplexVector::Ones();
  for (int k = 0; k < 2; ++k) {
    x = shifted.solve(x);
    if (!x.allFinite() || x.cwiseAbs().maxCoeff() == 0.0) return out;
    x /= x.cwiseAbs().maxCoeff();
  }
  int s = 0;
  x.cwiseAbs().maxCoeff(&s);
  x /= x(s);
  x(s) = 1.0;

  ExtendedComplex xq[N], lq{lambda.real(), lambda.imag()}, r[N];
  for (int j = 0; j < N; ++j) xq[j] = {x(j).real(), x(j).imag()};
  auto to_double = [](const ExtendedComplex& z) {
    return Complex(static_cast<double>(z.re), static_cast<double>(z.im));
  };
  auto residual = [&] {  // r = A x - l x in extended precision
    for (int i = 0; i < N; ++i) {
      ExtendedReal re = 0, im = 0;
      for (int k = 0; k < N; ++k) {
        const ExtendedReal a = A(i, k);
        re += a * xq[k].re;
        im += a * xq[k].im;
      }
      re -= lq.re * xq[i].re - lq.im * xq[i].im;
      im -= lq.re * xq[i].im + lq.im * xq[i].re;
      r[i] = {re, im};
    }
  };
  // The Newton matrix M = A - l I with column s replaced by -x, in double.
  auto newton_matrix = [&] {
    ComplexMatrix M = A.template cast<Complex>() - to_double(lq) * ComplexMatrix::Identity();
    for (int i = 0; i < N; ++i) M(i, s) = -to_double(xq[i]);
    return M;
  };
  ComplexMatrix M = newton_matrix();
  Eigen::PartialPivLU<ComplexMatrix> lu(M);
  // Stops at the extended rounding floor: a step of a few extended ulps, or one that no longer shrinks
  // (the linear rate u cond(M) makes each useful step far smaller than the one before).
  double previous_step = std::numeric_limits<double>::infinity();
  for (int k = 0; k < iterations; ++k) {
    residual();
    ComplexVector rd;
    for (int i = 0; i < N; ++i) rd(i) = to_double(r[i]);
    const ComplexVector z = lu.solve(-rd);
    if (!z.allFinite()) return out;
    for (int i = 0; i < N; ++i) {
      ExtendedComplex& target = i == s ? lq : xq[i];
      target.re += z(i).real();
      target.im += z(i).imag();
    }
    if (k == 0) {  // the start is accurate to about u ||A|| kappa: one new factorisation at the better pair
      M = newton_matrix();
      lu.compute(M);
    }
    const double step = z.cwiseAbs().maxCoeff();
    if (step <= 16.0 * uq * std::max(1.0, modulus(to_double(lq))) || step > 0.25 * previous_step) break;
    previous_step = step;
  }

  // The bounds. |r_i| from the extended residual plus its rounding error (a dot product of N + 1
  // terms, complex: gamma_(2N + 6) (|A| |x| + |l| |x|) covers it generously).
  residual();
  M = newton_matrix();
  const ComplexMatrix R = Eigen::PartialPivLU<ComplexMatrix>(M).inverse();
  if (!R.allFinite()) return out;
  const Complex lambda_d = to_double(lq);
  Eigen::Matrix<double, N, 1> r_bound;
  for (int i = 0; i < N; ++i) {
    double ax = 0.0;
    for (int k = 0; k < N; ++k) ax += std::abs(A(i, k)) * modulus(to_double(xq[k]));
    const double scale = (ax + modulus(lambda_d) * modulus(to_double(xq[i]))) * (1.0 + 4.0 * u);
    r_bound(i) = (modulus(to_double(r[i])) * (1.0 + 4.0 * u) + (2 * N + 6) * uq * scale * 1.01);
  }
  const double grow = 1.0 + (4 * N + 8) * u;  // rounding of the double sums of products below
  const Eigen::Matrix<double, N, N> R_abs = R.cwiseAbs();
  const double alpha = (R_abs * r_bound).maxCoeff() * grow;
  const double gamma = R_abs.rowwise().sum().maxCoeff() * grow;
  // ||I - R M_exact|| <= ||fl(I - R M)|| + gamma_(2N+4) (1 + || |R| |M| ||) + ||R|| ||M_exact - M||,
  // M_exact - M: the rounding of l (diagonal) and of x (column s) to double.
  const ComplexMatrix E = ComplexMatrix::Identity() - R * M;
  const double product = (R_abs * M.cwiseAbs()).rowwise().sum().maxCoeff() * grow;
  double x_max = 0.0;
  for (int i = 0; i < N; ++i) x_max = std::max(x_max, modulus(to_double(xq[i])));
  const double beta = (E.cwiseAbs().rowwise().sum().maxCoeff() + (2 * N + 4) * 2.0 * u * (1.0 + product) +
                       gamma * 2.0 * u * (modulus(lambda_d) + x_max)) *
                      grow;
  if (!(beta < 1.0) || !std::isfinite(alpha) || !std::isfinite(gamma)) return out;
  const double discriminant = (1.0 - beta) * (1.0 - beta) - 4.0 * alpha * gamma;
  if (!(discriminant > 0.0)) return out;
  // The smaller root of gamma rho^2 - (1 - beta) rho + alpha, enlarged so that the inequality holds
  // with a margin far above the rounding of its own evaluation.
  const double rho = (2.0 * alpha / ((1.0 - beta) + std::sqrt(discriminant))) * (1.0 + 1e-6) +
                     std::numeric_limits<double>::min();
  if (!(alpha + beta * rho + gamma * rho * rho <= rho)) return out;
  // The disc around lambda_d, the extended l rounded to double: |l - lambda_d| <= u (|re| + |im|).
  out.center = lambda_d;
  out.radius = (rho + u * (std::abs(lambda_d.real()) + std::abs(lambda_d.imag()))) * (1.0 + 4.0 * u);
  out.unique = beta + 2.0 * gamma * rho < 1.0;
  return out;
}

}  // namespace liftdyn::numerics
