// Paper 1, Sec. 3.1: the minima of b10..b14 over a in [0, 200] m, the quadratics of Fig. 3 and the root
// of b14 beside the static criterion.

#include <fmt/format.h>

#include <cmath>

#include "liftdyn/shiplift/coefficient_search.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {
namespace {

/// b_i(a) = p_i + q_i a^2 (coefficient_search.hpp) from b_i at kSmallestDistance and at a = a_fit.
struct Quadratic {
  double p = 0.0, q = 0.0;
};
constexpr double kFitDistance = 10.0;  // [m], the middle of Fig. 3's range

Quadratic fit(const LiftParameters& lift, int i) {
  const double p = coefficients_at(lift, kSmallestDistance)(i);
  return {p, (coefficients_at(lift, kFitDistance)(i) - p) / (kFitDistance * kFitDistance)};
}

std::string quadratic_text(const Quadratic& c) {
  return fmt::format("{} {} {} a^2", sci(c.p, 2), c.q < 0.0 ? '-' : '+', sci(std::abs(c.q), 2));
}

}  // namespace

TemplateValues paper1_coefficient_values(const ReportContext& context) {
  TemplateValues v;
  const LiftParameters& p = context.lift(kPublishedLift).parameters;
  const std::vector<CoefficientMinimum> minima = minimize_coefficients(p);
  std::string rows;
  for (const CoefficientMinimum& m : minima) {
    rows += fmt::format("| {} | {} | {} | {} |\n", m.i, sci(m.min, 3), fmt::format("{:g}", m.argmin),
                        context.printed(fmt::format("p1.sec31.min_b{}", m.i)));
  }
  v["minima_rows"] = rows;
  v["smallest_distance"] = sci(kSmallestDistance, 0);

  const Quadratic b12 = fit(p, 12), b13 = fit(p, 13), b14 = fit(p, 14);
  const auto pub = [&](const char* key) { return context.pub(std::string("p1.sec31.") + key); };
  v["b12"] = quadratic_text(b12);
  v["b13"] = quadratic_text(b13);
  v["b14"] = quadratic_text(b14);
  v["b12_ratio"] = fixed(b12.q / b12.p, 3);
  v["pub_b12_ratio"] = fixed(pub("b12_q") / pub("b12_p"), 3);
  v["pub_b12"] = printed_quadratic(context, 12);
  v["pub_b13"] = printed_quadratic(context, 13);
  v["pub_b14"] = printed_quadratic(context, 14);
  v["pub_b13_root"] = fixed(std::sqrt(-pub("b13_p") / pub("b13_q")), 0);
  v["pub_b14_root"] = fixed(std::sqrt(-pub("b14_p") / pub("b14_q")), 2);
  v["pub_a_cr"] = context.printed("p1.sec31.a_cr");
  const bool b13_positive = b13.p > 0.0 && b13.q >= 0.0;
  v["b13_sign"] = b13_positive ? "> 0 for every a" : "changes sign";
  v["b14_root"] = b14.p < 0.0 && b14.q > 0.0 ? fixed(std::sqrt(-b14.p / b14.q), 3) : "none";

  std::string roots;
  double largest = 0.0;
  for (std::size_t k = 0; k < context.lifts.lifts.size(); ++k) {
    const LiftParameters& lift = context.lifts.lifts[k].parameters;
    const numerics::RootSearchResult root = b14_root(lift);
    const double a_static = context.batch[k].a_cr_static.value().value();
    const double difference = std::abs(root.root - a_static) / a_static;
    largest = std::max(largest, difference);
    roots += fmt::format("| {} | {} | {} | {} |\n", lift.name, fixed(root.root, 7), fixed(a_static, 7),
                         sci(difference, 1));
  }
  v["b14_root_rows"] = roots;
  v["b14_root_largest"] = sci(largest, 1);
  return v;
}

}  // namespace liftdyn::report::detail
