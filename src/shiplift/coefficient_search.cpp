#include "liftdyn/shiplift/coefficient_search.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {
namespace {

/// Lower end actually evaluated, after checking the interval.
double checked_lower_end(double a_min, double a_max) {
  detail::require_non_negative("a_min", a_min);
  const double lower = std::max(a_min, kSmallestDistance);
  if (!std::isfinite(a_max) || !(a_max > lower)) {
    throw std::invalid_argument(fmt::format(
        "the interval a_min = {} to a_max = {} m is empty or inverted (a_max must be finite and > max(a_min, "
        "{}))",
        a_min, a_max, kSmallestDistance));
  }
  return lower;
}

double stiffness_determinant(const LiftParameters& p, double a, ModelVariant variant) {
  return assemble_second_order(p, a, variant).S.partialPivLu().determinant();
}

}  // namespace

PolynomialCoefficients coefficients_at(const LiftParameters& p, double a, ModelVariant variant) {
  return characteristic_polynomial(eigenvalues(state_matrix(p, a, variant)));
}

std::vector<CoefficientMinimum> minimize_coefficients(const LiftParameters& p,
                                                      const CoefficientSearchOptions& options) {
  p.validate();
  const double lower = checked_lower_end(options.a_min, options.a_max);
  const PolynomialCoefficients scales =
      coefficient_scales(eigenvalues(state_matrix(p, 0.5 * (lower + options.a_max), options.variant)));
  constexpr int count = kLastSearchedCoefficient - kFirstSearchedCoefficient + 1;
  std::vector<CoefficientMinimum> minima(count);
  numerics::parallel_for(count, numerics::resolve_threads(options.threads, count, "minimize_coefficients"),
                         [&](std::size_t k) {
                           CoefficientMinimum& m = minima[k];
                           m.i = kFirstSearchedCoefficient + static_cast<int>(k);
                           m.scale = scales(m.i);
                           const auto objective = [&](const std::vector<double>& a) {
                             return coefficients_at(p, a[0], options.variant)(m.i) / m.scale;
                           };
                           const numerics::BoxMinimum best =
                               numerics::minimize_on_box(objective, {lower}, {options.a_max}, options.search);
                           m.argmin = best.x[0];
                           m.min = best.f * m.scale;
                           m.summary = best.summary;
                           // An argmin whose value cannot be told from the value at an end of the
                           // interval (within the coefficients' accuracy) is reported at that end: the
                           // requested one, a = a_min even where the model is evaluated at kSmallestDistance.
                           for (const auto& [evaluated, reported] :
                                {std::pair{lower, options.a_min}, {options.a_max, options.a_max}}) {
                             const double at_end = coefficients_at(p, evaluated, options.variant)(m.i);
                             if (std::abs(at_end - m.min) <= kCoefficientZeroRatio * m.scale) {
                               m.argmin = reported;
                               m.min = std::min(m.min, at_end);
                               break;
                             }
                           }
                         });
  return minima;
}

CoefficientCurve coefficient_curve(const LiftParameters& p, double a_from, double a_to, int steps,
                                   ModelVariant variant, int threads) {
  p.validate();
  checked_lower_end(a_from, a_to);
  numerics::require_grid_points("steps", steps);
  CoefficientCurve curve;
  const auto n = static_cast<std::size_t>(steps);
  curve.a.resize(n);
  curve.b.resize(n);
  numerics::parallel_for(n, numerics::resolve_threads(threads, n, "coefficient_curve"), [&](std::size_t k) {
    curve.a[k] = numerics::grid_point(a_from, a_to, k, n);
    curve.b[k] = coefficients_at(p, std::max(curve.a[k], kSmallestDistance), variant);
  });
  return curve;
}

std::optional<double> EvenQuadratic::positive_root() const {
  if (!(c0 < 0.0 && c2 > 0.0)) return std::nullopt;
  return std::sqrt(-c0 / c2);
}

EvenQuadratic stiffness_determinant_quadratic(const LiftParameters& p, ModelVariant variant) {
  const double a1 = a_dprime_eq29(p), a2 = 2.0 * a1;
  const double d1 = stiffness_determinant(p, a1, variant), d2 = stiffness_determinant(p, a2, variant);
  EvenQuadratic q;
  q.c2 = (d2 - d1) / (a2 * a2 - a1 * a1);
  q.c0 = d1 - q.c2 * a1 * a1;
  return q;
}

std::optional<double> a_cr_static_closed_form(const LiftParameters& p, ModelVariant variant) {
  return stiffness_determinant_quadratic(p, variant).positive_root();
}

numerics::RootSearchResult b14_root(const LiftParameters& p, const CoefficientSearchOptions& options) {
  p.validate();
  numerics::RootSearchOptions search;
  search.a_min = checked_lower_end(options.a_min, options.a_max);
  search.a_max = options.a_max;
  // numerics::find_largest_root() wants g < 0 on the stable side (large a, b14 > 0).
  return numerics::find_largest_root(
      [&](double a) { return -coefficients_at(p, a, options.variant)(kPolynomialDegree); }, search);
}

B14RootCheck b14_root_check(const LiftParameters& p, const CoefficientSearchOptions& options) {
  B14RootCheck check;
  check.root = b14_root(p, options);
  if (check.root.status == numerics::RootStatus::kConverged) check.b14_zero = check.root.root;
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  check.a_cr_static = a_cr_static(p, critical).value();
  if (check.b14_zero && check.a_cr_static)
    check.relative_difference = std::abs(*check.b14_zero - *check.a_cr_static) / *check.a_cr_static;
  return check;
}

template <>
const FieldTable<CoefficientMinimum>& field_table<CoefficientMinimum>() {
  using R = const CoefficientMinimum&;
  static const FieldTable<CoefficientMinimum> table = {
      {"i", "", [](R m) -> FieldValue { return std::int64_t{m.i}; }},
      {"min", "1/s^i", [](R m) { return field_number(m.min); }},
      {"argmin", "m", [](R m) { return field_number(m.argmin); }},
      {"scale", "1/s^i", [](R m) { return field_number(m.scale); }},
      {"status", "", [](R m) { return field_enum(m.summary.status); }},
      {"evaluations", "",
       [](R m) -> FieldValue {
         return std::int64_t{m.summary.global_evaluations + m.summary.local_evaluations};
       }},
  };
  return table;
}

template <>
const FieldTable<B14RootCheck>& field_table<B14RootCheck>() {
  using R = const B14RootCheck&;
  static const FieldTable<B14RootCheck> table = {
      {"b14_root", "m", [](R c) { return field_number(c.b14_zero); }},
      {"b14_root_status", "", [](R c) { return field_enum(c.root.status); }},
      {"a_cr_static", "m", [](R c) { return field_number(c.a_cr_static); }},
      {"root_relative_difference", "-", [](R c) { return field_number(c.relative_difference); }},
  };
  return table;
}

namespace {

/// b_I of a point of the curve.
template <int I>
FieldValue coefficient(const CoefficientCurvePoint& point) {
  return field_number(point.b(I));
}

}  // namespace

template <>
const FieldTable<CoefficientCurvePoint>& field_table<CoefficientCurvePoint>() {
  static_assert(kFirstSearchedCoefficient == 10 && kLastSearchedCoefficient == 14,
                "one column per searched coefficient");
  static const FieldTable<CoefficientCurvePoint> table = {
      {"a", "m", [](const CoefficientCurvePoint& point) { return field_number(point.a); }},
      {"b10", "1/s^10", &coefficient<10>},
      {"b11", "1/s^11", &coefficient<11>},
      {"b12", "1/s^12", &coefficient<12>},
      {"b13", "1/s^13", &coefficient<13>},
      {"b14", "1/s^14", &coefficient<14>},
  };
  return table;
}

}  // namespace liftdyn
