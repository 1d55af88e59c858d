#include "liftdyn/numerics/binomial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

/// The continued fraction of I_x(a, b) (DLMF 8.17.22) by the modified Lentz method, for
/// x < (a + 1) / (a + b + 2). It needs about sqrt(max(a, b)) terms near the mean; the limit allows
/// 1e12 trials.
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  const long max_terms = 1000 + static_cast<long>(20.0 * std::sqrt(std::max(a, b)));
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (long m = 1; m <= max_terms; ++m) {
    const double md = static_cast<double>(m);
    for (int half = 0; half < 2; ++half) {
      // d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)), d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m +
      // 1))
      const double num = half == 0 ? md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md))
                                   : -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
      d = 1.0 + num * d;
      if (std::fabs(d) < kTiny) d = kTiny;
      c = 1.0 + num / c;
      if (std::fabs(c) < kTiny) c = kTiny;
      d = 1.0 / d;
      h *= d * c;
      if (half == 1 && std::fabs(d * c - 1.0) < kEps) return h;
    }
  }
  throw std::runtime_error(
      fmt::format("incomplete beta: no convergence for a = {}, b = {}, x = {}", a, b, x));
}

/// The x in [0, 1] where the increasing function f crosses `target`, by bisection to the last bit.
template <class F>
double bisect_unit(F f, double target) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void require_alpha(double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw std::invalid_argument(fmt::format("alpha must be in (0, 1), got {}", alpha));
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0.0 && b > 0.0 && x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("incomplete beta needs a, b > 0 and x in [0, 1], got {}, {}, {}", a, b, x));
  }
  if (x == 0.0 || x == 1.0) return x;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - regularized_incomplete_beta(b, a, 1.0 - x);
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
}

double binomial_cdf(std::uint64_t k, std::uint64_t n, double p) {
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument(fmt::format("binomial p must be in [0, 1], got {}", p));
  if (k >= n) return 1.0;
  return regularized_incomplete_beta(static_cast<double>(n - k), static_cast<double>(k) + 1.0, 1.0 - p);
}

BinomialInterval clopper_pearson(std::uint64_t k, std::uint64_t n, double alpha) {
  require_alpha(alpha);
  if (n == 0 || k > n)
    throw std::invalid_argument(fmt::format("need 0 <= k <= n, n >= 1, got k = {}, n = {}", k, n));
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  BinomialInterval r;
  // P(B >= k) = I_p(k, n - k + 1) increases with p; P(B <= k) = 1 - I_p(k + 1, n - k) decreases.
  r.lower = k == 0 ? 0.0
                   : bisect_unit([&](double p) { return regularized_incomplete_beta(kd, nd - kd + 1.0, p); },
                                 0.5 * alpha);
  r.upper = k == n ? 1.0
                   : bisect_unit([&](double p) { return regularized_incomplete_beta(kd + 1.0, nd - kd, p); },
                                 1.0 - 0.5 * alpha);
  return r;
}

QuantileRanks quantile_ranks(double p, std::uint64_t n, double alpha) {
  require_alpha(alpha);
  if (!(p > 0.0 && p < 1.0) || n == 0) {
    throw std::invalid_argument(
        fmt::format("quantile ranks need p in (0, 1) and n >= 1, got p = {}, n = {}", p, n));
  }
  const double tail = 0.5 * alpha;
  QuantileRanks r;
  // Lower: the largest l in 1..n with cdf(l - 1) <= tail (cdf increases with l).
  if (binomial_cdf(0, n, p) <= tail) {
    std::uint64_t good = 1, bad = n + 1;  // cdf(good - 1) <= tail < cdf(bad - 1) (cdf(n) = 1)
    while (bad - good > 1) {
      const std::uint64_t mid = good + (bad - good) / 2;
      (binomial_cdf(mid - 1, n, p) <= tail ? good : bad) = mid;
    }
    r.lower = good;
  }
  // Upper: the smallest u in 1..n with 1 - cdf(u - 1) <= tail, i.e. cdf(u - 1) >= 1 - tail.
  if (binomial_cdf(n - 1, n, p) >= 1.0 - tail) {
    std::uint64_t bad = 0, good = n;  // cdf(bad - 1) < 1 - tail <= cdf(good - 1), cdf(-1) = 0
    while (good - bad > 1) {
      const std::uint64_t mid = bad + (good - bad) / 2;
      (binomial_cdf(mid - 1, n, p) >= 1.0 - tail ? good : bad) = mid;
    }
    r.upper = good;
  }
  return r;
}

}  // namespace liftdyn::numerics
