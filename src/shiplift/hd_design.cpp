#include "liftdyn/shiplift/hd_design.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"

namespace liftdyn {
namespace {

/// H, d, K by Eq. (32) and R = ratio * d / 2 written into p (in place: no copy of the name).
void apply_design(LiftParameters& p, double H, double d, const HdDesignOptions& options) {
  p.K = rope_stiffness_eq32(options.E, d, options.N, H);
  p.R = 0.5 * options.hoist_diameter_ratio * d;
  p.H = H;
  p.d = d;
  p.N = options.N;
  p.E = options.E;
}

std::optional<double> criterion_value(const LiftParameters& p, HdCriterion criterion, ModelVariant variant) {
  return criterion == HdCriterion::kEq18 ? a_cr_eq18(p) : a_cr_static_closed_form(p, variant);
}

/// a(H, d) or NaN (numerics::minimize_on_box() treats NaN as +infinity).
double objective_value(const LiftParameters& base, double H, double d, HdCriterion criterion,
                       const HdDesignOptions& o) {
  return hd_critical_distance(base, H, d, criterion, o).value_or(std::numeric_limits<double>::quiet_NaN());
}

HdVariableKkt variable_kkt(const LiftParameters& base, const HdOptimum& at, int k, const HdDesignOptions& o) {
  const double lo = k == 0 ? o.box.H_min : o.box.d_min, hi = k == 0 ? o.box.H_max : o.box.d_max;
  const double x = k == 0 ? at.H : at.d, width = hi - lo, h = kHdGradientStep * width;
  auto f = [&](double v) {
    return objective_value(base, k == 0 ? v : at.H, k == 0 ? at.d : v, at.criterion, o);
  };
  HdVariableKkt r;
  r.at_lower = x - lo <= kHdActiveTolerance * width;
  r.at_upper = hi - x <= kHdActiveTolerance * width;
  // Central differences inside, one-sided (second order, three points) pointing into the box at a bound.
  if (r.at_lower) {
    r.derivative = (-3.0 * f(lo) + 4.0 * f(lo + h) - f(lo + 2.0 * h)) / (2.0 * h);
    r.multiplier = r.derivative;
  } else if (r.at_upper) {
    r.derivative = (3.0 * f(hi) - 4.0 * f(hi - h) + f(hi - 2.0 * h)) / (2.0 * h);
    r.multiplier = -r.derivative;
  } else {
    r.derivative = (f(x + h) - f(x - h)) / (2.0 * h);
  }
  return r;
}

HdOptimum minimize(const LiftParameters& base, HdCriterion criterion, const HdDesignOptions& o) {
  const auto objective = [&](const std::vector<double>& x) {
    return objective_value(base, x[0], x[1], criterion, o);
  };
  const numerics::BoxMinimum best =
      numerics::minimize_on_box(objective, {o.box.H_min, o.box.d_min}, {o.box.H_max, o.box.d_max}, o.search);
  HdOptimum r;
  r.criterion = criterion;
  r.summary = best.summary;
  r.H = best.x[0];
  r.d = best.x[1];
  r.a_min = best.f;
  if (r.summary.status == numerics::SearchStatus::kFailed) return r;
  const LiftParameters at = hd_lift(base, r.H, r.d, o);
  r.K = at.K;
  r.R = at.R;
  for (int k = 0; k < 2; ++k) r.kkt[static_cast<std::size_t>(k)] = variable_kkt(base, r, k, o);
  return r;
}

}  // namespace

LiftParameters hd_lift(const LiftParameters& base, double H, double d, const HdDesignOptions& options) {
  LiftParameters p = base;
  apply_design(p, H, d, options);
  return p;
}

void check_hd_box(const LiftParameters& base, const HdDesignOptions& o) {
  const HdBox& b = o.box;
  auto check_range = [](const char* name, double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo > 0.0)) {
      throw std::invalid_argument(
          fmt::format("{} bounds must be finite and > 0, got [{}, {}]", name, lo, hi));
    }
    if (!(lo < hi)) {
      throw std::invalid_argument(fmt::format("the {} range [{}, {}] is empty or inverted", name, lo, hi));
    }
  };
  check_range("H", b.H_min, b.H_max);
  check_range("d", b.d_min, b.d_max);
  base.validate();
  const LiftParameters stiffest = hd_lift(base, b.H_min, b.d_max, o);
  stiffest.validate();
  if (!xi_eq30(stiffest)) {
    throw std::invalid_argument(fmt::format(
        "at H = {} m, d = {} m the box has K R^2 = {:.6g} N m >= (1 + t1) C = {:.6g} N m, where "
        "Eq. (23) has no real value; lower d_max or raise H_min",
        b.H_min, b.d_max, stiffest.K * stiffest.R * stiffest.R, (1.0 + stiffest.t1) * stiffest.C));
  }
}

std::optional<double> hd_critical_distance(const LiftParameters& base, double H, double d,
                                           HdCriterion criterion, const HdDesignOptions& options) {
  return criterion_value(hd_lift(base, H, d, options), criterion, options.variant);
}

HdDesign optimize_hd(const LiftParameters& base, const HdDesignOptions& options) {
  check_hd_box(base, options);
  HdDesign design;
  design.eq18 = minimize(base, HdCriterion::kEq18, options);
  design.exact = minimize(base, HdCriterion::kStatic, options);
  // A failed search has no optimum to check (its H and d are NaN).
  if (design.exact.summary.status == numerics::SearchStatus::kFailed) return design;
  CriticalDistanceOptions check;
  check.variant = options.variant;
  const CriticalDistance c = a_cr_static(hd_lift(base, design.exact.H, design.exact.d, options), check);
  design.a_cr_static_check = c.value().value_or(std::numeric_limits<double>::quiet_NaN());
  return design;
}

HdGrid evaluate_hd_grid(const LiftParameters& base, int nH, int nd, const HdDesignOptions& options,
                        int threads) {
  check_hd_box(base, options);
  if (nH < 2 || nd < 2) {
    throw std::invalid_argument(fmt::format("need >= 2 points per axis, got {} x {}", nH, nd));
  }
  HdGrid g;
  const auto nh = static_cast<std::size_t>(nH), ndd = static_cast<std::size_t>(nd);
  auto axis = [](double lo, double hi, std::size_t n) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = numerics::grid_point(lo, hi, k, n);
    return v;
  };
  g.H = axis(options.box.H_min, options.box.H_max, nh);
  g.d = axis(options.box.d_min, options.box.d_max, ndd);
  g.eq18.resize(nh * ndd);
  g.exact.resize(nh * ndd);
  numerics::parallel_for(nh, numerics::resolve_threads(threads, nh, "evaluate_hd_grid"), [&](std::size_t i) {
    LiftParameters work = base;  // one copy per row; the inner loop only writes numbers into it
    for (std::size_t j = 0; j < ndd; ++j) {
      apply_design(work, g.H[i], g.d[j], options);
      g.eq18[i * ndd + j] = criterion_value(work, HdCriterion::kEq18, options.variant);
      g.exact[i * ndd + j] = criterion_value(work, HdCriterion::kStatic, options.variant);
    }
  });
  return g;
}

template <>
const FieldTable<HdBox>& field_table<HdBox>() {
  using R = const HdBox&;
  static const FieldTable<HdBox> table = {
      {"H_min", "m", [](R b) { return field_number(b.H_min); }},
      {"H_max", "m", [](R b) { return field_number(b.H_max); }},
      {"d_min", "m", [](R b) { return field_number(b.d_min); }},
      {"d_max", "m", [](R b) { return field_number(b.d_max); }},
  };
  return table;
}

template <>
const FieldTable<HdDesignOptions>& field_table<HdDesignOptions>() {
  using O = const HdDesignOptions&;
  static const FieldTable<HdDesignOptions> table = {
      {"rope.N", "-", [](O o) { return field_number(o.N); }},
      {"rope.E", "Pa", [](O o) { return field_number(o.E); }},
      {"rope.hoist_diameter_ratio", "-", [](O o) { return field_number(o.hoist_diameter_ratio); }},
  };
  return table;
}

template <>
const FieldTable<HdVariableKkt>& field_table<HdVariableKkt>() {
  using R = const HdVariableKkt&;
  static const FieldTable<HdVariableKkt> table = {
      {"active", "",
       [](R k) -> FieldValue { return std::string(k.at_lower ? "lower" : (k.at_upper ? "upper" : "none")); }},
      {"derivative", "-", [](R k) { return field_number(k.derivative); }},
      {"multiplier", "-", [](R k) { return field_number(k.multiplier); }},
  };
  return table;
}

namespace {
bool found(const HdOptimum& o) { return o.summary.status != numerics::SearchStatus::kFailed; }
}  // namespace

template <>
const FieldTable<HdOptimum>& field_table<HdOptimum>() {
  using R = const HdOptimum&;
  static const FieldTable<HdOptimum> table = {
      {"criterion", "", [](R o) { return field_enum(o.criterion); }},
      {"H", "m", [](R o) { return field_number(o.H); }},
      {"d", "m", [](R o) { return field_number(o.d); }},
      {"a_min", "m", [](R o) { return field_number(o.a_min); }},
      {"K", "N/m", [](R o) { return found(o) ? field_number(o.K) : FieldValue(); }},
      {"R", "m", [](R o) { return found(o) ? field_number(o.R) : FieldValue(); }},
      {"status", "", [](R o) { return field_enum(o.summary.status); }},
      {"evaluations", "",
       [](R o) -> FieldValue {
         return std::int64_t{o.summary.global_evaluations + o.summary.local_evaluations};
       }},
  };
  return table;
}

}  // namespace liftdyn
