#include "liftdyn/crane/comparison.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/work_limits.hpp"

namespace liftdyn::crane {

void RobustnessOptions::validate() const {
  if (!(std::isfinite(error_max) && error_max > 0.0 && error_max < 1.0))
    throw std::invalid_argument(
        fmt::format("{} must be in (0, 1), got {}", option_name("error_max", spelling), error_max));
  numerics::require_grid_points(option_name("steps", spelling).c_str(), steps);
}

RobustnessTable robustness_table(const std::vector<Manoeuvre>& plans, const RobustnessOptions& options) {
  options.validate();
  if (plans.empty()) throw std::invalid_argument("robustness_table: no plans");
  const double L = plans.front().request.pendulum.L;
  RobustnessTable table;
  table.residual.resize(plans.size());
  const auto n = static_cast<std::size_t>(options.steps);
  for (std::size_t k = 0; k < n; ++k) {
    const double e = numerics::grid_point(-options.error_max, options.error_max, k, n);
    table.length_error.push_back(e);
    table.L_true.push_back(L * (1.0 + e));
    for (std::size_t i = 0; i < plans.size(); ++i) table.residual[i].push_back(residual_sway(plans[i], e));
  }
  return table;
}

void require_shared_bounds(const ManoeuvreRequest& request, OptionSpelling spelling) {
  for (const auto& [name, value] : {std::pair{"T", request.T}, std::pair{"u_max", request.u_max}}) {
    if (value && !(std::isfinite(*value) && *value > 0.0))
      throw std::invalid_argument(
          fmt::format("{} must be finite and > 0, got {}", option_name(name, spelling), *value));
  }
}

std::vector<MethodComparison> compare_methods(const std::vector<MethodPlan>& plans,
                                              const TrolleyData& trolley,
                                              const std::optional<SwayModel>& model,
                                              const std::function<void(double)>& check_rope,
                                              OptionSpelling spelling) {
  std::vector<MethodComparison> rows;
  for (const MethodPlan& p : plans) {
    MethodComparison row;
    row.method = p.request.method;
    row.message = p.problem;
    if (p.usable()) {
      try {
        check_rope(p.manoeuvre->T);
      } catch (const std::invalid_argument& e) {
        row.message = e.what();
      }
    }
    if (row.message.empty()) {
      const Manoeuvre& m = *p.manoeuvre;
      row.summary = checked_summary(m, trolley, spelling);
      row.T = row.summary->T;
      row.residual_minus10 = residual_sway(m, -kCompareLengthError);
      row.residual_plus10 = residual_sway(m, kCompareLengthError);
      if (model) row.residual_model = model_response(m, *model).residual;
      row.status = "ok";
    } else {
      // The optimal rows keep their T (the two paper times tell them apart); the others choose theirs.
      if (p.request.method == Method::kOptimal) row.T = p.request.T;
      const bool refused = !p.manoeuvre || p.manoeuvre->status == PlanStatus::kPlanned;  // or the rope
      row.status = refused ? "refused" : enum_name(p.manoeuvre->status);
      row.numerical_failure = p.manoeuvre && (p.manoeuvre->status == PlanStatus::kIllConditioned ||
                                              p.manoeuvre->status == PlanStatus::kNotConverged);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::pair<Method, std::optional<double>>> fixed_method_durations(
    const ManoeuvreRequest& request) {
  std::vector<std::pair<Method, std::optional<double>>> durations;
  for (const Method method : kFixedTimeMethods) {
    ManoeuvreRequest r = request;
    r.method = method;
    try {
      durations.emplace_back(method, plan_manoeuvre(r).T);
    } catch (const std::invalid_argument&) {
      durations.emplace_back(method, std::nullopt);  // the method cannot meet the bound
    }
  }
  return durations;
}

}  // namespace liftdyn::crane
