#include "liftdyn/shiplift/critical_distance.hpp"

#include <fmt/format.h>

#include <Eigen/LU>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"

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
  options.validate();
  // g < 0 where det S > 0 (stable side, large a): the sign convention of numerics::find_largest_root().
  auto g = [&](double a) { return -assemble_second_order(p, a, options.variant).S.determinant(); };
  return from_search(numerics::find_largest_root(g, options.search), options.search, "det S(a) = 0");
}

CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options) {
  p.validate();
  options.validate();
  // max_i (Re lambda_i + side * bound_i): side +1 tests "stable", -1 "not unstable".
  auto criterion = [&](double a, double side) {
    const StateMatrix A = state_matrix(p, a, options.variant);
    const ComplexStateVector lambda = eigenvalues(A);
    return (lambda.real() + side * eigenvalue_error_bounds(A, lambda)).maxCoeff();
  };
  const Verdict at_max = spectral_verdict(state_matrix(p, options.search.a_max, options.variant));
  const bool marginal = at_max == Verdict::kMarginal;
  const double side = marginal ? -1.0 : 1.0;
  CriticalDistance c = from_search(
      numerics::find_largest_root([&](double a) { return criterion(a, side); }, options.search),
      options.search,
      marginal ? "max Re(lambda) - bound = 0 (marginal: some mode undamped, never asymptotically stable)"
               : "max Re(lambda) + bound = 0");
  c.marginal = marginal;
  ++c.evaluations;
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

}  // namespace liftdyn
