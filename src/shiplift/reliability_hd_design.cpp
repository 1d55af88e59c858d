#include "liftdyn/shiplift/reliability_hd_design.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/box_search.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/inverse_form.hpp"
#include "liftdyn/shiplift/limit_state.hpp"

namespace liftdyn {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Points per axis of the grid of designs that seeds the constrained search.
constexpr std::size_t kSeedGrid = 9;
/// Central-difference step of the gradients in the unit box (as hd_design.hpp's kHdGradientStep).
constexpr double kUnitStep = 1e-6;
/// The constraint G_p >= 0 holds when G_p >= -this times (1 + a0) [m]: the SLSQP tolerance.
constexpr double kConstraintTolerance = 1e-10;

/// The box mapped to [0, 1]^2.
struct UnitBox {
  HdBox box;
  double H(const double* x) const { return box.H_min + std::clamp(x[0], 0.0, 1.0) * (box.H_max - box.H_min); }
  double d(const double* x) const { return box.d_min + std::clamp(x[1], 0.0, 1.0) * (box.d_max - box.d_min); }
};

/// f on the unit box and its central-difference gradient (one-sided, second order, at a bound).
template <class F>
void unit_gradient(const F& f, const double* x, double* gradient) {
  for (int k = 0; k < 2; ++k) {
    std::array<double, 2> p = {x[0], x[1]}, m = p;
    if (x[k] - kUnitStep < 0.0) {
      p[k] = x[k] + kUnitStep;
      std::array<double, 2> p2 = p;
      p2[k] = x[k] + 2.0 * kUnitStep;
      gradient[k] = (-3.0 * f(x) + 4.0 * f(p.data()) - f(p2.data())) / (2.0 * kUnitStep);
    } else if (x[k] + kUnitStep > 1.0) {
      m[k] = x[k] - kUnitStep;
      std::array<double, 2> m2 = m;
      m2[k] = x[k] - 2.0 * kUnitStep;
      gradient[k] = (3.0 * f(x) - 4.0 * f(m.data()) + f(m2.data())) / (2.0 * kUnitStep);
    } else {
      p[k] = x[k] + kUnitStep;
      m[k] = x[k] - kUnitStep;
      gradient[k] = (f(p.data()) - f(m.data())) / (2.0 * kUnitStep);
    }
  }
}

/// The design problem the NLopt callbacks see; exceptions are kept and rethrown after nlopt_optimize
/// (never through NLopt's C frames).
struct Search {
  const UncertaintyProblem* problem = nullptr;
  const HdDesignOptions* hd = nullptr;
  UnitBox unit;
  double beta_t = 0.0;
  HdCost cost_kind = HdCost::kCriticalDistance;
  std::uint64_t evaluations = 0;
  nlopt_opt running = nullptr;
  std::exception_ptr error;

  double cost(const double* x) const { return hd_cost(cost_kind, *problem, unit.H(x), unit.d(x), *hd); }
  numerics::PerformanceMeasure measure(const double* x) {
    const LiftLimitState ls(hd_design_problem(*problem, unit.H(x), unit.d(x), *hd));
    numerics::PerformanceMeasure p = numerics::performance_measure(ls.standard_limit_state(), beta_t);
    evaluations += ls.evaluations();
    return p;
  }
  /// g at the fixed u for the design x.
  double g_at(const double* x, const std::vector<double>& u) {
    const LiftLimitState ls(hd_design_problem(*problem, unit.H(x), unit.d(x), *hd));
    const double g = ls.value(ls.physical(u));
    evaluations += 1;
    return g;
  }
  void fail() {
    error = std::current_exception();
    nlopt_force_stop(running);
  }
};

double nlopt_cost(unsigned /*n*/, const double* x, double* gradient, void* data) {
  auto& s = *static_cast<Search*>(data);
  try {
    if (gradient) unit_gradient([&](const double* y) { return s.cost(y); }, x, gradient);
    const double a = s.cost(x);
    return std::isfinite(a) ? a : std::numeric_limits<double>::infinity();
  } catch (...) {
    s.fail();
    return std::numeric_limits<double>::infinity();
  }
}

/// NLopt's constraint form c(x) <= 0: c = -G_p, its gradient -dg/dx at the fixed MPP.
double nlopt_constraint(unsigned /*n*/, const double* x, double* gradient, void* data) {
  auto& s = *static_cast<Search*>(data);
  try {
    const numerics::PerformanceMeasure p = s.measure(x);
    if (!p.usable()) return std::numeric_limits<double>::infinity();
    if (gradient) {
      unit_gradient([&](const double* y) { return s.g_at(y, p.u); }, x, gradient);
      gradient[0] = -gradient[0];
      gradient[1] = -gradient[1];
    }
    return -p.g;
  } catch (...) {
    s.fail();
    return std::numeric_limits<double>::infinity();
  }
}

std::string design_text(double H, double d) { return fmt::format("H = {:.6g} m, d = {:.6g} m", H, d); }

}  // namespace

UncertaintyProblem hd_design_problem(const UncertaintyProblem& problem, double H, double d,
                                     const HdDesignOptions& hd) {
  UncertaintyProblem p = problem;
  p.nominal = hd_lift(problem.nominal, H, d, hd);
  const int K = model_input_index("K"), R = model_input_index("R");
  for (UncertainInput& in : p.inputs) {
    if (in.input == K) in.distribution = in.distribution.scaled(p.nominal.K / problem.nominal.K);
    if (in.input == R) in.distribution = in.distribution.scaled(p.nominal.R / problem.nominal.R);
  }
  return p;
}

double hd_design_cost(const UncertaintyProblem& problem, double H, double d, const HdDesignOptions& hd) {
  const LiftParameters at = hd_lift(problem.nominal, H, d, hd);
  UncertaintyProblem p = problem;
  p.nominal = at;
  return LiftLimitState(std::move(p)).critical_distance(model_inputs(at));
}

double hd_cost(HdCost cost, const UncertaintyProblem& problem, double H, double d,
               const HdDesignOptions& hd) {
  if (cost == HdCost::kCriticalDistance) return hd_design_cost(problem, H, d, hd);
  return hd.N * M_PI * d * d / 4.0 * H;
}

double hd_performance_measure(const UncertaintyProblem& problem, double H, double d, double beta_t,
                              const HdDesignOptions& hd, std::uint64_t* evaluations) {
  const LiftLimitState ls(hd_design_problem(problem, H, d, hd));
  const numerics::PerformanceMeasure p = numerics::performance_measure(ls.standard_limit_state(), beta_t);
  if (evaluations) *evaluations += ls.evaluations();
  return p.usable() ? p.g : kNaN;
}

ReliabilityHdDesign reliability_design_hd(const UncertaintyProblem& problem, double pf_target,
                                          const HdDesignOptions& hd, const ReliabilityOptions& check,
                                          HdCost cost) {
  if (!(pf_target > 0.0 && pf_target < 0.5))
    throw std::invalid_argument(fmt::format("pf-target must be in (0, 0.5), got {}", pf_target));
  check.rare_event_options().validate(false);
  check_hd_box(problem.nominal, hd);
  ReliabilityHdDesign r;
  Search s;
  s.problem = &problem;
  s.hd = &hd;
  s.unit.box = hd.box;
  s.cost_kind = cost;
  r.cost_kind = cost;
  s.beta_t = -numerics::normal_quantile(pf_target);
  const std::vector<double> lower = {0.0, 0.0}, upper = {1.0, 1.0};
  const double tolerance = kConstraintTolerance * (1.0 + std::abs(problem.nominal.a0));

  // The unconstrained minimum of a (optimize-hd's search, on the unit box).
  const numerics::BoxMinimum free = numerics::minimize_on_box(
      [&](const std::vector<double>& x) { return s.cost(x.data()); }, lower, upper, hd.search);
  if (free.summary.status == numerics::SearchStatus::kFailed) {
    r.status = ReliabilityStatus::kNotConverged;
    r.message =
        "the search for the least a(H, d) found no finite value in the box: " + free.summary.brief_report();
    return r;
  }
  r.H_unconstrained = s.unit.H(free.x.data());
  r.d_unconstrained = s.unit.d(free.x.data());
  r.cost_unconstrained = free.f;
  const numerics::PerformanceMeasure at_free = s.measure(free.x.data());
  r.performance_unconstrained = at_free.usable() ? at_free.g : kNaN;
  std::array<double, 2> x = {free.x[0], free.x[1]};
  if (!(at_free.usable() && at_free.g >= 0.0)) {
    r.constraint_active = true;
    // The most reliable design (max G_p) decides feasibility and, with a grid, seeds SLSQP.
    const numerics::BoxMinimum reliable = numerics::minimize_on_box(
        [&](const std::vector<double>& y) {
          const numerics::PerformanceMeasure p = s.measure(y.data());
          return p.usable() ? -p.g : kNaN;
        },
        lower, upper, hd.search);
    if (s.error) std::rethrow_exception(s.error);
    r.H_most_reliable = s.unit.H(reliable.x.data());
    r.d_most_reliable = s.unit.d(reliable.x.data());
    if (reliable.summary.status != numerics::SearchStatus::kFailed) r.performance_most_reliable = -reliable.f;
    if (!r.performance_most_reliable || *r.performance_most_reliable < -tolerance) {
      ReliabilityOptions form;
      form.max_design_points = 1;
      const ReliabilityResult best =
          run_reliability(hd_design_problem(problem, r.H_most_reliable, r.d_most_reliable, hd), form);
      r.model_evaluations = s.evaluations + best.model_evaluations;
      r.status = ReliabilityStatus::kInfeasible;
      r.message = fmt::format(
          "no (H, d) in the box H = [{}, {}] m, d = [{}, {}] m meets Pf <= {} (beta >= {:.6g}): the most "
          "reliable design found, {}, has FORM Pf = {} (G_p = {} m)",
          hd.box.H_min, hd.box.H_max, hd.box.d_min, hd.box.d_max, pf_target, s.beta_t,
          design_text(r.H_most_reliable, r.d_most_reliable),
          best.pf_form ? fmt::format("{:.4g}", *best.pf_form)
                       : std::string("not resolved (") + best.message + ")",
          r.performance_most_reliable ? fmt::format("{:.4g}", *r.performance_most_reliable) : "none");
      return r;
    }
    // Seed: the feasible point of least a among the most reliable design and a grid of designs.
    x = {reliable.x[0], reliable.x[1]};
    double seed_cost = s.cost(x.data());
    for (std::size_t i = 0; i < kSeedGrid; ++i) {
      for (std::size_t j = 0; j < kSeedGrid; ++j) {
        const std::array<double, 2> y = {numerics::grid_point(0.0, 1.0, i, kSeedGrid),
                                         numerics::grid_point(0.0, 1.0, j, kSeedGrid)};
        const double a = s.cost(y.data());
        if (!(a < seed_cost)) continue;
        const numerics::PerformanceMeasure p = s.measure(y.data());
        if (p.usable() && p.g >= 0.0) {
          x = y;
          seed_cost = a;
        }
      }
    }
    const std::array<double, 2> seed = x;
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, 2);
    if (!opt) throw std::runtime_error("nlopt_create failed");
    s.running = opt;
    nlopt_set_lower_bounds1(opt, 0.0);
    nlopt_set_upper_bounds1(opt, 1.0);
    nlopt_set_min_objective(opt, nlopt_cost, &s);
    nlopt_add_inequality_constraint(opt, nlopt_constraint, &s, tolerance);
    nlopt_set_xtol_abs1(opt, hd.search.x_tolerance);
    nlopt_set_maxeval(opt, hd.search.local_max_evaluations);
    double value = 0.0;
    const nlopt_result code = nlopt_optimize(opt, x.data(), &value);
    nlopt_destroy(opt);
    if (s.error) std::rethrow_exception(s.error);
    const numerics::PerformanceMeasure at = s.measure(x.data());
    const bool met = (code > 0 || code == NLOPT_ROUNDOFF_LIMITED) && at.usable() && at.g >= -tolerance &&
                     s.cost(x.data()) <= seed_cost * (1.0 + 1e-12);
    if (!met) {
      r.status = ReliabilityStatus::kNotConverged;
      r.message = fmt::format(
          "SLSQP did not reach a feasible design of least cost (NLopt result {}, G_p = {:.4g} m at {}); "
          "the feasible seed {} is reported",
          static_cast<int>(code), at.usable() ? at.g : kNaN,
          design_text(s.unit.H(x.data()), s.unit.d(x.data())),
          design_text(s.unit.H(seed.data()), s.unit.d(seed.data())));
      x = seed;
    }
  }
  r.H = s.unit.H(x.data());
  r.d = s.unit.d(x.data());
  r.cost = s.cost(x.data());
  r.a_cr = hd_design_cost(problem, *r.H, *r.d, hd);
  const LiftParameters lift = hd_lift(problem.nominal, *r.H, *r.d, hd);
  r.K = lift.K;
  r.R = lift.R;
  const numerics::PerformanceMeasure at = s.measure(x.data());
  if (at.usable()) r.performance = at.g;

  // FORM and the importance-sampling check at the design.
  ReliabilityOptions o = check;
  o.method = ReliabilityMethod::kImportance;
  o.max_design_points = 1;
  r.check = run_reliability(hd_design_problem(problem, *r.H, *r.d, hd), o);
  r.model_evaluations = s.evaluations + r.check.model_evaluations;
  const ReliabilityResult& c = r.check;
  const std::string summary = fmt::format(
      "{}: cost {:.6g} {}, a(H, d) = {:.6g} m, G_p = {} m; FORM Pf = {} (beta {}); importance sampling ({} "
      "samples): Pf = {}",
      design_text(*r.H, *r.d), *r.cost, cost == HdCost::kRopeVolume ? "m^3" : "m", *r.a_cr,
      r.performance ? fmt::format("{:.4g}", *r.performance) : "none",
      c.pf_form ? fmt::format("{:.4g}", *c.pf_form) : "none",
      c.design_points.empty() ? "none" : fmt::format("{:.6g}", c.design_points[0].beta), o.samples,
      c.pf ? fmt::format("{:.4g} [{:.4g}, {:.4g}]", *c.pf, *c.pf_lower, *c.pf_upper) : "not resolved");
  if (r.status == ReliabilityStatus::kNotConverged) {
    r.message += "; " + summary;
    return r;
  }
  r.message =
      (r.constraint_active
           ? fmt::format("the least cost, {:.6g} at {}, misses the target (G_p = {:.4g} m): the "
                         "constraint is active; ",
                         r.cost_unconstrained, design_text(r.H_unconstrained, r.d_unconstrained),
                         r.performance_unconstrained)
           : std::string("the least cost of the box meets the target (the constraint is inactive); ")) +
      summary;
  if (c.status == ReliabilityStatus::kBelowResolution) r.status = ReliabilityStatus::kBelowResolution;
  return r;
}

}  // namespace liftdyn
