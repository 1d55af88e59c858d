// Paper 1, Secs. 3.2-3.5: the Shuikou (H, d) optimum, the parameter studies of Figs. 4, 5 and 7 and the
// root locus in a.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/root_locus.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {
namespace {

std::string kkt_text(const HdOptimum& o) {
  const auto variable = [](const char* name, const HdVariableKkt& k, double scale, const char* digits) {
    if (k.at_lower || k.at_upper) {
      return fmt::format("{} {}, mu_{} = {}", name, k.at_lower ? "lower" : "upper", name,
                         fmt::format(fmt::runtime(digits), k.multiplier * scale));
    }
    return fmt::format("{} free, da/d{} = {}", name, name, sci(k.derivative * scale, 1));
  };
  return variable("H", o.kkt[0], 1.0, "{:.4f}") + "; " + variable("d", o.kkt[1], 1.0, "{:.1f}");
}

std::string optimum_row(const char* what, const HdOptimum& o) {
  return fmt::format("| {} | {:g} | {:.2f} | {:.3f} | {} |\n", what, o.H, 1e3 * o.d, o.a_min, kkt_text(o));
}

/// Largest relative spread max/min - 1 of the static criterion over the R curves, per swept value.
double largest_spread(const std::vector<std::vector<SweepRow>>& curves) {
  double spread = 0.0;
  for (std::size_t i = 0; i < curves.front().size(); ++i) {
    double lo = INFINITY, hi = 0.0;
    for (const auto& curve : curves) {
      if (!curve[i].a_cr_static) continue;
      lo = std::min(lo, *curve[i].a_cr_static), hi = std::max(hi, *curve[i].a_cr_static);
    }
    if (hi > 0.0) spread = std::max(spread, hi / lo - 1.0);
  }
  return spread;
}

std::vector<std::vector<SweepRow>> r_curves(const LiftParameters& p, const char* parameter, double from,
                                            double to, int steps) {
  std::vector<std::vector<SweepRow>> curves;
  for (double R : {1.5, 2.0, 2.5, 3.0}) {
    SweepOptions options;
    options.parameter = parameter, options.from = from, options.to = to, options.steps = steps;
    options.fixed = {{"R", R}};
    curves.push_back(run_sweep(p, options));
  }
  return curves;
}

}  // namespace

TemplateValues paper1_design_values(const ReportContext& context) {
  TemplateValues v;
  // Sec. 3.4: the Shuikou (H, d) optimum.
  const LiftParameters& shuikou = context.lift("ShuiKou").parameters;
  const HdDesign design = optimize_hd(shuikou);
  const double pub_H = context.pub("p1.sec34.H"), pub_d = context.pub("p1.sec34.d");
  v["pub_a_min"] = context.printed("p1.sec34.a_min");
  v["pub_H"] = context.printed("p1.sec34.H");
  v["pub_d_mm"] = fmt::format("{:g}", 1e3 * pub_d);
  v["eq18_row"] = optimum_row("engine, Eq. (18) as printed", design.eq18);
  v["eq18_corner"] = fixed(hd_critical_distance(shuikou, pub_H, pub_d, HdCriterion::kEq18).value(), 3);
  v["exact_row"] = optimum_row("engine, exact criterion `a_cr_static`", design.exact);
  v["static_check"] = fixed(design.a_cr_static_check, 6);
  v["mu_d_per_mm"] = fmt::format("{:.1f}", 1e-3 * design.exact.kkt[1].multiplier);
  v["mu_H"] = fmt::format("{:.3f}", design.exact.kkt[0].multiplier);
  v["eq18_d_mm"] = fmt::format("{:.1f}", 1e3 * design.eq18.d);
  const auto eq18_at_exact =
      hd_critical_distance(shuikou, design.exact.H, design.exact.d, HdCriterion::kEq18);
  v["criteria_gap"] = eq18_at_exact ? fmt::format("{:.1f} m", *eq18_at_exact - design.exact.a_min) : "-";
  const bool paper_corner = design.exact.kkt[0].at_lower && design.exact.kkt[1].at_upper;
  v["exact_corner"] = paper_corner
                          ? fmt::format("the corner H = {:g} m, d = {:g} mm, the corner paper 1 reports",
                                        design.exact.H, 1e3 * design.exact.d)
                          : fmt::format("at H = {:g} m, d = {:.1f} mm, not the paper's corner",
                                        design.exact.H, 1e3 * design.exact.d);
  v["minima_gap"] = fmt::format("{:.1f} m", design.eq18.a_min - design.exact.a_min);
  v["eq18_interior"] = design.eq18.kkt[1].at_lower || design.eq18.kkt[1].at_upper ? "at a bound" : "interior";

  // Fig. 4: eta against t2 (GouPitan2).
  const LiftParameters& gp = context.lift(kPublishedLift).parameters;
  SweepOptions t2;
  t2.parameter = "t2", t2.from = 0.0, t2.to = 10.0, t2.steps = 101;
  const std::vector<SweepRow> eta = run_sweep(gp, t2);
  double eta_static_dev = 0.0;
  for (const SweepRow& r : eta) {
    if (r.eta_static) eta_static_dev = std::max(eta_static_dev, std::abs(*r.eta_static - 1.0));
  }
  v["eta_eq24_end"] = fixed(eta.back().eta_eq24.value(), 2);
  v["eq18_over_eq23_start"] = fixed(*eta.front().a_cr_eq18 / *eta.front().a_prime_eq23, 3);
  v["eq18_over_eq23_end"] = fixed(*eta.back().a_cr_eq18 / *eta.back().a_prime_eq23, 3);
  v["eta_static_dev"] = eta_static_dev == 0.0 ? "to the last digit" : "within " + sci(eta_static_dev, 0);
  v["eta_t2_zero_status"] = eta.front().status;

  // Fig. 5: xi at the lift's own C and t1.
  const double a_prime_engine =
      a_cr_static(with_parameter(gp, "t2", kVanishingStiffnessRatio)).value().value();
  v["xi_static"] = fixed(a_prime_engine / a_dprime_eq29(gp), 3);
  v["xi_eq30"] = fixed(xi_eq30(gp).value(), 3);

  // Fig. 7: the R curves of the static criterion.
  const auto c_curves = r_curves(gp, "C", 5e8, 5e9, 91);
  const auto k_curves = r_curves(gp, "K", 1e7, 2e8, 96);
  v["r_spread_C"] = fixed(100.0 * largest_spread(c_curves), 1) + " %";
  v["r_spread_K"] = fixed(100.0 * largest_spread(k_curves), 1) + " %";
  const auto kr2_ratio = [&](double R) { return gp.K * R * R / ((1.0 + gp.t1) * gp.C); };
  v["kr2_ratio_low"] = fixed(100.0 * kr2_ratio(1.5), 1);
  v["kr2_ratio_high"] = fixed(100.0 * kr2_ratio(3.0), 1);

  // Root locus in a.
  RootLocusOptions locus;
  locus.from = 5.0, locus.to = 40.0, locus.steps = 141;
  const RootLocus damped = root_locus(gp, locus), undamped = root_locus(gp.undamped(), locus);
  if (damped.crossings.empty()) throw std::runtime_error("report: the root locus has no crossing");
  const RootLocusCrossing& c = damped.crossings.front();
  v["crossings"] =
      damped.crossings.size() == 1 ? "One branch" : fmt::format("{} branches", damped.crossings.size());
  v["crossing_a"] = fixed(c.a, 7);
  v["crossing_kind"] = std::abs(c.eigenvalue.imag()) == 0.0 ? "a real eigenvalue" : "a complex pair";
  v["crossing_direction"] = c.direction < 0 ? "stabilising as a grows" : "destabilising as a grows";
  v["crossing_dof"] = enum_name(c.dominant_dof);
  v["crossing_vs_static"] =
      sci(std::abs(c.a - context.row(kPublishedLift).a_cr_static.value().value()) / c.a, 0);
  const ComplexStateVector above = eigenvalues(state_matrix(gp, 1.05 * c.a));
  v["above_rightmost"] = fmt::format("{:.4f} +- {:.4f} i", above(0).real(), std::abs(above(0).imag()));
  v["undamped_crossings"] = undamped.crossings.empty()
                                ? "no branch crosses (the stable modes are neutral and "
                                  "the diverging branch only reaches the axis)"
                                : fmt::format("{} branches cross", undamped.crossings.size());
  return v;
}

}  // namespace liftdyn::report::detail
