// Paper 1, Table 1 (and the statements of Secs. 3.2-3.3 about it): every critical distance of the seven
// bundled lifts beside the published one.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {
namespace {

struct MinMax {
  double min = INFINITY, max = -INFINITY;
  void add(double x) { min = std::min(min, x), max = std::max(max, x); }
};

}  // namespace

TemplateValues paper1_table1_values(const ReportContext& context) {
  TemplateValues v;
  std::string rows;
  MinMax pub_ratio, other_dev, n_eigen, pub_error_prime, pub_error_dprime;
  std::vector<std::string> n_mismatches;
  int stable = 0;
  for (std::size_t k = 0; k < context.lifts.lifts.size(); ++k) {
    const LiftRecord& record = context.lifts.lifts[k];
    const BatchRow& row = context.batch[k];
    const double pub_a_cr = record.required_published_value("a_cr"),
                 pub_a_prime = record.required_published_value("a_prime");
    const double pub_a_dprime = record.required_published_value("a_dprime"),
                 pub_n = record.required_published_value("n");
    const double eq18 = row.a_cr_eq18.value(), eq23 = row.a_prime_eq23.value();
    rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", row.name,
                        fmt::format("{}", row.a0), fixed(eq18, 3), fmt::format("{:.2f}", pub_a_cr),
                        percent(eq18, pub_a_cr, 2), fixed_or_dash(row.a_cr_static.value(), 3),
                        fixed_or_dash(row.a_cr_eigen.value(), 3), fixed(eq23, 3),
                        fmt::format("{:.2f}", pub_a_prime), fixed(row.a_dprime_eq29, 3),
                        fmt::format("{:.2f}", pub_a_dprime), fixed_or_dash(row.n_eigen, 3),
                        fmt::format("{}", pub_n));
    pub_ratio.add(pub_a_cr / pub_a_prime);
    pub_error_prime.add((pub_a_cr - pub_a_prime) / pub_a_cr);
    pub_error_dprime.add((pub_a_cr - pub_a_dprime) / pub_a_cr);
    if (row.name != kPublishedLift) other_dev.add((eq18 - pub_a_cr) / pub_a_cr);
    if (row.n_eigen) n_eigen.add(*row.n_eigen);
    const double n_from_table = record.required_published_value("a0") / pub_a_cr;
    // Table 1 prints n to two decimals at most: a difference above 0.01 is not rounding.
    if (std::abs(n_from_table - pub_n) > 0.01) {
      n_mismatches.push_back(fmt::format("for {} the printed {} is not {} / {:.2f} = {:.2f}", row.name, pub_n,
                                         record.required_published_value("a0"), pub_a_cr, n_from_table));
    }
    if (row.stable_at_a0 == TriState::kTrue) ++stable;
  }
  v["table1_rows"] = rows;

  const BatchRow& gp = context.row(kPublishedLift);
  const LiftRecord& gp_record = context.lift(kPublishedLift);
  const double gp_pub_a_cr = gp_record.required_published_value("a_cr");
  const double gp_eq18 = gp.a_cr_eq18.value(), gp_static = gp.a_cr_static.value().value();
  v["gp_a_dprime"] = fixed(gp.a_dprime_eq29, 4);
  v["gp_pub_a_dprime"] = fmt::format("{:.2f}", gp_record.required_published_value("a_dprime"));
  v["gp_eq18"] = fixed(gp_eq18, 2);
  v["gp_eq18_dev"] = percent(gp_eq18, gp_pub_a_cr, 2);
  v["gp_pub_a_cr"] = fmt::format("{:.2f}", gp_pub_a_cr);
  v["gp_pub_a_prime"] = fmt::format("{:.2f}", gp_record.required_published_value("a_prime"));
  v["pub_ratio_min"] = fixed(pub_ratio.min, 4);
  v["pub_ratio_max"] = fixed(pub_ratio.max, 4);
  v["gp_eq18_over_eq23"] = fixed(gp_eq18 / gp.a_prime_eq23.value(), 3);
  v["other_dev_min"] = signed_percent(other_dev.min, 1);
  v["other_dev_max"] = signed_percent(other_dev.max, 1);
  v["gp_static"] = fixed(gp_static, 3);
  v["gp_static_vs_eq18"] = percent(gp_static, gp_eq18, 1);
  v["gp_static_vs_table1"] = percent(gp_static, gp_pub_a_cr, 1);
  v["gp_static_vs_eq23"] = percent(gp_static, gp.a_prime_eq23.value(), 1);
  v["gp_static_vs_eq29"] = percent(gp_static, gp.a_dprime_eq29, 1);
  v["n_mismatches"] = n_mismatches.empty() ? "every printed n is a0 / a_cr to its printed digits"
                                           : fmt::format("{}", fmt::join(n_mismatches, "; "));
  v["n_match_count"] = std::to_string(context.lifts.lifts.size() - n_mismatches.size());
  v["stable_count"] = stable == static_cast<int>(context.lifts.lifts.size())
                          ? fmt::format("all {}", stable)
                          : fmt::format("{} of {}", stable, context.lifts.lifts.size());
  v["n_eigen_min"] = fixed(n_eigen.min, 1);
  v["n_eigen_max"] = fixed(n_eigen.max, 1);

  // Sec. 3.3: "the greatest error between a_cr and a' is 3.47 % while 5.22 % between a_cr and a''".
  v["pub_max_error_prime"] = context.printed("p1.sec33.max_error_a_prime");
  v["pub_max_error_dprime"] = context.printed("p1.sec33.max_error_a_dprime");
  v["table1_max_error_prime"] = fixed(100.0 * pub_error_prime.max, 2);
  v["table1_max_error_dprime"] = fixed(100.0 * pub_error_dprime.max, 2);
  const bool reproduced = v["table1_max_error_prime"] == v["pub_max_error_prime"] &&
                          v["table1_max_error_dprime"] == v["pub_max_error_dprime"];
  v["sec33_verdict"] =
      reproduced ? "the paper's numbers, so its errors are relative to a_cr" : "not the paper's numbers";
  MinMax engine_error_prime, engine_error_dprime;
  for (const BatchRow& row : context.batch) {
    engine_error_prime.add((*row.a_cr_eq18 - *row.a_prime_eq23) / *row.a_cr_eq18);
    engine_error_dprime.add((*row.a_cr_eq18 - row.a_dprime_eq29) / *row.a_cr_eq18);
  }
  v["engine_max_error_prime"] = fixed(100.0 * engine_error_prime.max, 2);
  v["engine_max_error_dprime"] = fixed(100.0 * engine_error_dprime.max, 2);

  // Sec. 3.2: the extreme points t2' of eta (Eq. 26), "the maximum ... is 314 (the ShuiKou ship lift)".
  std::string t2_rows;
  bool all_outside = true;
  for (const LiftRecord& record : context.lifts.lifts) {
    const auto printed = t2_extrema_eq26_printed(record.parameters);
    const auto exact = t2_extrema_of_eta(record.parameters);
    const auto pair = [](const std::optional<std::array<double, 2>>& t) {
      return t ? fmt::format("{:.2f}, {:.2f}", std::min(t->at(0), t->at(1)), std::max(t->at(0), t->at(1)))
               : std::string("no real value");
    };
    t2_rows += fmt::format("| {} | {} | {} |\n", record.parameters.name, pair(printed), pair(exact));
    for (const auto& t : {printed, exact}) {
      if (t && ((t->at(0) >= 0.0 && t->at(0) <= 10.0) || (t->at(1) >= 0.0 && t->at(1) <= 10.0)))
        all_outside = false;
    }
  }
  v["t2_extrema_rows"] = t2_rows;
  v["t2_extrema_verdict"] = all_outside
                                ? "Every extreme point lies outside 0 <= t2 <= 10, as the paper says."
                                : "Some extreme point lies inside 0 <= t2 <= 10, unlike the paper's claim.";
  v["pub_t2_extreme_max"] = context.printed("p1.sec32.t2_extreme_max");
  return v;
}

}  // namespace liftdyn::report::detail
