#include "liftdyn/numerics/distributions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kSqrt2Pi = 2.50662827463100050242;

/// Acklam's rational approximation of Phi^-1 (relative error < 1.15e-9).
double acklam_quantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  if (p < kLow) return tail(std::sqrt(-2.0 * std::log(p)));
  if (p > 1.0 - kLow) return -tail(std::sqrt(-2.0 * std::log1p(-p)));
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / kSqrt2); }

double normal_quantile(double p) {
  require(p > 0.0 && p < 1.0, fmt::format("normal quantile: p must be in (0, 1), got {}", p));
  const double x = acklam_quantile(p);
  // One Halley step on e = Phi(x) - p; above the median as (1 - p) - (1 - Phi(x)), the upper tail.
  const double e = x > 0.0 ? (1.0 - p) - 0.5 * std::erfc(x / kSqrt2) : normal_cdf(x) - p;
  const double u = e * kSqrt2Pi * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

const char* distribution_kind_name(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::kNormal:
      return "normal";
    case DistributionKind::kLognormal:
      return "lognormal";
    case DistributionKind::kUniform:
      return "uniform";
    case DistributionKind::kTriangular:
      return "triangular";
  }
  return "?";
}

Distribution::Distribution(DistributionKind kind, double p1, double p2, double p3)
    : kind_(kind), p1_(p1), p2_(p2), p3_(p3) {}

Distribution Distribution::normal(double mean, double sd) {
  require(finite(mean), fmt::format("normal: mean must be finite, got {}", mean));
  require(finite(sd) && sd > 0.0, fmt::format("normal: sd must be finite and > 0, got {}", sd));
  return Distribution(DistributionKind::kNormal, mean, sd, 0.0);
}

Distribution Distribution::lognormal(double median, double sigma) {
  require(finite(median) && median > 0.0,
          fmt::format("lognormal: median must be finite and > 0, got {}", median));
  require(finite(sigma) && sigma > 0.0, fmt::format("lognormal: sigma must be finite and > 0, got {}", sigma));
  Distribution d(DistributionKind::kLognormal, median, sigma, 0.0);
  d.lower_ = 0.0;
  return d;
}

Distribution Distribution::uniform(double low, double high) {
  require(finite(low) && finite(high) && low < high,
          fmt::format("uniform: needs finite low < high, got low = {}, high = {}", low, high));
  Distribution d(DistributionKind::kUniform, low, high, 0.0);
  d.lower_ = low;
  d.upper_ = high;
  return d;
}

Distribution Distribution::triangular(double low, double mode, double high) {
  require(finite(low) && finite(mode) && finite(high) && low < high && low <= mode && mode <= high,
          fmt::format("triangular: needs finite low <= mode <= high, low < high, got {}, {}, {}", low, mode,
                      high));
  Distribution d(DistributionKind::kTriangular, low, mode, high);
  d.lower_ = low;
  d.upper_ = high;
  return d;
}

Distribution Distribution::truncated(double lower, double upper) const {
  Distribution d = *this;
  d.lower_ = std::max(lower_, lower);
  d.upper_ = std::min(upper_, upper);
  d.cdf_lower_ = cdf(d.lower_);
  d.cdf_upper_ = cdf(d.upper_);
  require(d.lower_ < d.upper_ && d.cdf_lower_ < d.cdf_upper_,
          fmt::format("{}: truncation to [{}, {}] leaves no probability", describe(), lower, upper));
  return d;
}

double Distribution::cdf(double x) const {
  if (std::isinf(x)) return x > 0.0 ? 1.0 : 0.0;
  switch (kind_) {
    case DistributionKind::kNormal:
      return normal_cdf((x - p1_) / p2_);
    case DistributionKind::kLognormal:
      return x <= 0.0 ? 0.0 : normal_cdf(std::log(x / p1_) / p2_);
    case DistributionKind::kUniform:
      return std::clamp((x - p1_) / (p2_ - p1_), 0.0, 1.0);
    case DistributionKind::kTriangular: {
      const double a = p1_, c = p2_, b = p3_;
      if (x <= a) return 0.0;
      if (x >= b) return 1.0;
      if (x <= c) return (x - a) * (x - a) / ((b - a) * (c - a));
      return 1.0 - (b - x) * (b - x) / ((b - a) * (b - c));
    }
  }
  return 0.0;
}

double Distribution::quantile(double p) const {
  switch (kind_) {
    case DistributionKind::kNormal:
      return p1_ + p2_ * normal_quantile(p);
    case DistributionKind::kLognormal:
      return p1_ * std::exp(p2_ * normal_quantile(p));
    case DistributionKind::kUniform:
      return p1_ + p * (p2_ - p1_);
    case DistributionKind::kTriangular: {
      const double a = p1_, c = p2_, b = p3_;
      if (p < (c - a) / (b - a)) return a + std::sqrt(p * (b - a) * (c - a));
      return b - std::sqrt((1.0 - p) * (b - a) * (b - c));
    }
  }
  return 0.0;
}

double Distribution::sample(double u) const {
  const double p = std::clamp(cdf_lower_ + u * (cdf_upper_ - cdf_lower_), std::numeric_limits<double>::min(),
                              std::nextafter(1.0, 0.0));
  // Rounding in F and F^-1 could step a hair outside the truncation; keep the sample inside.
  return std::clamp(quantile(p), lower_, upper_);
}

double Distribution::untruncated_mean() const {
  switch (kind_) {
    case DistributionKind::kNormal:
      return p1_;
    case DistributionKind::kLognormal:
      return p1_ * std::exp(0.5 * p2_ * p2_);
    case DistributionKind::kUniform:
      return 0.5 * (p1_ + p2_);
    case DistributionKind::kTriangular:
      return (p1_ + p2_ + p3_) / 3.0;
  }
  return 0.0;
}

std::string Distribution::describe() const {
  std::string text = kind_ == DistributionKind::kTriangular
                         ? fmt::format("triangular({:g}, {:g}, {:g})", p1_, p2_, p3_)
                         : fmt::format("{}({:g}, {:g})", distribution_kind_name(kind_), p1_, p2_);
  if (cdf_lower_ > 0.0 || cdf_upper_ < 1.0) text += fmt::format(" truncated to [{:g}, {:g}]", lower_, upper_);
  return text;
}

}  // namespace liftdyn::numerics
