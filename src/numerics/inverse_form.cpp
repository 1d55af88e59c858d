#include "liftdyn/numerics/inverse_form.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

double norm(const std::vector<double>& v) {
  return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
}

/// Smallest arc step tried before the descent counts as stalled.
constexpr double kSmallestArcStep = 0x1p-30;

/// beta (v / |v|) into out; false when v = 0 or not finite.
bool on_sphere(const std::vector<double>& v, double beta, std::vector<double>& out) {
  const double n = norm(v);
  if (!(n > 0.0 && std::isfinite(n))) return false;
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = beta * v[i] / n;
  return true;
}

bool usable_value(double g, const std::vector<double>& gradient) {
  const double n = norm(gradient);
  return std::isfinite(g) && n > 0.0 && std::isfinite(n);
}

}  // namespace

void InverseFormOptions::validate() const {
  if (max_iterations < 1)
    throw std::invalid_argument(fmt::format("inverse FORM: iterations must be >= 1, got {}", max_iterations));
  if (!(tolerance > 0.0 && tolerance < 0.1))
    throw std::invalid_argument(
        fmt::format("inverse FORM: tolerance must be in (0, 0.1), got {}", tolerance));
}

PerformanceMeasure performance_measure(const StandardLimitState& limit, double beta_t,
                                       const InverseFormOptions& options) {
  options.validate();
  if (!(std::isfinite(beta_t) && beta_t >= 0.0))
    throw std::invalid_argument(
        fmt::format("inverse FORM: beta target must be finite and >= 0, got {}", beta_t));
  const auto n = static_cast<std::size_t>(limit.dimension);
  PerformanceMeasure r;
  r.u.assign(n, 0.0);
  r.gradient.assign(n, 0.0);
  r.g = limit.value_and_gradient(r.u, r.gradient);
  if (!usable_value(r.g, r.gradient)) return r;  // degenerate
  if (beta_t == 0.0) {
    r.status = InverseFormStatus::kConverged;
    return r;
  }
  std::vector<double> direction(n), next(n), trial(n), gradient(n);
  for (std::size_t i = 0; i < n; ++i) direction[i] = -r.gradient[i];
  on_sphere(direction, beta_t, r.u);
  r.g = limit.value_and_gradient(r.u, r.gradient);
  for (r.iterations = 1;; ++r.iterations) {
    if (!usable_value(r.g, r.gradient)) {
      r.status = InverseFormStatus::kDegenerate;
      return r;
    }
    for (std::size_t i = 0; i < n; ++i) direction[i] = -r.gradient[i];
    on_sphere(direction, beta_t, next);
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) change = std::max(change, std::abs(next[i] - r.u[i]));
    if (change <= options.tolerance * (1.0 + beta_t)) {
      r.status = InverseFormStatus::kConverged;
      return r;
    }
    if (r.iterations == options.max_iterations) {
      r.status = InverseFormStatus::kNotConverged;
      return r;
    }
    // The AMV step, or the arc point beta_t (u + t (next - u)) / |...| with the largest t = 2^-k that
    // lowers g.
    double g = limit.value_and_gradient(next, gradient);
    for (double t = 0.5; !(std::isfinite(g) && g < r.g) && t >= kSmallestArcStep; t *= 0.5) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = r.u[i] + t * (next[i] - r.u[i]);
      if (!on_sphere(trial, beta_t, trial)) break;
      g = limit.value_and_gradient(trial, gradient);
      next = trial;
    }
    if (!(std::isfinite(g) && g < r.g)) {
      r.status = InverseFormStatus::kStalled;
      return r;
    }
    r.u = next;
    r.g = g;
    r.gradient = gradient;
  }
}

}  // namespace liftdyn::numerics
