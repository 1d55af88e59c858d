#include "liftdyn/numerics/distributions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace liftdyn::numerics {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
/// Probability mass below which a truncation is not shown by describe(), so that the description stays
/// the distribution the user gave (e.g. a normal K many standard deviations above its truncation at
/// K > 0).
constexpr double kNegligibleTruncation = 1e-12;

/// c[0] + c[1] x + ... + c[7] x^7 by Estrin's scheme: three levels of independent multiply-adds instead
/// of Horner's chain of seven, so numerator and denominator of a quantile overlap in the pipeline.
double polynomial(const double (&c)[8], double x) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double low = (c[0] + c[1] * x) + x2 * (c[2] + c[3] * x);
  const double high = (c[4] + c[5] * x) + x2 * (c[6] + c[7] * x);
  return low + x4 * high;
}

// Wichura (1988), Algorithm AS 241 (PPND16), Applied Statistics 37, 477-484: the coefficients as published.
constexpr double kA[8] = {3.3871328727963666080e0,  1.3314166789178437745e+2, 1.9715909503065514427e+3,
                          1.3731693765509461125e+4, 4.5921953931549871457e+4, 6.7265770927008700853e+4,
                          3.3430575583588128105e+4, 2.5090809287301226727e+3};
constexpr double kB[8] = {1.0,
                          4.2313330701600911252e+1,
                          6.8718700749205790830e+2,
                          5.3941960214247511077e+3,
                          2.1213794301586595867e+4,
                          3.9307895800092710610e+4,
                          2.8729085735721942674e+4,
                          5.2264952788528545610e+3};
constexpr double kC[8] = {1.42343711074968357734e0,  4.63033784615654529590e0, 5.76949722146069140550e0,
                          3.64784832476320460504e0,  1.27045825245236838258e0, 2.41780725177450611770e-1,
                          2.27238449892691845833e-2, 7.74545014278341407640e-4};
constexpr double kD[8] = {1.0,
                          2.05319162663775882187e0,
                          1.67638483018380384940e0,
                          6.89767334985100004550e-1,
                          1.48103976427480074590e-1,
                          1.51986665636164571966e-2,
                          5.47593808499534494600e-4,
                          1.05075007164441684324e-9};
constexpr double kE[8] = {6.65790464350110377720e0,  5.46378491116411436990e0,  1.78482653991729133580e0,
                          2.96560571828504891230e-1, 2.65321895265761230930e-2, 1.24266094738807843860e-3,
                          2.71155556874348757815e-5, 2.01033439929228813265e-7};
constexpr double kF[8] = {1.0,
                          5.99832206555887937690e-1,
                          1.36929880922735805310e-1,
                          1.48753612908506148525e-2,
                          7.86869131145613259100e-4,
                          1.84631831751005468180e-5,
                          1.42151175831644588870e-7,
                          2.04426310338993978564e-15};

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / kSqrt2); }

namespace {

/// Out of line and cold: the check costs the sampling loop nothing.
[[noreturn, gnu::cold, gnu::noinline]] void throw_bad_probability(double p) {
  throw std::invalid_argument(fmt::format("normal quantile: p must be in (0, 1), got {}", p));
}

/// AS 241 for p in (0, 1), unchecked: the body of normal_quantile() and of the sampling loop.
[[gnu::always_inline]] inline double quantile_in_open_unit(double p) {
  const double q = p - 0.5;
  if (std::abs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q * polynomial(kA, r) / polynomial(kB, r);
  }
  const double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
  const double x = r <= 5.0 ? polynomial(kC, r - 1.6) / polynomial(kD, r - 1.6)
                            : polynomial(kE, r - 5.0) / polynomial(kF, r - 5.0);
  return q < 0.0 ? -x : x;
}

}  // namespace

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw_bad_probability(p);
  return quantile_in_open_unit(p);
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
  require(finite(sigma) && sigma > 0.0,
          fmt::format("lognormal: sigma must be finite and > 0, got {}", sigma));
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

Distribution Distribution::scaled(double factor) const {
  require(finite(factor) && factor > 0.0, fmt::format("scale factor must be finite and > 0, got {}", factor));
  Distribution d = *this;
  d.p1_ *= factor;
  if (kind_ != DistributionKind::kLognormal) d.p2_ *= factor;  // lognormal p2 is sigma, of ln x
  d.p3_ *= factor;
  d.lower_ *= factor;
  d.upper_ *= factor;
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

double Distribution::survival(double x) const {
  if (std::isinf(x)) return x > 0.0 ? 0.0 : 1.0;
  switch (kind_) {
    case DistributionKind::kNormal:
      return normal_cdf(-(x - p1_) / p2_);
    case DistributionKind::kLognormal:
      return x <= 0.0 ? 1.0 : normal_cdf(-std::log(x / p1_) / p2_);
    case DistributionKind::kUniform:
      return std::clamp((p2_ - x) / (p2_ - p1_), 0.0, 1.0);
    case DistributionKind::kTriangular: {
      const double a = p1_, c = p2_, b = p3_;
      if (x <= a) return 1.0;
      if (x >= b) return 0.0;
      if (x >= c) return (b - x) * (b - x) / ((b - a) * (b - c));
      return 1.0 - (x - a) * (x - a) / ((b - a) * (c - a));
    }
  }
  return 0.0;
}

double Distribution::density(double x) const {
  constexpr double kInvSqrt2Pi = 0.39894228040143267794;
  switch (kind_) {
    case DistributionKind::kNormal: {
      const double z = (x - p1_) / p2_;
      return kInvSqrt2Pi * std::exp(-0.5 * z * z) / p2_;
    }
    case DistributionKind::kLognormal: {
      if (!(x > 0.0)) return 0.0;
      const double z = std::log(x / p1_) / p2_;
      return kInvSqrt2Pi * std::exp(-0.5 * z * z) / (p2_ * x);
    }
    case DistributionKind::kUniform:
      return x >= p1_ && x <= p2_ ? 1.0 / (p2_ - p1_) : 0.0;
    case DistributionKind::kTriangular: {
      const double a = p1_, c = p2_, b = p3_;
      if (x < a || x > b) return 0.0;
      if (x < c) return 2.0 * (x - a) / ((b - a) * (c - a));
      if (x > c) return 2.0 * (b - x) / ((b - a) * (b - c));
      return 2.0 / (b - a);
    }
  }
  return 0.0;
}

double Distribution::upper_quantile(double q) const {
  switch (kind_) {
    case DistributionKind::kNormal:
      return p1_ - p2_ * quantile_in_open_unit(q);
    case DistributionKind::kLognormal:
      return p1_ * std::exp(-p2_ * quantile_in_open_unit(q));
    case DistributionKind::kUniform:
      return p2_ - q * (p2_ - p1_);
    case DistributionKind::kTriangular: {
      const double a = p1_, c = p2_, b = p3_;
      if (q < (b - c) / (b - a)) return b - std::sqrt(q * (b - a) * (b - c));
      return a + std::sqrt((1.0 - q) * (b - a) * (c - a));
    }
  }
  return 0.0;
}

double Distribution::quantile(double p) const {
  switch (kind_) {
    case DistributionKind::kNormal:
      return p1_ + p2_ * quantile_in_open_unit(p);  // sample() keeps p in (0, 1)
    case DistributionKind::kLognormal:
      return p1_ * std::exp(p2_ * quantile_in_open_unit(p));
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
                         : fmt::format("{}({:g}, {:g})", enum_name(kind_), p1_, p2_);
  const bool lower_cut = cdf_lower_ > kNegligibleTruncation,
             upper_cut = cdf_upper_ < 1.0 - kNegligibleTruncation;
  if (lower_cut && upper_cut) text += fmt::format(" truncated to [{:g}, {:g}]", lower_, upper_);
  if (lower_cut && !upper_cut) text += fmt::format(" truncated to >= {:g}", lower_);
  if (!lower_cut && upper_cut) text += fmt::format(" truncated to <= {:g}", upper_);
  return text;
}

}  // namespace liftdyn::numerics
