#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/inverse_form.hpp"
#include "liftdyn/numerics/rare_event_sampling.hpp"
#include "liftdyn/shiplift/limit_state.hpp"
#include "liftdyn/shiplift/reliability.hpp"

namespace liftdyn {
namespace {

/// Iterations of the refinement of delta.
constexpr int kMaxDesignIterations = 50;
/// |beta(delta) - beta_t| accepted at the design.
constexpr double kBetaTolerance = 1e-7;

double norm(const std::vector<double>& v) {
  return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
}

/// g + delta.
numerics::StandardLimitState shifted(const numerics::StandardLimitState& g, double delta) {
  numerics::StandardLimitState s = g;
  s.value = [g, delta](const std::vector<double>& u) { return g.value(u) + delta; };
  s.value_and_gradient = [g, delta](const std::vector<double>& u, std::vector<double>& d) {
    return g.value_and_gradient(u, d) + delta;
  };
  return s;
}

}  // namespace

ReliabilityDesign reliability_design_a0(const UncertaintyProblem& problem, double pf_target,
                                        const ReliabilityOptions& check) {
  if (!(pf_target > 0.0 && pf_target < 0.5))
    throw std::invalid_argument(fmt::format("pf-target must be in (0, 0.5), got {}", pf_target));
  const numerics::RareEventOptions so = check.rare_event_options();
  so.validate(false);
  const double beta_t = -numerics::normal_quantile(pf_target);
  const LiftLimitState ls(problem);
  const numerics::StandardLimitState g = ls.standard_limit_state();
  ReliabilityDesign design;
  // The mean of a0 before the shift: of its spec distribution, or the lift's value.
  double a0_mean = problem.nominal.a0;
  for (const UncertainInput& in : problem.inputs)
    if (model_input_name(in.input) == std::string("a0")) a0_mean = in.distribution.untruncated_mean();

  // The performance measure G_p: a shift of -G_p puts min g on |u| = beta_t at 0 (Newton's start).
  const numerics::PerformanceMeasure start = numerics::performance_measure(g, beta_t);
  double delta = start.usable() ? -start.g : 0.0;
  numerics::FormOptions fo;
  fo.max_design_points = 1;
  numerics::FormResult f;
  bool met = false;
  for (int it = 0; it < kMaxDesignIterations; ++it) {
    f = numerics::form(shifted(g, delta), fo);
    if (f.status != numerics::FormStatus::kConverged) break;
    const double beta = f.points[0].beta;
    if (std::abs(beta - beta_t) <= kBetaTolerance) {
      met = true;
      break;
    }
    // Newton on beta(delta): d beta / d delta = 1 / |grad g| at the design point (g + delta shifts the
    // surface along its normal).
    delta += (beta_t - beta) * norm(f.points[0].gradient);
  }
  design.delta = delta;
  if (!met) {
    design.status = ReliabilityStatus::kNotConverged;
    design.message = fmt::format("no a0 found with FORM's beta = {:.6g} (FORM {} at delta = {:.6g} m)",
                                 beta_t, enum_name(f.status), delta);
    design.model_evaluations = ls.evaluations();
    return design;
  }
  design.a0 = a0_mean + delta;
  design.beta_form = f.points[0].beta;
  design.pf_form = numerics::normal_cdf(-f.points[0].beta);
  // The check: importance sampling of the final design around its design point.
  const std::uint64_t before = ls.evaluations();  // the same on every process; the sampling's are summed
  const numerics::SamplingEstimate e = numerics::importance_sampling(shifted(g, delta), {f.points[0].u}, so);
  ReliabilityResult& c = design.check;
  c.method = ReliabilityMethod::kImportance;
  c.pf = e.pf;
  c.pf_lower = e.lower;
  c.pf_upper = e.upper;
  c.cov = e.cov;
  c.failing_samples = e.failures;
  c.model_evaluations = e.evaluations;
  c.model_failures = e.model_failures;
  c.status = e.status == numerics::SamplingStatus::kOk ? ReliabilityStatus::kOk
                                                       : ReliabilityStatus::kBelowResolution;
  design.model_evaluations = before + e.evaluations;
  const bool inside = e.lower && e.upper && *e.lower <= pf_target && pf_target <= *e.upper;
  design.message = fmt::format(
      "a0 shifted by {:+.6g} m to mean {:.6g} m: FORM Pf = {:.4g} (beta {:.6g}); importance sampling of the "
      "design "
      "({} samples): Pf = {}{}",
      delta, *design.a0, *design.pf_form, *design.beta_form, e.evaluations,
      e.pf ? fmt::format("{:.4g} [{:.4g}, {:.4g}]", *e.pf, *e.lower, *e.upper) : std::string("not resolved"),
      e.pf && !inside ? " (the target lies outside the check's interval: FORM's first-order error shows)"
                      : "");
  if (e.status != numerics::SamplingStatus::kOk) design.status = ReliabilityStatus::kBelowResolution;
  return design;
}

}  // namespace liftdyn
