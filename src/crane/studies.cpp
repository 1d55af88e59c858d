#include "liftdyn/crane/studies.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liftdyn::crane {

std::vector<ConstantsRow> integration_constants_table(double T_factor, Task task) {
  if (!(std::isfinite(T_factor) && T_factor > 0.0))
    throw std::invalid_argument(fmt::format("the T factor must be finite and > 0, got {}", T_factor));
  std::vector<ConstantsRow> rows;
  for (const double L : kTableLengths) {
    const Pendulum p{L};
    const double T = T_factor * p.period();
    // The conditioning of the boundary-value problem depends on L and T only, not on V.
    if (!solve_optimal_exact(p, task, 1.0, T).well_conditioned())
      throw std::invalid_argument(fmt::format(
          "the T factor {} gives T = {:.6g} s for L = {} m: the boundary-value problem is ill-conditioned "
          "(condition number above {:.0e})",
          T_factor, T, L, kMaxBoundaryConditionNumber));
    for (const double V : kTableSpeeds) rows.push_back({L, V, T, integration_constants(p, task, V, T)});
  }
  return rows;
}

std::vector<MethodPlan> plan_each_method(const ManoeuvreRequest& request, bool with_table2_time,
                                         bool with_time_optimal) {
  ManoeuvreRequest r = request;
  const bool default_time = !r.T;
  if (default_time) r.T = kTable1TimeFactor * r.pendulum.period();
  std::vector<MethodPlan> plans;
  auto plan = [&](Method method) {
    r.method = method;
    r.model = method == Method::kOptimal ? request.model : std::nullopt;
    MethodPlan p{r, std::nullopt, ""};
    try {
      p.manoeuvre = plan_manoeuvre(r);
      require_planned(*p.manoeuvre);
    } catch (const std::invalid_argument& e) {
      p.problem = e.what();
    }
    plans.push_back(std::move(p));
  };
  for (const Method method : kAllMethods) plan(method);
  if (default_time && with_table2_time) {
    r.T = kTable2TimeFactor * r.pendulum.period();
    plan(Method::kOptimal);
  }
  if (with_time_optimal && request.u_max) plan(Method::kTimeOptimal);
  return plans;
}

std::vector<Manoeuvre> plan_every_method(const ManoeuvreRequest& request, bool with_table2_time,
                                         bool with_time_optimal) {
  std::vector<Manoeuvre> plans;
  for (MethodPlan& p : plan_each_method(request, with_table2_time, with_time_optimal)) {
    if (!p.usable()) throw std::invalid_argument(p.problem);
    plans.push_back(std::move(*p.manoeuvre));
  }
  return plans;
}

OptimalCrossCheck cross_check_optimal(const Manoeuvre& m) {
  if (m.request.method != Method::kOptimal)
    throw std::invalid_argument(std::string("the cross-checks are for the optimal method, got ") +
                                enum_name(m.request.method));
  const Pendulum& p = m.request.pendulum;
  OptimalCrossCheck check;
  check.condition_number = m.optimal.condition_number;
  check.constants = integration_constants(p, m.request.task, m.request.V, m.T);
  const ClosedFormCoefficients cf = closed_form_coefficients(p);
  for (int i = 0; i <= kSummaryPointsPerPeriod; ++i) {
    const double t = m.T * i / kSummaryPointsPerPeriod;
    const CostateVector X = optimal_state_at(m.optimal, t);
    Eigen::Vector4d exact;
    exact << X.head<3>(), control_row(p) * X;
    check.closed_form_max_deviation =
        std::max(check.closed_form_max_deviation,
                 (closed_form_basis(p, cf, t) * check.constants - exact).cwiseAbs().maxCoeff());
  }
  check.shooting = solve_optimal_shooting(p, m.request.task, m.request.V, m.T);
  check.costate_max_deviation = (check.shooting.solution.initial - m.optimal.initial).cwiseAbs().maxCoeff();
  check.shooting_cost = optimal_cost(check.shooting.solution);
  return check;
}

}  // namespace liftdyn::crane

namespace liftdyn {

namespace {
/// C_{i+1} of a row.
template <int i>
FieldValue constant(const crane::ConstantsRow& r) {
  return field_number(r.C[i]);
}
}  // namespace

template <>
const FieldTable<crane::ConstantsRow>& field_table<crane::ConstantsRow>() {
  using R = const crane::ConstantsRow&;
  static const FieldTable<crane::ConstantsRow> table = {
      {"L", "m", [](R r) { return field_number(r.L); }},
      {"V", "m/s", [](R r) { return field_number(r.V); }},
      {"C1", "SI", &constant<0>},
      {"C2", "SI", &constant<1>},
      {"C3", "SI", &constant<2>},
      {"C4", "SI", &constant<3>},
      {"C5", "SI", &constant<4>},
      {"C6", "SI", &constant<5>},
  };
  return table;
}

}  // namespace liftdyn
