// Paper 2 (Bugaric & Vukovic 2002): the integration constants of Tables 1-2, the costs of Eq. (8) that
// the paper compares in words, the residual sway, and the three solvers of the optimal problem.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "report_format.hpp"
#include "sections.hpp"

namespace liftdyn::report::detail {
namespace {

using namespace liftdyn::crane;

constexpr double kLengths[] = {6.0, 7.0, 8.0};
constexpr double kSpeeds[] = {5.0 / 6.0, 1.05, 4.0 / 3.0};  // 3, 3.78, 4.8 km/h
const char* const kSpeedLabels[] = {"0.8333", "1.05", "1.3333"};
/// T = factor * 2 pi sqrt(L/g): Table 1 (Eq. 19) and Table 2 (Eq. 24).
constexpr double kTableFactors[] = {1.0, 0.75};

std::string key(int table, int l, int c, int v) {
  return fmt::format("p2.table{}.L{:g}.C{}.V{}", table, kLengths[l], c + 1, kSpeedLabels[v]);
}

/// The largest relative deviation from table `table` (1 or 2) of the constants computed with the given
/// g, speeds and period formula; `accelerate` compares the acceleration task with the printed braking
/// constants as the paper states it (same magnitudes, opposite signs) except C6 = V - C6(braking).
struct Deviation {
  double largest = 0.0;
  int l = 0, c = 0, v = 0;
};
Deviation table_deviation(const ReportContext& context, int table, double g, const double* speeds, double pi,
                          Task task = Task::kBrake) {
  Deviation d;
  for (int l = 0; l < 3; ++l) {
    const Pendulum pendulum{kLengths[l], g};
    const double T = kTableFactors[table - 1] * 2.0 * pi * std::sqrt(kLengths[l] / g);
    for (int v = 0; v < 3; ++v) {
      const IntegrationConstants C = integration_constants(pendulum, task, speeds[v], T);
      for (int c = 0; c < 6; ++c) {
        double printed = context.pub(key(table, l, c, v));
        if (task == Task::kAccelerate) printed = c < 5 ? -printed : kSpeeds[v] - printed;
        const double dev = std::abs(C(c) - printed) / std::abs(printed);
        if (dev > d.largest) d = {dev, l, c, v};
      }
    }
  }
  return d;
}

std::string constants_table(const ReportContext& context, int table) {
  std::string rows;
  for (int l = 0; l < 3; ++l) {
    const Pendulum pendulum{kLengths[l]};
    const double T = kTableFactors[table - 1] * pendulum.period();
    std::array<IntegrationConstants, 3> C;
    for (int v = 0; v < 3; ++v)
      C[static_cast<std::size_t>(v)] = integration_constants(pendulum, Task::kBrake, kSpeeds[v], T);
    for (int c = 0; c < 6; ++c) {
      rows += fmt::format("| {:g} | C{} |", kLengths[l], c + 1);
      for (int v = 0; v < 3; ++v) {
        const std::string& printed = context.printed(key(table, l, c, v));
        const double engine = C[static_cast<std::size_t>(v)](c), pub = context.pub(key(table, l, c, v));
        rows += fmt::format(" {} | {:.7f} | {} |", printed, engine,
                            signed_sci((engine - pub) / std::abs(pub), 1));
      }
      rows += "\n";
    }
  }
  return rows;
}

std::string where(const Deviation& d) {
  return fmt::format("L = {:g} m, V = {} m/s, C{}", kLengths[d.l], kSpeedLabels[d.v], d.c + 1);
}

ManoeuvreSummary summary(Method method, double L, double V, std::optional<double> T = {}) {
  ManoeuvreRequest request;
  request.method = method, request.pendulum = Pendulum{L}, request.V = V, request.T = T;
  return summarize(plan_manoeuvre(request), TrolleyData{});
}

}  // namespace

TemplateValues paper2_values(const ReportContext& context) {
  TemplateValues v;
  std::string periods_1, periods_2;
  for (double L : kLengths) {
    periods_1 += (periods_1.empty() ? "" : ", ") + fmt::format("{:.6f}", Pendulum{L}.period());
    periods_2 += (periods_2.empty() ? "" : ", ") + fmt::format("{:.6f}", 0.75 * Pendulum{L}.period());
  }
  v["periods_table1"] = periods_1;
  v["periods_table2"] = periods_2;
  v["table1_rows"] = constants_table(context, 1);
  v["table2_rows"] = constants_table(context, 2);

  const Deviation d1 = table_deviation(context, 1, kStandardGravity, kSpeeds, kPi);
  const Deviation d2 = table_deviation(context, 2, kStandardGravity, kSpeeds, kPi);
  const Deviation& worst = d1.largest >= d2.largest ? d1 : d2;
  v["largest"] = sci(std::max(d1.largest, d2.largest), 2);
  v["largest_table"] = d1.largest >= d2.largest ? "Table 1" : "Table 2";
  v["largest_where"] = where(worst);
  v["largest_printed"] = context.printed(key(d1.largest >= d2.largest ? 1 : 2, worst.l, worst.c, worst.v));
  v["table1_largest"] = sci(d1.largest, 2);
  v["table1_where"] = where(d1);
  v["table2_largest"] = sci(d2.largest, 2);
  v["table2_where"] = where(d2);

  // What was ruled out as the cause of the deviation.
  const auto both = [&](double g, const double* speeds, double pi) {
    return sci(std::max(table_deviation(context, 1, g, speeds, pi).largest,
                        table_deviation(context, 2, g, speeds, pi).largest),
               1);
  };
  constexpr double kRoundedSpeeds[] = {0.8333, 1.05, 1.3333};
  v["dev_g_981"] = both(9.81, kSpeeds, kPi);
  v["dev_rounded_speeds"] = both(kStandardGravity, kRoundedSpeeds, kPi);
  v["dev_rounded_pi"] = both(kStandardGravity, kSpeeds, 3.14159);
  v["dev_g_98066"] = both(9.8066, kSpeeds, kPi);
  double smallest = INFINITY;
  for (const PublishedValue& entry : context.published->entries()) {
    if (entry.key.rfind("p2.", 0) == 0) smallest = std::min(smallest, std::abs(entry.value));
  }
  v["smallest_printed"] = fmt::format("{:.7f}", smallest);
  v["rounding_relative"] = sci(5e-8 / smallest, 1);
  v["accelerate_largest"] =
      sci(std::max(table_deviation(context, 1, kStandardGravity, kSpeeds, kPi, Task::kAccelerate).largest,
                   table_deviation(context, 2, kStandardGravity, kSpeeds, kPi, Task::kAccelerate).largest),
          1);

  // Costs of Eq. (8): optimal against adaptive and digital at the same T.
  std::string cost_rows;
  double adaptive_min = INFINITY, adaptive_max = 0.0, digital_min = INFINITY, digital_max = 0.0;
  for (double L : kLengths) {
    for (double V : kSpeeds) {
      const ManoeuvreSummary adaptive = summary(Method::kAdaptive, L, V),
                             digital = summary(Method::kDigital, L, V);
      const ManoeuvreSummary opt_a = summary(Method::kOptimal, L, V, adaptive.T);
      const ManoeuvreSummary opt_d = summary(Method::kOptimal, L, V, digital.T);
      cost_rows += fmt::format("| {:g} | {:.4f} | {:.6f} | {:.6f} | {:.6f} | {:.6f} | {:.6f} | {:.6f} |\n", L,
                               V, adaptive.T, adaptive.cost, opt_a.cost, digital.T, digital.cost, opt_d.cost);
      adaptive_min = std::min(adaptive_min, adaptive.cost / opt_a.cost - 1.0);
      adaptive_max = std::max(adaptive_max, adaptive.cost / opt_a.cost - 1.0);
      digital_min = std::min(digital_min, digital.cost / opt_d.cost - 1.0);
      digital_max = std::max(digital_max, digital.cost / opt_d.cost - 1.0);
    }
  }
  v["cost_rows"] = cost_rows;
  v["adaptive_excess_min"] = sci(adaptive_min, 0);
  v["adaptive_excess_max"] = sci(adaptive_max, 0);
  v["digital_excess"] = fixed(100.0 * digital_min, 1) == fixed(100.0 * digital_max, 1)
                            ? fixed(100.0 * digital_min, 1) + " %"
                            : fixed(100.0 * digital_min, 1) + " to " + fixed(100.0 * digital_max, 1) + " %";

  // Residual sway and the three solvers at L = 7 m, V = 1.05 m/s.
  const Pendulum seven{7.0};
  const ManoeuvreSummary adaptive = summary(Method::kAdaptive, 7.0, 1.05),
                         digital = summary(Method::kDigital, 7.0, 1.05);
  const ManoeuvreSummary optimal = summary(Method::kOptimal, 7.0, 1.05, seven.period());
  const auto pair = [](const ManoeuvreSummary& s) {
    const auto tiny = [](double x) { return x == 0.0 ? std::string("0") : sci(std::abs(x), 0); };
    return fmt::format("{} rad and {} rad/s", tiny(s.residual_psi), tiny(s.residual_psi_dot));
  };
  v["residual_adaptive"] = pair(adaptive);
  v["residual_digital"] = pair(digital);
  v["residual_optimal"] = pair(optimal);
  v["u_peak_optimal"] =
      fmt::format("{:.2f}", summary(Method::kOptimal, 7.0, 1.05, 0.75 * seven.period()).u_peak);
  v["u_peak_digital"] = fmt::format("{:.2f}", digital.u_peak);

  for (const auto& [name, factor] : {std::pair<std::string, double>{"tn", 1.0}, {"tn075", 0.75}}) {
    const double T = factor * seven.period();
    const OptimalSolution exact = solve_optimal_exact(seven, Task::kBrake, 1.05, T);
    const OptimalShooting shot = solve_optimal_shooting(seven, Task::kBrake, 1.05, T);
    v[name + "_iterations"] = std::to_string(shot.report.iterations);
    v[name + "_flows"] = std::to_string(shot.report.flow_evaluations);
    v[name + "_residual"] = sci(shot.report.residual_norm, 1);
    v[name + "_lambda_difference"] =
        sci((shot.solution.initial.tail<3>() - exact.initial.tail<3>()).cwiseAbs().maxCoeff(), 1);
    if (factor == 1.0) {
      v["T"] = fmt::format("{:.15g}", T);
      v["condition"] = fmt::format("{:.0f}", exact.condition_number);
      v["cost_exact"] = fmt::format("{:.10f}", optimal_cost(exact));
      v["cost_shooting"] = fmt::format("{:.10f}", optimal_cost(shot.solution));
      const IntegrationConstants C = integration_constants(seven, Task::kBrake, 1.05, T);
      const ClosedFormCoefficients cf = closed_form_coefficients(seven);
      double closed_form = 0.0;
      for (int k = 0; k <= 1000; ++k) {
        const double t = T * k / 1000.0;
        const CostateVector X = optimal_state_at(exact, t);
        const Eigen::Vector4d exact_point(X(0), X(1), X(2), control_row(seven) * X);
        closed_form =
            std::max(closed_form, (closed_form_basis(seven, cf, t) * C - exact_point).cwiseAbs().maxCoeff());
      }
      v["closed_form_difference"] = sci(closed_form, 1);
    }
  }
  return v;
}

}  // namespace liftdyn::report::detail
