#include "liftdyn/shiplift/critical_distance.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/design_formulas.hpp"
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

CriticalDistance a_cr_static(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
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
  // g < 0 where det S > 0 (stable side, large a): the sign convention of find_largest_root().
  auto g = [&](double a) { return -assemble_second_order(p, a, options.variant).S.determinant(); };
  return from_search(numerics::find_largest_root(g, options.search), options.search, "det S(a) = 0");
}

namespace {

/// The spectral abscissa, less the marginal band for the undamped model: < 0 where A(a) is stable.
double stability_margin(const LiftParameters& p, double a, ModelVariant variant, bool undamped) {
  const ComplexStateVector lambda = eigenvalues(state_matrix(p, a, variant));
  const double sigma = spectral_abscissa(lambda);
  // The stable undamped model is marginal: accept Re <= tol, the band of spectral_verdict().
  return undamped ? sigma - marginal_band(lambda) : sigma;
}

bool is_undamped(const LiftParameters& p) { return p.gamma1 == 0.0 && p.gamma2 == 0.0 && p.gamma3 == 0.0; }

const char* eigen_criterion(bool undamped) {
  return undamped ? "max Re(lambda) <= tol (undamped)" : "max Re(lambda) = 0";
}

}  // namespace

CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  if (options.eigen_probes < 1) {
    throw std::invalid_argument(fmt::format("eigen_probes must be >= 1, got {}", options.eigen_probes));
  }
  const double a_max = options.search.a_max;
  const StaticCriticalDistance s = static_critical_distance(model_inputs(p), options.search.a_min, a_max);
  if (s.status != CriticalStatus::kFound) return a_cr_eigen_search(p, options);
  const bool undamped = is_undamped(p);
  const double ratio = std::pow(a_max / s.a_cr, 1.0 / options.eigen_probes);
  for (int k = 1; k <= options.eigen_probes; ++k) {
    const double a = k == options.eigen_probes ? a_max : s.a_cr * std::pow(ratio, k);
    const double margin = stability_margin(p, a, options.variant, undamped);
    if (!(margin < 0.0)) return a_cr_eigen_search(p, options);  // not stable above a_s: search it all
  }
  CriticalDistance c;
  c.status = CriticalStatus::kFound;
  c.a_cr = s.a_cr;
  c.evaluations = options.eigen_probes;
  c.message = fmt::format("{}: a_cr = {:.6f} m (the root of det S = 0; stable at {} probes up to {:g} m)",
                          eigen_criterion(undamped), s.a_cr, options.eigen_probes, a_max);
  return c;
}

CriticalDistance a_cr_eigen_search(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  const bool undamped = is_undamped(p);
  auto g = [&](double a) { return stability_margin(p, a, options.variant, undamped); };
  return from_search(numerics::find_largest_root(g, options.search), options.search,
                     eigen_criterion(undamped));
}

CriticalDistance a_cr_eq18_result(const LiftParameters& p) {
  CriticalDistance c;
  const std::optional<double> a = a_cr_eq18(p);
  c.status = a ? CriticalStatus::kFound : CriticalStatus::kFailed;
  c.a_cr = a.value_or(0.0);
  c.message = a ? fmt::format("Eq. (18) as printed: a_cr = {:.6f} m", *a) : "Eq. (18) has no real value";
  return c;
}

}  // namespace liftdyn
