/// liftdyn.crane beyond one constant-length plan: the plant of the nonlinear pendulum and of a hoisted
/// rope (crane/sway_model.hpp), the time-optimal manoeuvre, the robustness grid and every method side by
/// side, the library calls of the program's `pendulum time-optimal | robustness | compare`. The Python
/// package (liftdyn/crane.py) wraps the dicts returned here in result objects.

#include <algorithm>
#include <iterator>
#include <limits>

#include "bindings.hpp"
#include "liftdyn/crane/comparison.hpp"
#include "liftdyn/crane/studies.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/io/sway_model_options.hpp"

namespace liftdyn::python {

using namespace liftdyn::crane;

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

py::array_t<double> array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

}  // namespace

void bind_crane_studies(py::module_& m) {
  py::class_<RobustnessOptions>(
      m, "_RobustnessOptions",
      "The rope-length errors of robustness(): error_max [-] in (0, 1) and steps >= 2 "
      "(the defaults of `liftdyn pendulum robustness`).")
      .def(py::init<>())
      .def_readwrite("error_max", &RobustnessOptions::error_max)
      .def_readwrite("steps", &RobustnessOptions::steps)
      .def("validate", &RobustnessOptions::validate);
  m.def(
      "_time_optimal",
      [](double L, double V, double u_max, const std::string& task, const TrolleyData& trolley, double g) {
        trolley.validate();
        ManoeuvreRequest request = study_request(task, L, V, std::nullopt, u_max, std::nullopt, g);
        request.method = Method::kTimeOptimal;
        Manoeuvre plan;
        ManoeuvreSummary s;
        TimeOptimal fastest;
        double dual = 0.0;
        std::vector<std::pair<Method, std::optional<double>>> fixed_T;
        {
          py::gil_scoped_release release;
          plan = plan_manoeuvre(request);
          require_planned(plan);
          s = checked_summary(plan, trolley, OptionSpelling::kKeyword);
          fastest = time_optimal(request.pendulum, request.task, V, u_max);
          dual = shortest_feasible_time(request.pendulum, V, u_max);
          fixed_T = fixed_method_durations(request);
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
        for (const auto& item : field_dict(s)) d[item.first] = item.second;
        d["stages"] = field_columns(plan.stages);
        py::dict fixed;
        for (const auto& [method, T] : fixed_T) fixed[enum_name(method)] = T;
        d["T_fixed_methods"] = fixed;
        d["manoeuvre"] = plan;
        return d;
      },
      py::arg("L"), py::arg("V"), py::arg("u_max"), py::arg("task"), py::arg("trolley"), py::arg("g"));
  m.def(
      "_robustness",
      [](double L, double V, const std::string& task, std::optional<double> T, std::optional<double> u_max,
         const RobustnessOptions& options, const SwayModelOptions& keywords, double g) {
        options.validate();
        const std::optional<SwayModel> model = keywords.model(L);
        if (T) keywords.check_rope(model, *T);
        std::vector<Manoeuvre> plans;
        RobustnessTable t;
        {
          py::gil_scoped_release release;
          plans = plan_every_method(study_request(task, L, V, T, u_max, model, g), false);
          for (const Manoeuvre& plan : plans) keywords.check_rope(model, plan.T);
          t = robustness_table(plans, options);
        }
        py::dict table;
        table["length_error"] = array(t.length_error);
        table["L_true"] = array(t.L_true);
        for (std::size_t i = 0; i < plans.size(); ++i)
          table[enum_name(plans[i].request.method)] = array(t.residual[i]);
        py::dict d;
        d["task"] = task;
        d["L"] = L;
        d["V"] = V;
        d["T_optimal"] = plans[static_cast<std::size_t>(Method::kOptimal)].T;
        d["rows"] = table;
        return d;
      },
      py::arg("L"), py::arg("V"), py::arg("task"), py::arg("T"), py::arg("u_max"), py::arg("options"),
      py::arg("keywords"), py::arg("g"));
  m.def(
      "_compare",
      [](double L, double V, const std::string& task, std::optional<double> T, std::optional<double> u_max,
         const TrolleyData& trolley, const SwayModelOptions& keywords, double g) {
        ManoeuvreRequest request = study_request(task, L, V, T, u_max, std::nullopt, g);
        require_shared_bounds(request, OptionSpelling::kKeyword);
        trolley.validate();
        const std::optional<SwayModel> model = keywords.model(L);
        if (T) keywords.check_rope(model, *T);
        request.model = model;
        std::vector<MethodComparison> rows;
        {
          py::gil_scoped_release release;
          rows = compare_methods(
              plan_each_method(request, true, true), trolley, model,
              [&](double t) { keywords.check_rope(model, t); }, OptionSpelling::kKeyword);
        }
        if (std::none_of(rows.begin(), rows.end(), [](const MethodComparison& r) { return r.ok(); }))
          throw py::value_error(rows.front().message);
        const char* numbers[] = {"T",     "u_peak",           "psi_max",         "cost",
                                 "F_max", "residual_minus10", "residual_plus10", "residual_model"};
        const double none = std::numeric_limits<double>::quiet_NaN();
        std::vector<std::vector<double>> columns(std::size(numbers));
        py::list methods, statuses, messages;
        py::object numerical_failure = py::none();
        for (const MethodComparison& r : rows) {
          methods.append(enum_name(r.method));
          const std::optional<ManoeuvreSummary>& s = r.summary;
          const std::optional<double> values[] = {r.T,
                                                  s ? std::optional(s->u_peak) : std::nullopt,
                                                  s ? std::optional(s->psi_max) : std::nullopt,
                                                  s ? std::optional(s->cost) : std::nullopt,
                                                  s ? std::optional(s->F_max) : std::nullopt,
                                                  r.residual_minus10,
                                                  r.residual_plus10,
                                                  r.residual_model};
          for (std::size_t k = 0; k < std::size(numbers); ++k) columns[k].push_back(values[k].value_or(none));
          statuses.append(r.status);
          messages.append(r.message);
          if (r.numerical_failure && numerical_failure.is_none())
            numerical_failure = py::str(std::string(enum_name(r.method)) + ": " + r.message);
        }
        py::dict table;
        table["method"] = methods;
        for (std::size_t k = 0; k < std::size(numbers); ++k) {
          if (std::string(numbers[k]) == "residual_model" && !model) continue;
          table[numbers[k]] = array(columns[k]);
        }
        table["status"] = statuses;
        table["message"] = messages;
        py::dict d;
        d["task"] = task;
        d["L"] = L;
        d["V"] = V;
        d["methods"] = table;
        d["numerical_failure"] = numerical_failure;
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
