#include "liftdyn/shiplift/limit_state.hpp"

#include <cmath>
#include <limits>

#include "liftdyn/numerics/dual.hpp"
#include "liftdyn/numerics/normal_transform.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {
namespace {

using D18 = numerics::Dual<kNumModelInputs>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// a_cr_eigen()'s search range [m] (CriticalDistanceOptions' root search): the values given to its
/// no-crossing and unstable-everywhere outcomes.
constexpr double kEigenFloor = 1e-3, kEigenCeiling = 1000.0;

/// a_cr^2 of the AD criteria over any scalar; NaN-valued where it has no value.
template <class T>
T squared_distance(UncertaintyCriterion criterion, const ModelInputs<T>& x) {
  if (criterion == UncertaintyCriterion::kStatic) return static_critical_distance_squared(x);
  const SquaredDistance<T> r = eq18_squared(x);
  return r.numerator / r.denominator;
}

using numerics::value_of;

/// g over any scalar for the AD criteria; has no value (returns false) where a_cr^2 is not finite > 0
/// or, static, t1 or t2 is 0.
template <class T>
bool ad_limit_state(const UncertaintyProblem& problem, const ModelInputs<T>& x, T& g) {
  if (problem.criterion == UncertaintyCriterion::kStatic && !(value_of(x.t1) > 0.0 && value_of(x.t2) > 0.0))
    return false;
  const T a2 = squared_distance(problem.criterion, x);
  const double v = value_of(a2);
  if (!(std::isfinite(v) && v > 0.0)) return false;
  using numerics::sqrt;
  using std::sqrt;
  g = x.a0 - problem.n_required * sqrt(a2);
  return std::isfinite(value_of(g));
}

}  // namespace

LiftLimitState::LiftLimitState(UncertaintyProblem problem) : problem_(std::move(problem)) {}

ModelInputs<double> LiftLimitState::physical(const std::vector<double>& u) const {
  ModelInputs<double> x = model_inputs(problem_.nominal);
  for (std::size_t i = 0; i < problem_.inputs.size(); ++i)
    x[problem_.inputs[i].input] = numerics::from_standard_normal(problem_.inputs[i].distribution, u[i]);
  return x;
}

std::vector<double> LiftLimitState::standard(const ModelInputs<double>& x) const {
  std::vector<double> u(problem_.inputs.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    u[i] = numerics::to_standard_normal(problem_.inputs[i].distribution, x[problem_.inputs[i].input]);
  return u;
}

double LiftLimitState::critical_distance(const ModelInputs<double>& x) const {
  if (problem_.criterion == UncertaintyCriterion::kEigen) {
    const CriterionValue c = evaluate_criterion(problem_, x);
    return c.status == CriticalStatus::kFound               ? c.a_cr
           : c.status == CriticalStatus::kNoCrossing        ? kEigenFloor
           : c.status == CriticalStatus::kUnstableAtMaximum ? kEigenCeiling
                                                            : kNaN;
  }
  if (problem_.criterion == UncertaintyCriterion::kStatic && !(x.t1 > 0.0 && x.t2 > 0.0)) return kNaN;
  const double a2 = squared_distance(problem_.criterion, x);
  return std::isfinite(a2) && a2 > 0.0 ? std::sqrt(a2) : kNaN;
}

double LiftLimitState::value(const ModelInputs<double>& x) const {
  ++counters_->evaluations;
  double g = x.a0 - problem_.n_required * critical_distance(x);
  if (!std::isfinite(g)) g = kNaN;
  if (std::isnan(g)) ++counters_->failures;
  return g;
}

double LiftLimitState::gradient(const std::vector<double>& u, std::vector<double>& dg_du) const {
  const std::size_t n = u.size();
  if (problem_.criterion == UncertaintyCriterion::kEigen) {
    const double g = value(physical(u));
    std::vector<double> v = u;
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = u[i] + kEigenGradientStep;
      const double plus = value(physical(v));
      v[i] = u[i] - kEigenGradientStep;
      const double minus = value(physical(v));
      v[i] = u[i];
      dg_du[i] = (plus - minus) / (2.0 * kEigenGradientStep);
    }
    return g;
  }
  ++counters_->evaluations;
  const ModelInputs<double> x = physical(u);
  ModelInputs<D18> dx;
  for (int k = 0; k < kNumModelInputs; ++k) dx[k] = D18::variable(x[k], k);
  D18 g;
  if (!ad_limit_state(problem_, dx, g)) {
    ++counters_->failures;
    for (double& d : dg_du) d = kNaN;
    return kNaN;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const UncertainInput& in = problem_.inputs[i];
    dg_du[i] = g.d[static_cast<std::size_t>(in.input)] *
               numerics::from_standard_normal_derivative(in.distribution, u[i]);
  }
  return g.v;
}

numerics::StandardLimitState LiftLimitState::standard_limit_state() const {
  numerics::StandardLimitState s;
  s.dimension = dimension();
  s.value = [this](const std::vector<double>& u) { return value(physical(u)); };
  s.value_and_gradient = [this](const std::vector<double>& u, std::vector<double>& d) {
    return gradient(u, d);
  };
  return s;
}

}  // namespace liftdyn
