#pragma once
/// \file root_finding.hpp
/// Scalar root finding with a self-found bracket: the largest sign change of g on (a_min, a_max],
/// located by stepping down geometrically from a_max, then refined by Brent's method.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// Outcome of a bracketed root search.
enum class RootStatus {
  kConverged,     ///< Bracket narrower than relative_tolerance * max(1, |root|); `root` is the best estimate.
  kNoSignChange,  ///< g keeps the sign of g(a_max) down to a_min.
  kBadEndpoint,   ///< g(a_max) is not < 0.
  kNonFinite,     ///< g returned NaN or inf at a probe.
  kMaxIterations,  ///< Brent did not converge in max_iterations; `root` is the best estimate.
};

/// Options of find_largest_root().
struct RootSearchOptions {
  double a_min = 1e-3;    ///< Smallest abscissa probed [same unit as a], > 0.
  double a_max = 1000.0;  ///< Largest abscissa; g(a_max) must be < 0.
  /// Ratio of successive probes a_{k+1} = a_k / step_ratio, > 1. Two roots closer than this ratio
  /// can hide each other (a sign change of g is found only if it is odd between probes).
  double step_ratio = 1.25;
  /// Brent stops when the bracket is narrower than relative_tolerance * max(1, |root|).
  double relative_tolerance = 1e-13;
  int max_iterations = 200;  ///< Brent iterations at most, > 0.

  /// Largest number of geometric probes the options may ask for, log(a_max / a_min) / log(step_ratio);
  /// more is refused (a step_ratio within 1e-12 of 1 would probe for days).
  static constexpr double kMaxProbes = 1e6;

  /// Throws std::invalid_argument("root search: step_ratio must be finite and > 1, got 1") for the
  /// first bad field: 0 < a_min < a_max finite, step_ratio > 1 with at most kMaxProbes probes,
  /// relative_tolerance finite and >= 0 (below 2 eps it acts as 2 eps), max_iterations > 0.
  void validate() const {
    auto fail = [](const char* what, double value) {
      char buffer[200];
      std::snprintf(buffer, sizeof buffer, "root search: %s, got %.17g", what, value);
      throw std::invalid_argument(buffer);
    };
    if (!(a_min > 0.0) || !std::isfinite(a_min)) fail("a_min must be finite and > 0", a_min);
    if (!(a_max > a_min) || !std::isfinite(a_max)) fail("a_max must be finite and > a_min", a_max);
    if (!(step_ratio > 1.0) || !std::isfinite(step_ratio))
      fail("step_ratio must be finite and > 1", step_ratio);
    if (std::log(a_max / a_min) / std::log(step_ratio) > kMaxProbes)
      fail("step_ratio asks for more than 1e6 probes of [a_min, a_max]", step_ratio);
    if (!(relative_tolerance >= 0.0) || !std::isfinite(relative_tolerance))
      fail("relative_tolerance must be finite and >= 0", relative_tolerance);
    if (!(max_iterations > 0)) fail("max_iterations must be > 0", max_iterations);
  }
};

struct RootSearchResult {
  RootStatus status = RootStatus::kNoSignChange;
  double root = std::numeric_limits<double>::quiet_NaN();
  double lower = 0.0, upper = 0.0;  ///< Final bracket around the root.
  int evaluations = 0;              ///< Calls of g.
};

/// Brent's method (Brent 1973, ch. 4) on a bracket [a, b] with g(a), g(b) of opposite signs (or one
/// of them zero). A bracket without a sign change, a non-finite end or g value, or max_iterations <= 0
/// is a precondition violation: std::invalid_argument naming the argument.
template <class Function>
RootSearchResult brent(Function&& g, double a, double b, double ga, double gb, double relative_tolerance,
                       int max_iterations) {
  char buffer[240];
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(ga) || !std::isfinite(gb)) {
    std::snprintf(buffer, sizeof buffer, "root bracket: a, b, g(a), g(b) must be finite, got %g, %g, %g, %g",
                  a, b, ga, gb);
    throw std::invalid_argument(buffer);
  }
  if ((ga > 0.0 && gb > 0.0) || (ga < 0.0 && gb < 0.0)) {
    std::snprintf(buffer, sizeof buffer,
                  "root bracket: g(a) and g(b) must have opposite signs, got g(%.17g) = %g, g(%.17g) = %g", a,
                  ga, b, gb);
    throw std::invalid_argument(buffer);
  }
  if (!(max_iterations > 0)) {
    std::snprintf(buffer, sizeof buffer, "root bracket: max_iterations must be > 0, got %d", max_iterations);
    throw std::invalid_argument(buffer);
  }
  RootSearchResult result;
  double c = a, gc = ga, d = b - a, e = d;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    if ((gb > 0.0) == (gc > 0.0)) {
      c = a;
      gc = ga;
      d = e = b - a;
    }
    if (std::abs(gc) < std::abs(gb)) {
      a = b;
      b = c;
      c = a;
      ga = gb;
      gb = gc;
      gc = ga;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) +
                       0.5 * relative_tolerance * std::max(1.0, std::abs(b));
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || gb == 0.0) {
      result.status = RootStatus::kConverged;
      result.root = b;
      result.lower = std::min(b, c);
      result.upper = std::max(b, c);
      return result;
    }
    if (std::abs(e) >= tol && std::abs(ga) > std::abs(gb)) {
      double p, q, r;
      const double s = gb / ga;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        q = ga / gc;
        r = gb / gc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    ga = gb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    gb = g(b);
    ++result.evaluations;
  }
  result.status = RootStatus::kMaxIterations;
  result.root = b;
  return result;
}

/// The largest root of g on [a_min, a_max] where g changes from > 0 (below) to < 0 (at a_max):
/// probes a_max, a_max / r, a_max / r^2, ... until g > 0, then refines with Brent. The options are
/// validated first (RootSearchOptions::validate).
template <class Function>
RootSearchResult find_largest_root(Function&& g, const RootSearchOptions& options) {
  options.validate();
  RootSearchResult result;
  double upper = options.a_max;
  double g_upper = g(upper);
  result.evaluations = 1;
  if (!std::isfinite(g_upper)) {
    result.status = RootStatus::kNonFinite;
    return result;
  }
  if (!(g_upper < 0.0)) {
    result.status = RootStatus::kBadEndpoint;
    return result;
  }
  while (true) {
    const double lower = upper / options.step_ratio;
    if (lower < options.a_min) {
      result.status = RootStatus::kNoSignChange;
      result.lower = result.upper = upper;
      return result;
    }
    const double g_lower = g(lower);
    ++result.evaluations;
    if (!std::isfinite(g_lower)) {
      result.status = RootStatus::kNonFinite;
      result.lower = result.upper = lower;
      return result;
    }
    if (!(g_lower < 0.0)) {
      if (g_lower == 0.0) {
        result.status = RootStatus::kConverged;
        result.root = result.lower = result.upper = lower;
        return result;
      }
      RootSearchResult refined =
          brent(g, lower, upper, g_lower, g_upper, options.relative_tolerance, options.max_iterations);
      refined.evaluations += result.evaluations;
      return refined;
    }
    upper = lower;
    g_upper = g_lower;
  }
}

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::RootStatus (enum_names.hpp).
template <>
struct EnumNames<numerics::RootStatus> {
  static constexpr const char* kWhat = "root-search status";
  static constexpr std::array kEntries{std::pair{numerics::RootStatus::kConverged, "converged"},
                                       std::pair{numerics::RootStatus::kNoSignChange, "no-sign-change"},
                                       std::pair{numerics::RootStatus::kBadEndpoint, "bad-endpoint"},
                                       std::pair{numerics::RootStatus::kNonFinite, "non-finite"},
                                       std::pair{numerics::RootStatus::kMaxIterations, "max-iterations"}};
};

}  // namespace liftdyn
