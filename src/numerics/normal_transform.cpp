#include "liftdyn/numerics/normal_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace liftdyn::numerics {
namespace {

/// p clamped into (0, 1) for the quantiles.
double open_unit(double p) {
  return std::clamp(p, std::numeric_limits<double>::min(), std::nextafter(1.0, 0.0));
}

/// F(upper) - F(lower), from S where the truncation lies in the upper tail (no cancellation of 1 - F).
double truncated_mass(const Distribution& d) {
  return d.cdf_lower() <= 0.5 ? d.cdf_upper() - d.cdf_lower() : d.survival(d.lower()) - d.survival(d.upper());
}

}  // namespace

double normal_density(double u) { return 0.39894228040143267794 * std::exp(-0.5 * u * u); }

double from_standard_normal(const Distribution& d, double u) {
  const double mass = truncated_mass(d);
  const double x = u <= 0.0 ? d.quantile(open_unit(d.cdf_lower() + normal_cdf(u) * mass))
                            : d.upper_quantile(open_unit(d.survival(d.upper()) + normal_cdf(-u) * mass));
  return std::clamp(x, d.lower(), d.upper());
}

double to_standard_normal(const Distribution& d, double x) {
  x = std::clamp(x, d.lower(), d.upper());
  const double mass = truncated_mass(d);
  const double p = (d.cdf(x) - d.cdf_lower()) / mass;
  if (p <= 0.5) return normal_quantile(open_unit(p));
  return -normal_quantile(open_unit((d.survival(x) - d.survival(d.upper())) / mass));
}

double from_standard_normal_derivative(const Distribution& d, double u) {
  const double ft = d.density(from_standard_normal(d, u)) / truncated_mass(d);
  const double dxdu = normal_density(u) / ft;
  return std::isfinite(dxdu) ? dxdu : 0.0;
}

}  // namespace liftdyn::numerics
