// Paper 1, Eq. (20) and Eqs. (22): the characteristic polynomial and the Hurwitz determinants of
// GouPitan2 at a = a0 beside the printed ones.

#include <fmt/format.h>

#include <cmath>

#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {

std::string printed_quadratic(const ReportContext& context, int i) {
  const std::string& c0 = context.printed(fmt::format("p1.sec31.b{}_p", i));
  return fmt::format("{} a^2 {} {}", context.printed(fmt::format("p1.sec31.b{}_q", i)),
                     c0[0] == '-' ? '-' : '+', c0[0] == '-' ? c0.substr(1) : c0);
}

TemplateValues paper1_polynomial_values(const ReportContext& context) {
  TemplateValues v;
  const LiftParameters& p = context.lift(kPublishedLift).parameters;
  const StabilityReport s = analyze_stability(state_matrix(p, p.a0));
  const PolynomialCoefficients& b = s.coefficients;
  std::string rows;
  for (int i = 1; i <= kPolynomialDegree; ++i) {
    const std::string key = fmt::format("p1.eq20.b{}", i);
    rows += fmt::format("| b{} | {} | {} | {} |\n", i, context.printed(key), sci(b(i), 2),
                        fmt::format("{:.3g}", b(i) / context.pub(key)));
  }
  v["a0"] = fmt::format("{}", p.a0);
  v["eq20_rows"] = rows;
  const auto ratio = [&](int i) { return b(i) / context.pub(fmt::format("p1.eq20.b{}", i)); };
  v["b2_dev"] = fmt::format("{:.2f} %", 100.0 * std::abs(ratio(2) - 1.0));
  v["b4_ratio"] = fmt::format("{:.2f}", ratio(4));
  v["b12_ratio"] = fmt::format("{:.2g}", ratio(12));
  v["b14_ratio"] = fmt::format("{:.2g}", ratio(14));
  v["b1_factor"] = fmt::format("{:.1f}", context.pub("p1.eq20.b1") / b(1));
  v["pub_b1"] = context.printed("p1.eq20.b1");
  v["pub_delta1"] = context.printed("p1.eq22.delta1");

  std::string deltas;
  for (int k = 1; k < kPolynomialDegree; k += 2) {
    const ScaledValue& d = s.hurwitz.delta[static_cast<std::size_t>(k - 1)];
    const double mantissa = std::pow(10.0, d.log10_abs - std::floor(d.log10_abs));
    const std::string engine = fmt::format("{}{:.1f}e{}", d.sign < 0 ? "-" : "", mantissa,
                                           static_cast<int>(std::floor(d.log10_abs)));
    deltas += fmt::format("| Delta_{} | {} | {} |\n", k, context.printed(fmt::format("p1.eq22.delta{}", k)),
                          d.sign == 0 ? "0" : engine);
  }
  v["delta_rows"] = deltas;
  v["hurwitz_verdict"] = s.hurwitz.all_positive
                             ? "All engine determinants are positive, as in the paper"
                             : "Not every engine determinant is positive, unlike the paper";

  // Sec. 3.1: the printed quadratics and minima (Fig. 3).
  const double q14 = context.pub("p1.sec31.b14_q"), p14 = context.pub("p1.sec31.b14_p");
  v["pub_min_b"] = fmt::format("[{}, {}, {}, {}, {}]", context.printed("p1.sec31.min_b10"),
                               context.printed("p1.sec31.min_b11"), context.printed("p1.sec31.min_b12"),
                               context.printed("p1.sec31.min_b13"), context.printed("p1.sec31.min_b14"));
  v["pub_b12"] = printed_quadratic(context, 12);
  v["pub_b13"] = printed_quadratic(context, 13);
  v["pub_b14"] = printed_quadratic(context, 14);
  v["pub_b14_root"] = fixed(std::sqrt(-p14 / q14), 2);
  v["pub_a_cr"] = context.printed("p1.sec31.a_cr");
  v["b14_at_a0"] = sci(b(kPolynomialDegree), 1);
  return v;
}

}  // namespace liftdyn::report::detail
