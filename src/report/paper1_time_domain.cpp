// Paper 1, Sec. 4: the time-domain critical distance (Figs. 8-9), by bisection between diverging and
// non-diverging 500 s runs, with the three integrators on every bundled lift.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/divergence.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {
namespace {

constexpr std::array<IntegratorKind, 3> kKinds = {IntegratorKind::kRk45, IntegratorKind::kCvode,
                                                  IntegratorKind::kExact};

/// Bisections of one lift: [damped, undamped][rk45, cvode, exact].
using LiftBisections = std::array<std::array<DivergenceBisection, 3>, 2>;

DivergenceBisection bisect(const LiftParameters& p, IntegratorKind kind) {
  DivergenceBisectionOptions options;
  options.integrator = options.integrator.with_kind(kind);
  return bisect_divergence([&](double a) { return state_matrix(p, a); }, paper_initial_state(), p.a0,
                           options);
}

double sigma_at(const LiftParameters& p, double a) { return spectral_abscissa(state_matrix(p, a)); }

DivergenceRun run_at(const LiftParameters& p, double a, const DivergenceRule& rule = {}) {
  return classify_run(state_matrix(p, a), paper_initial_state(), rule,
                      IntegratorOptions{}.with_kind(IntegratorKind::kExact));
}

std::string mm(double metres) { return fmt::format("{:.1f} mm", 1e3 * metres); }
std::string mm_fine(double metres) { return fmt::format("{:.2f} mm", 1e3 * metres); }

}  // namespace

TemplateValues paper1_time_domain_values(const ReportContext& context) {
  const std::vector<LiftRecord>& lifts = context.lifts.lifts;
  std::vector<LiftBisections> runs(lifts.size());
  const std::size_t count = lifts.size() * 6;
  // CVODE (Adams, fixed-point iteration) costs about 4 times RK45 on this non-stiff problem:
  // it runs on the published lift only, RK45 and the exact propagator on every lift.
  numerics::parallel_for(count, numerics::resolve_threads(0, count, "report"), [&](std::size_t j) {
    const LiftParameters& p = lifts[j / 6].parameters;
    const std::size_t damping = (j % 6) / 3, kind = j % 3;
    if (kKinds[kind] == IntegratorKind::kCvode && p.name != kPublishedLift) return;
    runs[j / 6][damping][kind] = bisect(damping == 0 ? p : p.undamped(), kKinds[kind]);
  });
  for (std::size_t k = 0; k < lifts.size(); ++k) {
    for (const auto& by_damping : runs[k]) {
      for (std::size_t kind = 0; kind < kKinds.size(); ++kind) {
        if (kKinds[kind] == IntegratorKind::kCvode && lifts[k].parameters.name != kPublishedLift) continue;
        if (by_damping[kind].status != BisectionStatus::kFound)
          throw std::runtime_error("report: a time-domain bisection failed: " + by_damping[kind].message);
      }
    }
  }

  TemplateValues v;
  std::string rows;
  double max_dev = 0.0, sigma_min = INFINITY, sigma_max = 0.0, max_growth = 0.0;
  std::size_t worst = 0;
  for (std::size_t k = 0; k < lifts.size(); ++k) {
    const LiftParameters& p = lifts[k].parameters;
    const double eigen = context.batch[k].a_cr_eigen.value().value();
    double lift_dev = 0.0;
    std::string cells;
    for (const auto& by_damping : runs[k]) {
      for (std::size_t kind : {std::size_t{0}, std::size_t{2}}) {  // rk45, exact
        cells += " " + fixed(by_damping[kind].a_cr, 4) + " |";
        lift_dev = std::max(lift_dev, std::abs(by_damping[kind].a_cr - eigen) / eigen);
      }
    }
    rows += fmt::format("| {} | {} |{} {} |\n", p.name, fixed(eigen, 4), cells, signed_percent(-lift_dev, 3));
    if (lift_dev > max_dev) max_dev = lift_dev, worst = k;
    const double sigma = sigma_at(p, runs[k][0][2].a_diverging);
    sigma_min = std::min(sigma_min, sigma), sigma_max = std::max(sigma_max, sigma);
    max_growth = std::max({max_growth, run_at(p, p.a0).max_growth, run_at(p.undamped(), p.a0).max_growth});
  }
  v["lift_rows"] = rows;
  v["max_dev"] = fixed(100.0 * max_dev, 2) + " %";
  v["sigma_min"] = sci(sigma_min, 1);
  v["sigma_max"] = sci(sigma_max, 1);
  v["max_stable_growth"] = fixed(max_growth, 2);

  // GouPitan2 against Sec. 4.
  const std::size_t gp_index = static_cast<std::size_t>(
      std::find_if(lifts.begin(), lifts.end(),
                   [](const LiftRecord& r) { return r.parameters.name == kPublishedLift; }) -
      lifts.begin());
  const LiftParameters& p = lifts[gp_index].parameters;
  const LiftBisections& gp = runs[gp_index];
  const BatchRow& row = context.batch[gp_index];
  const double eigen = row.a_cr_eigen.value().value(), eq18 = row.a_cr_eq18.value();
  const double pub_damped = context.pub("p1.sec4.a_cr_damped"),
               pub_undamped = context.pub("p1.sec4.a_cr_undamped");
  const double pub_eq18 = context.pub("p1.sec31.a_cr");
  const auto by_integrator = [](const std::array<DivergenceBisection, 3>& b) {
    if (fixed(b[0].a_cr, 4) == fixed(b[1].a_cr, 4) && fixed(b[1].a_cr, 4) == fixed(b[2].a_cr, 4))
      return fixed(b[0].a_cr, 4) + " (rk45, cvode, exact)";
    if (fixed(b[0].a_cr, 4) == fixed(b[1].a_cr, 4))
      return fixed(b[0].a_cr, 4) + " (rk45, cvode), " + fixed(b[2].a_cr, 4) + " (exact)";
    return fixed(b[0].a_cr, 4) + " (rk45), " + fixed(b[1].a_cr, 4) + " (cvode), " + fixed(b[2].a_cr, 4) +
           " (exact)";
  };
  v["pub_damped"] = context.printed("p1.sec4.a_cr_damped");
  v["pub_undamped"] = context.printed("p1.sec4.a_cr_undamped");
  v["pub_diverging_damped"] = context.printed("p1.sec4.a_diverging_damped");
  v["pub_diverging_undamped"] = context.printed("p1.sec4.a_diverging_undamped");
  v["gp_damped"] = by_integrator(gp[0]);
  v["gp_undamped"] = by_integrator(gp[1]);
  v["gp_damped_dev"] = percent(gp[0][0].a_cr, pub_damped, 1);
  v["gp_undamped_dev"] = percent(gp[1][0].a_cr, pub_undamped, 1);
  v["gp_eigen"] = fixed(eigen, 4);
  v["gp_static"] = fixed(row.a_cr_static.value().value(), 4);
  v["gp_eq18"] = fixed(eq18, 3);
  v["pub_eq18"] = context.printed("p1.sec31.a_cr");
  v["gp_eq18_dev"] = percent(eq18, pub_eq18, 1);
  v["gp_eq29"] = fixed(row.a_dprime_eq29, 3);
  v["gp_eq29_dev"] =
      percent(row.a_dprime_eq29, context.lift(kPublishedLift).required_published_value("a_dprime"), 1);
  v["pub_a_dprime"] =
      fmt::format("{:.2f}", context.lift(kPublishedLift).required_published_value("a_dprime"));
  // The paper's "errors" 9.02 % and 9.30 % are (Eq. 18 - time) / time.
  v["pub_error_damped"] = context.printed("p1.sec4.error_damped");
  v["pub_error_undamped"] = context.printed("p1.sec4.error_undamped");
  v["pub_error_damped_check"] = fixed(100.0 * (pub_eq18 - pub_damped) / pub_damped, 2);
  v["pub_error_undamped_check"] = fixed(100.0 * (pub_eq18 - pub_undamped) / pub_undamped, 2);
  v["gp_error_damped"] = fixed(100.0 * (eq18 - gp[0][0].a_cr) / gp[0][0].a_cr, 2);
  v["gp_error_undamped"] = fixed(100.0 * (eq18 - gp[1][0].a_cr) / gp[1][0].a_cr, 2);
  v["gp_runs"] = std::to_string(gp[0][0].runs);
  v["a0"] = fmt::format("{}", p.a0);

  // Item 1: the time-domain value lies just below the eigenvalue one.
  v["gp_time_vs_eigen"] = percent(gp[0][0].a_cr, eigen, 2);
  // Item 2: the engine's model at the paper's 17.18 m.
  const DivergenceRun at_pub = run_at(p, pub_damped);
  v["sigma_pub_damped"] = fmt::format("{:+.3f}", sigma_at(p, pub_damped));
  v["sigma_pub_undamped"] = fmt::format("{:+.3f}", sigma_at(p.undamped(), pub_damped));
  v["pub_damped_doubling_time"] = fmt::format("{:.0f} s", at_pub.integration.summary.t_final);
  v["pub_damped_verdict"] = enum_name(at_pub.verdict);
  // Item 3: damped against undamped.
  v["gp_damped_minus_undamped"] = mm(gp[0][0].a_cr - gp[1][0].a_cr);
  v["pub_damped_minus_undamped"] = fmt::format("{:.0f} cm", 100.0 * (pub_damped - pub_undamped));
  // Item 4: the rule's resolution.
  const double a_div = gp[0][2].a_diverging;
  v["gp_sigma_at_diverging"] = sci(sigma_at(p, a_div), 1);
  v["gp_diverging_below_eigen"] = mm(eigen - a_div);
  v["gp_mode_growth"] = fixed(std::exp(sigma_at(p, a_div) * kPaperSimulationTime), 1);
  v["gp_cr_below_eigen"] = mm(eigen - gp[0][2].a_cr);
  // Item 5: the plain norm.
  DivergenceRule plain;
  plain.weights = StateVector::Ones();
  v["plain_norm_growth"] = fixed(run_at(p, p.a0, plain).max_growth, 1);
  v["pitch_norm_growth"] = fixed(run_at(p, p.a0).max_growth, 2);
  v["rope_stretch"] = fmt::format("{:.1f} cm", 100.0 * p.a0 * kPaperInitialAlpha / 2.0);
  // Item 6: the integrators.
  const auto spread = [](const std::array<DivergenceBisection, 3>& b) {
    const auto [lo, hi] = std::minmax({b[0].a_cr, b[1].a_cr, b[2].a_cr});
    return hi - lo;
  };
  v["gp_spread_damped"] = mm_fine(spread(gp[0]));
  v["gp_spread_undamped"] = mm_fine(spread(gp[1]));
  v["gp_rk45_cvode"] =
      mm_fine(std::max(std::abs(gp[0][0].a_cr - gp[0][1].a_cr), std::abs(gp[1][0].a_cr - gp[1][1].a_cr)));
  // Figs. 8-9 (scripts/figures.sh): 1 cm below and above the exact propagator's a_cr, rounded to 0.1 mm.
  for (const auto& [key, lift, b] :
       {std::tuple{"fig8_verdicts", p, gp[0][2]}, {"fig9_verdicts", p.undamped(), gp[1][2]}}) {
    const double a_cr = std::round(b.a_cr * 1e4) / 1e4;
    v[key] = fmt::format("{} below and {} above", enum_name(run_at(lift, a_cr - 0.01).verdict),
                         enum_name(run_at(lift, a_cr + 0.01).verdict));
  }
  for (const auto& [key, lift, damping] :
       {std::tuple{"fig8_paper_verdicts", p, "damped"}, {"fig9_paper_verdicts", p.undamped(), "undamped"}}) {
    // Init-captures: a structured binding is not capturable before C++20.
    const auto verdict = [&context, &model = lift, suffix = damping](const char* which) {
      return enum_name(run_at(model, context.pub(fmt::format("p1.sec4.{}_{}", which, suffix))).verdict);
    };
    const std::string below = verdict("a_diverging"), at = verdict("a_cr");
    v[key] = below == at ? "both " + below : fmt::format("{} below and {} at the paper's value", below, at);
  }
  // The lift that deviates most.
  const LiftParameters& w = lifts[worst].parameters;
  const double w_eigen = context.batch[worst].a_cr_eigen.value().value(),
               w_div = runs[worst][0][2].a_diverging;
  v["worst_lift"] = w.name;
  v["worst_sigma"] = sci(sigma_at(w, w_div), 1);
  v["worst_below"] = mm(w_eigen - w_div);
  v["gp_below"] = mm(eigen - a_div);
  v["gp_sigma"] = sci(sigma_at(p, a_div), 1);
  return v;
}

}  // namespace liftdyn::report::detail
