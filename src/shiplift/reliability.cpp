#include "liftdyn/shiplift/reliability.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/rare_event_sampling.hpp"
#include "liftdyn/numerics/sorm.hpp"
#include "liftdyn/shiplift/limit_state.hpp"

namespace liftdyn {
namespace {

using numerics::FormOptions;
using numerics::FormStatus;
using numerics::SamplingStatus;

/// -Phi^-1(pf) for pf in (0, 1).
std::optional<double> generalised_beta(std::optional<double> pf) {
  if (!pf || !(*pf > 0.0 && *pf < 1.0)) return std::nullopt;
  return -numerics::normal_quantile(*pf);
}

void add_design_points(const LiftLimitState& ls, const numerics::FormResult& f, ReliabilityResult& r) {
  const UncertaintyProblem& problem = ls.problem();
  for (const numerics::DesignPoint& p : f.points) {
    ReliabilityDesignPoint d;
    d.beta = p.beta;
    d.u = p.u;
    const ModelInputs<double> x = ls.physical(p.u);
    for (std::size_t i = 0; i < p.u.size(); ++i) {
      d.x.push_back(x[problem.inputs[i].input]);
      d.importance.push_back(p.alpha[i] * p.alpha[i]);
    }
    d.a_cr = (x.a0 - p.g) / problem.n_required;
    r.design_points.push_back(d);
  }
}

/// FORM's status into the result; true when its points can be used for Pf.
bool take_form_status(const numerics::FormResult& f, const FormOptions& options, ReliabilityResult& r) {
  r.form_status = f.status;
  switch (f.status) {
    case FormStatus::kConverged:
      return true;
    case FormStatus::kNotConverged:
      r.status = ReliabilityStatus::kNotConverged;
      r.message = fmt::format(
          "FORM did not converge in {} iterations (|g| = {:.3g} m at |u| = {:.4g}); the last iterate is "
          "reported, "
          "no Pf",
          options.max_iterations, std::abs(f.points[0].g), std::abs(f.points[0].beta));
      return false;
    case FormStatus::kNotReached:
      if (f.g_origin > 0.0) {
        r.status = ReliabilityStatus::kBelowResolution;
        r.message = fmt::format(
            "FORM: g = 0 not reached within |u| <= {} (beta > {}): Pf < Phi(-{}) = 1.5e-324, below what "
            "double "
            "resolves",
            numerics::kMaxStandardNormalRadius, numerics::kMaxStandardNormalRadius,
            numerics::kMaxStandardNormalRadius);
      } else {
        r.status = ReliabilityStatus::kAllFail;
        r.message = fmt::format(
            "FORM: g < 0 from the origin out to |u| = {}: the lift fails for every input "
            "within what double resolves (Pf > 1 - 1.5e-324)",
            numerics::kMaxStandardNormalRadius);
      }
      return false;
    case FormStatus::kDegenerate:
      r.status = ReliabilityStatus::kDegenerate;
      r.message = fmt::format(
          "FORM: g = {} with |grad g| = 0 or without a value at |u| = {:.4g}: no search direction",
          f.points[0].g, std::abs(f.points[0].beta));
      return false;
  }
  return false;
}

std::string points_text(const numerics::FormResult& f) {
  return f.points.size() == 1 ? "1 design point" : fmt::format("{} design points", f.points.size());
}

/// The estimate into r; the evaluations are those of the limit state before the sampling (FORM, the
/// same on every process) plus the sampling's over all processes.
struct Calls {
  std::uint64_t evaluations = 0, failures = 0;
};
Calls calls(const LiftLimitState& ls) { return {ls.evaluations(), ls.model_failures()}; }

void take_sampling(const numerics::SamplingEstimate& e, Calls before, ReliabilityResult& r,
                   const std::string& resolution) {
  r.model_evaluations = before.evaluations + e.evaluations;
  r.model_failures = before.failures + e.model_failures;
  r.pf = e.pf;
  r.pf_lower = e.lower;
  r.pf_upper = e.upper;
  r.cov = e.cov;
  r.beta = generalised_beta(e.pf);
  r.levels = e.levels;
  r.failing_samples = e.failures;
  switch (e.status) {
    case SamplingStatus::kOk:
      break;
    case SamplingStatus::kBelowResolution:
      r.status = ReliabilityStatus::kBelowResolution;
      r.message = resolution;
      break;
    case SamplingStatus::kAllFail:
      r.status = ReliabilityStatus::kAllFail;
      r.message = fmt::format(
          "every one of the {} samples fails: the lift is short of its margin for almost every "
          "input",
          e.evaluations);
      break;
  }
}

void run_form_method(const LiftLimitState& ls, const numerics::StandardLimitState& g,
                     const ReliabilityOptions& o, ReliabilityResult& r) {
  FormOptions fo;
  fo.max_design_points = o.max_design_points;
  const numerics::FormResult f = numerics::form(g, fo);
  add_design_points(ls, f, r);
  const bool usable = take_form_status(f, fo, r);
  if (o.method == ReliabilityMethod::kImportance) {
    std::vector<std::vector<double>> centres;
    for (const numerics::DesignPoint& p : f.points) centres.push_back(p.u);
    if (f.status == FormStatus::kConverged) r.pf_form = f.pf();
    const Calls before = calls(ls);
    const numerics::SamplingEstimate e = numerics::importance_sampling(g, centres, o.rare_event_options());
    const std::string form_note =
        usable ? fmt::format("FORM gives {:.3g}", f.pf()) : fmt::format("FORM: {}", enum_name(f.status));
    r.status = ReliabilityStatus::kOk;
    r.message = fmt::format("importance sampling around {} of FORM: {} samples, {} failing ({})",
                            points_text(f), e.evaluations, e.failures, form_note);
    take_sampling(
        e, before, r,
        fmt::format("no failing sample of {} around {} (or their weights underflow): Pf is below what "
                    "importance sampling resolved ({})",
                    e.evaluations, points_text(f), form_note));
    return;
  }
  if (!usable) return;
  r.pf_form = f.pf();
  r.beta = f.points.size() == 1 ? f.points[0].beta : f.beta();
  r.pf = r.pf_form;
  r.message = o.max_design_points == 1
                  ? fmt::format("FORM: 1 design point (no multi-FORM search), beta = {:.6g}", *r.beta)
                  : fmt::format("FORM: {} (multi-FORM: restarts for up to {}), beta = {:.6g}", points_text(f),
                                o.max_design_points, *r.beta);
  if (o.method != ReliabilityMethod::kSorm) return;
  // SORM at each point; the union as the sum of each formula.
  double breitung = 0.0, hohenbichler = 0.0, tvedt = 0.0;
  bool have_b = true, have_h = true, have_t = true;
  std::uint64_t hessian_calls = 0;
  for (const numerics::DesignPoint& p : f.points) {
    const numerics::SormEstimate s = numerics::sorm(
        p, numerics::gradient_difference_hessian(g, p.u, numerics::kHessianStep, hessian_calls));
    if (r.curvatures.empty()) r.curvatures = s.curvatures;
    have_b = have_b && s.breitung;
    have_h = have_h && s.hohenbichler;
    have_t = have_t && s.tvedt;
    if (s.breitung) breitung += *s.breitung;
    if (s.hohenbichler) hohenbichler += *s.hohenbichler;
    if (s.tvedt) tvedt += *s.tvedt;
  }
  if (have_b) r.pf_breitung = std::min(1.0, breitung);
  if (have_h) r.pf_hohenbichler = std::min(1.0, hohenbichler);
  if (have_t) r.pf_tvedt = std::min(1.0, tvedt);
  r.pf = r.pf_tvedt ? r.pf_tvedt : r.pf_hohenbichler ? r.pf_hohenbichler : r.pf_breitung;
  if (!r.pf) {
    r.status = ReliabilityStatus::kSormInvalid;
    r.message +=
        "; SORM: a curvature has 1 + beta kappa <= 0, no second-order formula applies (FORM's pf_form "
        "stands)";
    r.beta.reset();
    return;
  }
  r.beta = generalised_beta(r.pf);
  r.message += fmt::format("; SORM pf = {} (Breitung {}, Hohenbichler {}, Tvedt {})",
                           r.pf_tvedt          ? "Tvedt"
                           : r.pf_hohenbichler ? "Hohenbichler"
                                               : "Breitung",
                           have_b ? fmt::format("{:.4g}", breitung) : "-",
                           have_h ? fmt::format("{:.4g}", hohenbichler) : "-",
                           have_t ? fmt::format("{:.4g}", tvedt) : "-");
}

}  // namespace

bool is_sampling_method(ReliabilityMethod method) {
  return method == ReliabilityMethod::kImportance || method == ReliabilityMethod::kSubset ||
         method == ReliabilityMethod::kMonteCarlo;
}

numerics::RareEventOptions ReliabilityOptions::rare_event_options() const {
  numerics::RareEventOptions r;
  r.samples = samples;
  r.seed = seed;
  r.threads = threads;
  r.target_cov = target_cov;
  r.max_samples = max_samples;
  r.sharing = sharing;
  return r;
}

ReliabilityResult run_reliability(const UncertaintyProblem& problem, const ReliabilityOptions& options) {
  const bool sampling = is_sampling_method(options.method);
  if (sampling) options.rare_event_options().validate(options.method == ReliabilityMethod::kSubset);
  if (options.max_design_points < 1)
    throw std::invalid_argument(fmt::format("design-points must be >= 1, got {}", options.max_design_points));
  const LiftLimitState ls(problem);
  const numerics::StandardLimitState g = ls.standard_limit_state();
  ReliabilityResult r;
  r.method = options.method;
  for (const UncertainInput& in : problem.inputs) r.parameters.emplace_back(model_input_name(in.input));
  const numerics::RareEventOptions so = options.rare_event_options();
  switch (options.method) {
    case ReliabilityMethod::kForm:
    case ReliabilityMethod::kSorm:
    case ReliabilityMethod::kImportance:
      run_form_method(ls, g, options, r);
      break;
    case ReliabilityMethod::kSubset: {
      const Calls before = calls(ls);
      const numerics::SamplingEstimate e = numerics::subset_simulation(g, so);
      r.message = fmt::format("subset simulation: {} levels of {} samples (p0 = {}), {} evaluations",
                              e.levels, options.samples, so.p0, e.evaluations);
      take_sampling(
          e, before, r,
          fmt::format("g = 0 not reached in {} levels of p0 = {}: Pf is below about {:.0e}, what subset "
                      "simulation resolves with these levels",
                      so.max_levels, so.p0, std::pow(so.p0, so.max_levels)));
      break;
    }
    case ReliabilityMethod::kMonteCarlo: {
      const Calls before = calls(ls);
      const numerics::SamplingEstimate e = numerics::monte_carlo(g, so);
      r.message = fmt::format("plain Monte Carlo: {} samples, {} failing", e.evaluations, e.failures);
      take_sampling(
          e, before, r,
          fmt::format("no failing sample in {}: Pf < {:.3g} (Clopper-Pearson upper end, 97.5 %); plain "
                      "Monte Carlo resolves Pf down to about 3 / N",
                      e.evaluations, e.upper.value_or(1.0)));
      break;
    }
  }
  if (!sampling) {
    r.model_evaluations = ls.evaluations();
    r.model_failures = ls.model_failures();
  }
  if (sampling && options.target_cov > 0.0 && r.cov && *r.cov > options.target_cov) {
    r.message += fmt::format("; the target c.o.v. {} was not met within {} evaluations (--max-samples)",
                             options.target_cov, r.model_evaluations);
  }
  if (r.model_failures > 0) {
    r.message += fmt::format("; {} of {} evaluations had no a_cr from the {} criterion (counted as failed)",
                             r.model_failures, r.model_evaluations, enum_name(problem.criterion));
  }
  return r;
}

}  // namespace liftdyn
