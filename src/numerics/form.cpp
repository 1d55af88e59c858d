#include "liftdyn/numerics/form.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "liftdyn/numerics/distributions.hpp"

namespace liftdyn::numerics {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}
double norm(const std::vector<double>& a) { return std::sqrt(dot(a, a)); }

/// Armijo's sufficient-decrease fraction and the smallest step tried.
constexpr double kArmijo = 1e-4;
constexpr double kSmallestStep = 0x1p-30;
/// |d| below this times 1 + |u|: the full step without the line search.
constexpr double kLocalStep = 1e-6;

DesignPoint make_point(const std::vector<double>& u, double g, const std::vector<double>& gradient,
                       double g_origin, int iterations) {
  DesignPoint p;
  p.u = u;
  p.g = g;
  p.gradient = gradient;
  const double r = norm(u);
  p.beta = g_origin >= 0.0 ? r : -r;
  const double gn = norm(gradient);
  p.alpha.resize(gradient.size());
  for (std::size_t i = 0; i < gradient.size(); ++i) p.alpha[i] = gn > 0.0 ? -gradient[i] / gn : 0.0;
  p.iterations = iterations;
  return p;
}

}  // namespace

void FormOptions::validate() const {
  if (max_iterations < 1)
    throw std::invalid_argument(fmt::format("FORM: iterations must be >= 1, got {}", max_iterations));
  if (!(tolerance > 0.0 && tolerance < 0.1))
    throw std::invalid_argument(fmt::format("FORM: tolerance must be in (0, 0.1), got {}", tolerance));
  if (max_design_points < 1)
    throw std::invalid_argument(fmt::format("FORM: design points must be >= 1, got {}", max_design_points));
  if (!(max_beta_gap > 0.0))
    throw std::invalid_argument(fmt::format("FORM: beta gap must be > 0, got {}", max_beta_gap));
}

double FormResult::pf() const {
  double sum = 0.0;
  for (const DesignPoint& p : points) sum += normal_cdf(-p.beta);
  return std::min(sum, 1.0);
}

double FormResult::beta() const {
  const double p = pf();
  if (p <= 0.0) return kMaxStandardNormalRadius;
  if (p >= 1.0) return -kMaxStandardNormalRadius;
  return -normal_quantile(p);
}

FormResult form_search(const StandardLimitState& limit, const std::vector<double>& start,
                       const FormOptions& options) {
  options.validate();
  const auto n = static_cast<std::size_t>(limit.dimension);
  if (start.size() != n) throw std::invalid_argument("FORM: the start point has the wrong dimension");
  FormResult result;
  const std::vector<double> origin(n, 0.0);
  result.g_origin = limit.value(origin);
  ++result.evaluations;
  const double g_scale = std::abs(result.g_origin) > 0.0 ? std::abs(result.g_origin) : 1.0;
  std::vector<double> u = start, gradient(n), trial(n), d(n);
  double g = limit.value_and_gradient(u, gradient);
  ++result.evaluations;
  for (int it = 0;; ++it) {
    const double gn2 = dot(gradient, gradient);
    if (!std::isfinite(g) || !(gn2 > 0.0) || !std::isfinite(gn2)) {
      result.status = FormStatus::kDegenerate;
      result.points = {make_point(u, g, gradient, result.g_origin, it)};
      return result;
    }
    const double gn = std::sqrt(gn2), r = norm(u);
    // Part of u orthogonal to grad g: zero at a design point (u parallel to -grad g).
    const double along = dot(u, gradient) / gn;
    double orthogonal2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double e = u[i] - along * gradient[i] / gn;
      orthogonal2 += e * e;
    }
    if (std::abs(g) <= options.tolerance * g_scale &&
        std::sqrt(orthogonal2) <= options.tolerance * (1.0 + r)) {
      result.status = FormStatus::kConverged;
      result.points = {make_point(u, g, gradient, result.g_origin, it)};
      return result;
    }
    if (r > kMaxStandardNormalRadius) {
      result.status = FormStatus::kNotReached;
      result.points = {make_point(u, g, gradient, result.g_origin, it)};
      return result;
    }
    if (it == options.max_iterations) {
      result.status = FormStatus::kNotConverged;
      result.points = {make_point(u, g, gradient, result.g_origin, it)};
      return result;
    }
    // HL-RF direction and the Armijo step on the merit function.
    const double scale = (dot(gradient, u) - g) / gn2;
    for (std::size_t i = 0; i < n; ++i) d[i] = scale * gradient[i] - u[i];
    const double c = 2.0 * r / gn + 2.0;
    const double merit = 0.5 * r * r + c * std::abs(g);
    const double sign = g > 0.0 ? 1.0 : g < 0.0 ? -1.0 : 0.0;
    double slope = dot(u, d) + c * (sign != 0.0 ? sign * dot(gradient, d) : std::abs(dot(gradient, d)));
    slope = std::min(slope, 0.0);
    double step = 1.0;
    // Near the design point the merit's decrease (~|d|^2) drops below its rounding (~eps |u|^2): there
    // the full HL-RF step is taken, where the iteration converges locally.
    const bool local = norm(d) <= kLocalStep * (1.0 + r);
    for (;;) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = u[i] + step * d[i];
      if (local) break;
      const double gt = limit.value(trial);
      ++result.evaluations;
      if ((std::isfinite(gt) &&
           0.5 * dot(trial, trial) + c * std::abs(gt) <= merit + kArmijo * step * slope) ||
          step <= kSmallestStep)
        break;
      step *= 0.5;
    }
    u = trial;
    g = limit.value_and_gradient(u, gradient);
    ++result.evaluations;
  }
}

FormResult form(const StandardLimitState& limit, const FormOptions& options) {
  options.validate();
  const auto n = static_cast<std::size_t>(limit.dimension);
  FormResult result = form_search(limit, std::vector<double>(n, 0.0), options);
  if (options.max_design_points == 1 || result.status != FormStatus::kConverged) return result;
  const DesignPoint first = result.points.front();
  std::vector<std::vector<double>> starts;
  std::vector<double> mirror(n);
  for (std::size_t i = 0; i < n; ++i) mirror[i] = -first.u[i];
  starts.push_back(mirror);
  for (std::size_t i = 0; i < n; ++i) {
    for (double s : {1.0, -1.0}) {
      std::vector<double> axis(n, 0.0);
      axis[i] = s * std::max(std::abs(first.beta), 1.0);
      starts.push_back(axis);
    }
  }
  for (const std::vector<double>& start : starts) {
    if (static_cast<int>(result.points.size()) >= options.max_design_points) break;
    const FormResult other = form_search(limit, start, options);
    result.evaluations += other.evaluations;
    if (other.status != FormStatus::kConverged) continue;
    const DesignPoint& p = other.points.front();
    if (p.beta > first.beta + options.max_beta_gap) continue;
    bool distinct = true;
    for (const DesignPoint& q : result.points) {
      std::vector<double> diff(n);
      for (std::size_t i = 0; i < n; ++i) diff[i] = p.u[i] - q.u[i];
      distinct = distinct &&
                 norm(diff) > kDistinctDesignPoints * std::max({1.0, std::abs(p.beta), std::abs(q.beta)});
    }
    if (distinct) result.points.push_back(p);
  }
  return result;
}

}  // namespace liftdyn::numerics
