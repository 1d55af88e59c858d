/// liftdyn.crane beyond one constant-length plan: the plant of the nonlinear pendulum and of a hoisted
/// rope (crane/sway_model.hpp), the time-optimal manoeuvre, the robustness grid and every method side by
/// side, the library calls of the program's `pendulum time-optimal | robustness | compare`. The Python
/// package (liftdyn/crane.py) wraps the dicts returned here in result objects.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "bindings.hpp"
#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/studies.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/io/length_profile_file.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/work_limits.hpp"

namespace liftdyn::python {

using namespace liftdyn::crane;

std::optional<SwayModel> sway_model(const SwayModelKeywords& k, double L) {
  if (!k.any()) return std::nullopt;
  SwayModel model = SwayModel::linear(Pendulum{L});
  model.nonlinear = k.nonlinear;
  if (k.hoist_speed && k.length_profile)
    throw py::value_error("hoist_speed and length_profile exclude each other");
  if (k.hoist_speed) {
    if (!std::isfinite(*k.hoist_speed) || std::abs(*k.hoist_speed) > 100.0)
      throw py::value_error("hoist_speed must be a finite speed of at most 100 m/s, got " +
                            float_repr(*k.hoist_speed));
    model.length = LengthProfile::constant_speed(L, *k.hoist_speed);
  } else if (k.length_profile) {
    if (k.length_profile->empty()) throw py::value_error("length_profile: the file name is empty");
    model.length = read_length_profile(*k.length_profile);
  }
  return model;
}

void check_rope(const SwayModelKeywords& k, const std::optional<SwayModel>& model, double T) {
  if (!model) return;
  if (!model->length.covers(T))
    throw py::value_error("length_profile " + *k.length_profile +
                          " covers t = " + float_repr(model->length.first_time()) + " .. " +
                          float_repr(model->length.last_time()) + " s, not the whole manoeuvre t = 0 .. " +
                          float_repr(T) + " s (a profile is not extrapolated)");
  const double L_min = model->length.min_length(T);
  if (L_min > 0.0) return;
  if (k.hoist_speed)
    throw py::value_error("hoist_speed " + float_repr(*k.hoist_speed) + " m/s shortens the rope to " +
                          float_repr(L_min) + " m within T = " + float_repr(T) + " s");
  throw py::value_error("length_profile " + *k.length_profile + ": the rope length reaches " +
                        float_repr(L_min) + " m within T = " + float_repr(T) + " s");
}

namespace {

ManoeuvreRequest study_request(const std::string& task, double L, double V, std::optional<double> T,
                               std::optional<double> u_max, const std::optional<SwayModel>& model, double g) {
  ManoeuvreRequest r;
  r.task = parse_enum<crane::Task>(task);
  r.method = Method::kOptimal;
  r.pendulum = Pendulum{L, g};
  r.V = V;
  r.T = T;
  r.u_max = u_max;
  r.model = model;
  return r;
}

py::dict summary_dict(const ManoeuvreSummary& s) {
  py::dict d;
  d["T"] = s.T;
  d["cost"] = s.cost;
  d["psi_max"] = s.psi_max;
  d["u_peak"] = s.u_peak;
  d["residual_psi"] = s.residual_psi;
  d["residual_psi_dot"] = s.residual_psi_dot;
  d["F_max"] = s.F_max;
  return d;
}

/// summarize() with the program's check that nothing overflowed (extreme L or V).
ManoeuvreSummary checked_summary(const Manoeuvre& m, const TrolleyData& trolley) {
  const ManoeuvreSummary s = summarize(m, trolley);
  if (!s.finite())
    throw py::value_error("L " + float_repr(m.request.pendulum.L) + " m with V " + float_repr(m.request.V) +
                          " m/s is out of range: the manoeuvre's cost or peaks overflow");
  return s;
}

py::array_t<double> array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

/// The columns of a plan's stages: duration [s], u [m/s^2].
py::dict stages_dict(const PiecewiseControl& stages) {
  std::vector<double> duration, u;
  for (const ControlStage& s : stages) {
    duration.push_back(s.duration);
    u.push_back(s.u);
  }
  py::dict d;
  d["duration"] = array(duration);
  d["u"] = array(u);
  return d;
}

bool is_numerical_failure(const MethodPlan& p) {
  return p.manoeuvre && (p.manoeuvre->status == PlanStatus::kIllConditioned ||
                         p.manoeuvre->status == PlanStatus::kNotConverged);
}

}  // namespace

void bind_crane_studies(py::module_& m) {
  m.def(
      "_time_optimal",
      [](double L, double V, double u_max, const std::string& task, const TrolleyData& trolley, double g) {
        trolley.validate();
        ManoeuvreRequest request = study_request(task, L, V, std::nullopt, u_max, std::nullopt, g);
        request.method = Method::kTimeOptimal;
        const Method fixed_methods[] = {Method::kAdaptive, Method::kDigital, Method::kZv, Method::kZvd,
                                        Method::kEi};
        Manoeuvre plan;
        ManoeuvreSummary s;
        TimeOptimal fastest;
        double dual = 0.0;
        std::vector<std::optional<double>> fixed_T;
        {
          py::gil_scoped_release release;
          plan = plan_manoeuvre(request);
          require_planned(plan);
          s = checked_summary(plan, trolley);
          fastest = time_optimal(request.pendulum, request.task, V, u_max);
          dual = shortest_feasible_time(request.pendulum, V, u_max);
          for (const Method method : fixed_methods) {
            ManoeuvreRequest r = request;
            r.method = method;
            try {
              fixed_T.push_back(plan_manoeuvre(r).T);
            } catch (const std::invalid_argument&) {
              fixed_T.push_back(std::nullopt);  // the method cannot meet the bound
            }
          }
        }
        py::dict d;
        d["task"] = task;
        d["L"] = L;
        d["V"] = V;
        d["u_max"] = u_max;
        d["m1"] = trolley.m1;
        d["m2"] = trolley.m2;
        d["T_min"] = fastest.T_min;
        d["T_min_dual"] = dual;
        d["pulses"] = fastest.pulses;
        d["pulse_width"] = fastest.pulse_width;
        d["switching"] = array(fastest.switching);
        for (const auto& item : summary_dict(s)) d[item.first] = item.second;
        d["stages"] = stages_dict(plan.stages);
        py::dict fixed;
        for (std::size_t k = 0; k < fixed_T.size(); ++k) fixed[enum_name(fixed_methods[k])] = fixed_T[k];
        d["T_fixed_methods"] = fixed;
        d["manoeuvre"] = plan;
        return d;
      },
      py::arg("L"), py::arg("V"), py::arg("u_max"), py::arg("task"), py::arg("trolley"), py::arg("g"));
  m.def(
      "_robustness",
      [](double L, double V, const std::string& task, std::optional<double> T, std::optional<double> u_max,
         double error_max, int steps, const SwayModelKeywords& keywords, double g) {
        if (!(std::isfinite(error_max) && error_max > 0.0 && error_max < 1.0))
          throw py::value_error("error_max must be in (0, 1), got " + float_repr(error_max));
        numerics::require_grid_points("steps", steps);
        const std::optional<SwayModel> model = sway_model(keywords, L);
        if (T) check_rope(keywords, model, *T);
        std::vector<Manoeuvre> plans;
        {
          py::gil_scoped_release release;
          plans = plan_every_method(study_request(task, L, V, T, u_max, model, g), false);
        }
        for (const Manoeuvre& plan : plans) check_rope(keywords, model, plan.T);
        std::vector<double> error, L_true;
        for (int i = 0; i < steps; ++i) {
          error.push_back(numerics::grid_point(-error_max, error_max, static_cast<std::size_t>(i),
                                               static_cast<std::size_t>(steps)));
          L_true.push_back(L * (1.0 + error.back()));
        }
        py::dict table;
        table["length_error"] = array(error);
        table["L_true"] = array(L_true);
        for (const Manoeuvre& plan : plans) {
          std::vector<double> residual;
          for (const double e : error) residual.push_back(residual_sway(plan, e));
          table[enum_name(plan.request.method)] = array(residual);
        }
        py::dict d;
        d["task"] = task;
        d["L"] = L;
        d["V"] = V;
        d["T_optimal"] = plans[static_cast<std::size_t>(Method::kOptimal)].T;
        d["rows"] = table;
        return d;
      },
      py::arg("L"), py::arg("V"), py::arg("task"), py::arg("T"), py::arg("u_max"), py::arg("error_max"),
      py::arg("steps"), py::arg("keywords"), py::arg("g"));
  m.def(
      "_compare",
      [](double L, double V, const std::string& task, std::optional<double> T, std::optional<double> u_max,
         const TrolleyData& trolley, const SwayModelKeywords& keywords, double g) {
        // What every row shares is checked first: a bad T or u_max is an error, not a refused row.
        for (const auto& [name, value] : {std::pair{"T", T}, std::pair{"u_max", u_max}}) {
          if (value && !(std::isfinite(*value) && *value > 0.0))
            throw py::value_error(std::string(name) + " must be finite and > 0, got " + float_repr(*value));
        }
        trolley.validate();
        const std::optional<SwayModel> model = sway_model(keywords, L);
        if (T) check_rope(keywords, model, *T);
        std::vector<MethodPlan> plans;
        {
          py::gil_scoped_release release;
          plans = plan_each_method(study_request(task, L, V, T, u_max, model, g), true, true);
        }
        for (MethodPlan& p : plans) {
          if (!p.usable()) continue;
          try {
            check_rope(keywords, model, p.manoeuvre->T);
          } catch (const py::value_error& e) {
            p.problem = e.what();
          }
        }
        const double none = std::numeric_limits<double>::quiet_NaN();
        const char* numbers[] = {"T",     "u_peak",           "psi_max",         "cost",
                                 "F_max", "residual_minus10", "residual_plus10", "residual_model"};
        std::map<std::string, std::vector<double>> columns;
        py::list methods, statuses, messages;
        for (const MethodPlan& p : plans) {
          methods.append(enum_name(p.request.method));
          std::vector<double> row(std::size(numbers), none);
          if (p.usable()) {
            const Manoeuvre& plan = *p.manoeuvre;
            const ManoeuvreSummary s = checked_summary(plan, trolley);
            row = {s.T,
                   s.u_peak,
                   s.psi_max,
                   s.cost,
                   s.F_max,
                   residual_sway(plan, -0.1),
                   residual_sway(plan, 0.1),
                   model ? model_response(plan, *model).residual : none};
            statuses.append("ok");
          } else {
            // The optimal rows keep their T (the two paper times tell them apart).
            if (p.request.method == Method::kOptimal && p.request.T) row[0] = *p.request.T;
            const bool refused = !p.manoeuvre || p.manoeuvre->status == PlanStatus::kPlanned;
            statuses.append(refused ? std::string("refused") : std::string(enum_name(p.manoeuvre->status)));
          }
          messages.append(p.problem);
          for (std::size_t k = 0; k < std::size(numbers); ++k) columns[numbers[k]].push_back(row[k]);
        }
        py::dict table;
        table["method"] = methods;
        for (const char* name : numbers) {
          if (std::string(name) == "residual_model" && !model) continue;
          table[name] = array(columns[name]);
        }
        table["status"] = statuses;
        table["message"] = messages;
        const bool any_usable =
            std::any_of(plans.begin(), plans.end(), [](const MethodPlan& p) { return p.usable(); });
        if (!any_usable) throw py::value_error(plans.front().problem);
        py::dict d;
        d["task"] = task;
        d["L"] = L;
        d["V"] = V;
        d["methods"] = table;
        const auto failed = std::find_if(plans.begin(), plans.end(), is_numerical_failure);
        d["numerical_failure"] = failed == plans.end()
                                     ? py::object(py::none())
                                     : py::object(py::str(std::string(enum_name(failed->request.method)) +
                                                          ": " + failed->problem));
        return d;
      },
      py::arg("L"), py::arg("V"), py::arg("task"), py::arg("T"), py::arg("u_max"), py::arg("trolley"),
      py::arg("keywords"), py::arg("g"));
  m.def(
      "cross_check_optimal",
      [](const Manoeuvre& plan) {
        OptimalCrossCheck c;
        {
          py::gil_scoped_release release;
          c = cross_check_optimal(plan);
        }
        py::dict d;
        d["condition_number"] = c.condition_number;
        d["constants"] = std::vector<double>(c.constants.data(), c.constants.data() + 6);
        d["closed_form_max_deviation"] = c.closed_form_max_deviation;
        d["shooting_status"] = enum_name(c.shooting.report.status);
        d["shooting_iterations"] = c.shooting.report.iterations;
        d["shooting_residual_norm"] = c.shooting.report.residual_norm;
        d["costate_max_deviation"] = c.costate_max_deviation;
        d["shooting_cost"] = c.shooting_cost;
        return d;
      },
      py::arg("manoeuvre"),
      "An 'optimal' plan checked two independent ways, as the `optimal` group of `liftdyn pendulum brake "
      "--method optimal --format json`: the condition number, C1..C6 of Eqs. (25)-(28), the largest "
      "deviation "
      "of the closed form from the exact solution, and the shooting solution of the same problem.");
}

}  // namespace liftdyn::python
