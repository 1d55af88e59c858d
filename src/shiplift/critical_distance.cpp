#include "liftdyn/shiplift/critical_distance.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/energy_verdict.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {
namespace {

CriticalDistance from_search(const numerics::RootSearchResult& r, const numerics::RootSearchOptions& o,
                             const char* criterion) {
  CriticalDistance c;
  c.evaluations = r.evaluations;
  switch (r.status) {
    case numerics::RootStatus::kConverged:
      c.status = CriticalStatus::kFound;
      c.a_cr = r.root;
      c.message = fmt::format("{}: a_cr = {:.6f} m", criterion, r.root);
      break;
    case numerics::RootStatus::kNoSignChange:
      c.status = CriticalStatus::kNoCrossing;
      c.message = fmt::format("{}: stable on the whole range [{:g}, {:g}] m, no critical distance", criterion,
                              o.a_min, o.a_max);
      break;
    case numerics::RootStatus::kBadEndpoint:
      c.status = CriticalStatus::kUnstableAtMaximum;
      c.message = fmt::format("{}: not stable at a = {:g} m, no critical distance in (0, {:g}] m", criterion,
                              o.a_max, o.a_max);
      break;
    case numerics::RootStatus::kNonFinite:
      c.status = CriticalStatus::kFailed;
      c.message = fmt::format("{}: non-finite value near a = {:g} m", criterion, r.lower);
      break;
    case numerics::RootStatus::kMaxIterations:
      c.status = CriticalStatus::kFailed;
      c.message = fmt::format("{}: root finder did not converge (best a = {:g} m)", criterion, r.root);
      break;
  }
  return c;
}

}  // namespace

void CriticalDistanceOptions::validate() const {
  search.validate();
  if (eigen_probes < 1)
    throw std::invalid_argument(fmt::format("eigen_probes must be >= 1, got {}", eigen_probes));
}

CriticalDistance a_cr_static(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  options.validate();
  const numerics::RootSearchOptions& o = options.search;
  const StaticCriticalDistance s = static_critical_distance(model_inputs(p), o.a_min, o.a_max);
  CriticalDistance c;
  c.evaluations = 0;
  c.status = s.status;
  c.a_cr = s.a_cr;
  switch (s.status) {
    case CriticalStatus::kFound:
      c.message = fmt::format("det S(a) = 0: a_cr = {:.6f} m", s.a_cr);
      break;
    case CriticalStatus::kNoCrossing:
      c.message = fmt::format("det S(a) = 0: stable on the whole range [{:g}, {:g}] m, no critical distance",
                              o.a_min, o.a_max);
      break;
    case CriticalStatus::kUnstableAtMaximum:
      c.message = fmt::format("det S(a) = 0: not stable at a = {:g} m, no critical distance in (0, {:g}] m",
                              o.a_max, o.a_max);
      break;
    case CriticalStatus::kFailed:
      c.message =
          p.t1 > 0.0 && p.t2 > 0.0
              ? "det S(a) = 0: a_cr^2 = 2 Cs / K + 2 Cs R^2 / ((2 + t1) C) is beyond the range of double"
              : "det S(a) = 0 for every a: t1 = 0 or t2 = 0 leaves S singular, no critical distance";
      break;
  }
  return c;
}

CriticalDistance a_cr_static_search(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  options.validate();
  // g < 0 where det S > 0 (stable side, large a): the sign convention of find_largest_root().
  auto g = [&](double a) { return -assemble_second_order(p, a, options.variant).S.determinant(); };
  return from_search(numerics::find_largest_root(g, options.search), options.search, "det S(a) = 0");
}

namespace {

/// max_i (Re lambda_i + side bound_i) of bounded_spectrum(A(a)): with side = +1 it is < 0 exactly where
/// spectral_verdict(A(a)) says stable; with side = -1, < 0 where it says stable or marginal (no
/// eigenvalue certainly in the right half-plane).
double certified_abscissa(const LiftParameters& p, double a, ModelVariant variant, double side) {
  const BoundedSpectrum spectrum = bounded_spectrum(state_matrix(p, a, variant));
  return (spectrum.eigenvalues.real() + side * spectrum.error_bounds).maxCoeff();
}

constexpr const char* kStableCriterion = "max Re(lambda) + bound = 0";
constexpr const char* kMarginalCriterion =
    "max Re(lambda) - bound = 0 (marginal: some mode undamped, never asymptotically stable)";

}  // namespace

CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options) {
  return a_cr_eigen(p, options,
                    static_critical_distance(model_inputs(p), options.search.a_min, options.search.a_max));
}

CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options,
                            const StaticCriticalDistance& s) {
  p.validate();
  options.validate();
  const double a_max = options.search.a_max;
  if (s.status != CriticalStatus::kFound) return a_cr_eigen_search(p, options);
  // Stable at every probe above a_s: at the inner probes the energy verdict (energy_verdict.hpp) proves
  // it or the spectral abscissa is < 0, at a_max, the last, the certified verdict is stable. Otherwise a
  // flutter crossing or a model that is only marginally stable (a mode left undamped): the whole search.
  // (Where the energy verdict proves stability at one a > a_s it proves it on all of (a_s, infinity),
  // docs/model.md; the probes stay the criterion for the models it does not decide.)
  const ModelInputs<double> x = model_inputs(p);
  const double ratio = std::pow(a_max / s.a_cr, 1.0 / options.eigen_probes);
  for (int k = 1; k < options.eigen_probes; ++k) {
    const double a = s.a_cr * std::pow(ratio, k);
    const bool stable = energy_verdict(x, a, options.variant) == Verdict::kStable ||
                        spectral_abscissa(state_matrix(p, a, options.variant)) < 0.0;
    if (!stable) return a_cr_eigen_search(p, options);
  }
  if (model_verdict(p, a_max, options.variant) != Verdict::kStable) return a_cr_eigen_search(p, options);
  CriticalDistance c;
  c.status = CriticalStatus::kFound;
  c.a_cr = s.a_cr;
  c.evaluations = options.eigen_probes;
  c.message = fmt::format(
      "max Re(lambda) = 0: a_cr = {:.6f} m (the root of det S = 0, where a real eigenvalue crosses 0; stable "
      "at {} probes up to {:g} m)",
      s.a_cr, options.eigen_probes, a_max);
  return c;
}

CriticalDistance a_cr_eigen_search(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  options.validate();
  numerics::RootSearchOptions search = options.search;
  bool marginal = model_verdict(p, search.a_max, options.variant) == Verdict::kMarginal;
  // Certified stable at a0 but not at a_max (a mode whose damping fades as a grows): the stable
  // criterion on (a_min, a0], so that a_cr agrees with the verdict at a0 and with stable_at_a0.
  int extra = 0;
  if (marginal && p.a0 > search.a_min && p.a0 < search.a_max) {
    ++extra;
    if (model_verdict(p, p.a0, options.variant) == Verdict::kStable) {
      search.a_max = p.a0;
      marginal = false;
    }
  }
  const double side = marginal ? -1.0 : 1.0;
  CriticalDistance c =
      from_search(numerics::find_largest_root(
                      [&](double a) { return certified_abscissa(p, a, options.variant, side); }, search),
                  search, marginal ? kMarginalCriterion : kStableCriterion);
  c.marginal = marginal;
  c.evaluations += 1 + extra;
  if (search.a_max != options.search.a_max && c.status == CriticalStatus::kFound)
    c.message += fmt::format(" (certified stable on (a_cr, a0 = {:g}] m; marginal at a = {:g} m)", p.a0,
                             options.search.a_max);
  return c;
}

CriticalDistance a_cr_eq18_result(const LiftParameters& p) {
  CriticalDistance c;
  const std::optional<double> a = a_cr_eq18(p);
  c.status = a ? CriticalStatus::kFound : CriticalStatus::kFailed;
  c.a_cr = a.value_or(0.0);
  c.message = a ? fmt::format("Eq. (18) as printed: a_cr = {:.6f} m", *a) : "Eq. (18) has no real value";
  return c;
}

template <>
const FieldTable<CriticalDistance>& field_table<CriticalDistance>() {
  using R = const CriticalDistance&;
  static const FieldTable<CriticalDistance> table = {
      {"a_cr", "m", [](R c) { return field_number(c.value()); }},
      {"status", "", [](R c) { return field_enum(c.status); }},
      {"marginal", "", [](R c) -> FieldValue { return Flag(c.marginal); }},
      {"evaluations", "", [](R c) -> FieldValue { return std::int64_t{c.evaluations}; }},
      {"message", "", [](R c) -> FieldValue { return c.message; }},
  };
  return table;
}

}  // namespace liftdyn
