#include "liftdyn/numerics/pareto_tail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace liftdyn::numerics {
namespace {

/// Zhang & Stephens (2009) estimate of k from exceedances x > 0 (ascending), as in PSIS: a grid of m
/// values theta_j = b_j of the profile likelihood in theta = -k / sigma, the posterior-mean theta from
/// their likelihood weights, k = mean log(1 - theta x), then the weak prior (Vehtari et al. 2024,
/// App. C; their sign convention: k > 0 is a heavy tail).
double zhang_stephens_shape(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  const int m = 30 + static_cast<int>(std::sqrt(n));
  const double quarter = x[static_cast<std::size_t>(n / 4.0 + 0.5) - 1];
  std::vector<double> theta(static_cast<std::size_t>(m)), log_l(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    theta[jj] = (1.0 - std::sqrt(m / (j + 0.5))) / (3.0 * quarter) + 1.0 / x.back();
    double s = 0.0;
    for (const double v : x) s += std::log1p(-theta[jj] * v);
    const double k = s / n;
    log_l[jj] = n * (std::log(-theta[jj] / k) - k - 1.0);
  }
  // Weights w_j = 1 / sum_i exp(l_i - l_j); those below 10 eps are dropped and the rest renormalised.
  double theta_sum = 0.0, weight_sum = 0.0;
  for (std::size_t j = 0; j < theta.size(); ++j) {
    double den = 0.0;
    for (const double l : log_l) den += std::exp(l - log_l[j]);
    const double w = 1.0 / den;
    if (!(w >= 10.0 * std::numeric_limits<double>::epsilon())) continue;
    theta_sum += theta[j] * w;
    weight_sum += w;
  }
  const double theta_mean = theta_sum / weight_sum;
  double s = 0.0;
  for (const double v : x) s += std::log1p(-theta_mean * v);
  const double k = s / n;
  return (n * k + 10.0 * 0.5) / (n + 10.0);
}

}  // namespace

std::size_t pareto_tail_length(std::size_t n) {
  const double nd = static_cast<double>(n);
  return static_cast<std::size_t>(std::ceil(std::min(0.2 * nd, 3.0 * std::sqrt(nd))));
}

double pareto_tail_shape(std::vector<double> values) {
  const std::size_t n = values.size();
  const std::size_t tail = pareto_tail_length(n);
  if (tail < kMinimumParetoTail || tail >= n) {
    throw std::invalid_argument("pareto_tail_shape needs >= " + std::to_string(kMinimumParetoValues) +
                                " values (a tail of " + std::to_string(kMinimumParetoTail) + "), got " +
                                std::to_string(n));
  }
  std::sort(values.begin(), values.end());
  const double cut = values[n - tail - 1];
  std::vector<double> x;
  for (std::size_t j = n - tail; j < n; ++j) {
    if (values[j] > cut) x.push_back(values[j] - cut);
  }
  if (x.size() < kMinimumParetoTail) return -INFINITY;
  return zhang_stephens_shape(x);
}

double pareto_tail_shape_both(const std::vector<double>& values) {
  std::vector<double> negated(values.size());
  std::transform(values.begin(), values.end(), negated.begin(), [](double v) { return -v; });
  return std::max(pareto_tail_shape(values), pareto_tail_shape(std::move(negated)));
}

double pareto_shape_threshold(double n) { return 1.0 - 1.0 / std::log10(n); }

}  // namespace liftdyn::numerics
