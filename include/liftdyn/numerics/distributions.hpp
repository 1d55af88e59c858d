#pragma once
/// \file distributions.hpp
/// Univariate input distributions of the uncertainty study (normal, lognormal, uniform, triangular),
/// optionally truncated to [lower, upper], sampled by the inverse CDF from a uniform number in (0, 1):
/// x = F^-1(F(lower) + u (F(upper) - F(lower))). The map u -> x is deterministic, so a sample is a
/// pure function of its uniform number (counter_rng.hpp).

#include <limits>
#include <string>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// Standard normal CDF Phi(z) = erfc(-z / sqrt 2) / 2.
double normal_cdf(double z);
/// Standard normal quantile Phi^-1(p), p in (0, 1): Wichura's AS 241 (PPND16), relative error about
/// 1e-16, rational functions and one log, no iteration. Throws std::invalid_argument outside (0, 1).
double normal_quantile(double p);

/// Names (EnumNames below): "normal", "lognormal", "uniform", "triangular", as in a spec file.
enum class DistributionKind { kNormal, kLognormal, kUniform, kTriangular };

/// A distribution and its truncation. Build with the factories; they check the parameters.
class Distribution {
 public:
  /// Normal with mean and standard deviation sd > 0.
  static Distribution normal(double mean, double sd);
  /// Lognormal: ln x normal with median `median` > 0 (x = median exp(sigma z)) and sigma > 0.
  static Distribution lognormal(double median, double sigma);
  /// Uniform on [low, high], low < high.
  static Distribution uniform(double low, double high);
  /// Triangular on [low, high] with its mode in [low, high], low < high.
  static Distribution triangular(double low, double mode, double high);

  /// The same distribution conditioned on [lower, upper] (intersected with its support). Throws
  /// std::invalid_argument when the interval has zero probability.
  Distribution truncated(double lower, double upper) const;
  /// The distribution of factor X, factor > 0 (finite), truncation included: every location and scale
  /// parameter and both truncation ends times factor; lognormal sigma, F(lower) and F(upper) unchanged.
  /// Throws std::invalid_argument for a factor not finite > 0.
  Distribution scaled(double factor) const;

  /// The (truncated) quantile at u in (0, 1).
  double sample(double u) const;
  /// The CDF F(x) of the untruncated distribution.
  double cdf(double x) const;
  /// The survival function S(x) = 1 - F(x) of the untruncated distribution, formed without the
  /// cancellation of 1 - F in the upper tail (normal: Phi(-z)).
  double survival(double x) const;
  /// The density f(x) of the untruncated distribution [1/unit of x] (0 outside its support).
  double density(double x) const;
  /// The untruncated quantile F^-1(p), p in (0, 1) (unchecked: callers keep p inside).
  double quantile(double p) const;
  /// The untruncated upper quantile S^-1(q) = F^-1(1 - q), q in (0, 1), from q itself: accurate for q
  /// far below the spacing of doubles near 1 (normal: mean - sd Phi^-1(q)).
  double upper_quantile(double q) const;
  /// F(lower) and F(upper): the untruncated probability below and above the truncation.
  double cdf_lower() const { return cdf_lower_; }
  double cdf_upper() const { return cdf_upper_; }
  /// Mean of the untruncated distribution.
  double untruncated_mean() const;

  DistributionKind kind() const { return kind_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  /// "normal(3e+07, 1.5e+06)" etc., with "truncated to [a, b]" where truncated.
  std::string describe() const;

 private:
  Distribution(DistributionKind kind, double p1, double p2, double p3);

  DistributionKind kind_;
  double p1_, p2_, p3_;
  double lower_ = -std::numeric_limits<double>::infinity();
  double upper_ = std::numeric_limits<double>::infinity();
  double cdf_lower_ = 0.0, cdf_upper_ = 1.0;
};

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::DistributionKind (enum_names.hpp): the `distribution` column of a spec file.
template <>
struct EnumNames<numerics::DistributionKind> {
  static constexpr const char* kWhat = "distribution";
  static constexpr std::array kEntries{std::pair{numerics::DistributionKind::kNormal, "normal"},
                                       std::pair{numerics::DistributionKind::kLognormal, "lognormal"},
                                       std::pair{numerics::DistributionKind::kUniform, "uniform"},
                                       std::pair{numerics::DistributionKind::kTriangular, "triangular"}};
};

}  // namespace liftdyn
