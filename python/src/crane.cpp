/// liftdyn.crane: the crane trolley with a constant-length pendulum (paper 2): manoeuvres of every
/// anti-sway method with their trajectories, the optimal solution and its constants (Tables 1-2),
/// the input shapers and the robustness to a rope-length error.

#include "bindings.hpp"
#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/io/sway_model_options.hpp"

namespace liftdyn::python {
namespace {

using namespace liftdyn::crane;

Pendulum pendulum(double L, double g) {
  Pendulum p{L, g};
  p.validate();
  return p;
}

py::dict trajectory(const std::vector<MotionPoint>& points) {
  const auto n = static_cast<py::ssize_t>(points.size());
  const std::pair<const char*, double MotionPoint::*> columns[] = {
      {"t", &MotionPoint::t}, {"psi", &MotionPoint::psi}, {"psi_dot", &MotionPoint::psi_dot},
      {"v", &MotionPoint::v}, {"u", &MotionPoint::u},     {"F_d", &MotionPoint::F_d}};
  py::dict d;
  for (const auto& [name, member] : columns) {
    py::array_t<double> a(n);
    auto o = a.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < n; ++k) o(k) = points[static_cast<std::size_t>(k)].*member;
    d[name] = a;
  }
  return d;
}

/// The attribute of a Manoeuvre made by plan() that keeps its SwayModelOptions (model_response()).
constexpr const char* kPlantAttribute = "_sway_model_options";

}  // namespace

void bind_crane(py::module_& m) {
  m.attr("STANDARD_GRAVITY") = kStandardGravity;
  m.attr("EI_VIBRATION_TOLERANCE") = kEiVibrationTolerance;
  m.attr("MAX_BOUNDARY_CONDITION_NUMBER") = kMaxBoundaryConditionNumber;
  py::list methods;
  for (const Method method : kAllMethods) methods.append(enum_name(method));
  m.attr("METHODS") = py::tuple(methods);

  py::class_<Pendulum>(m, "Pendulum",
                       "Mathematical pendulum of constant length L [m], gravity g [m/s^2], Eq. (3).")
      .def(py::init(&pendulum), py::arg("L"), py::arg("g") = kStandardGravity)
      .def_readonly("L", &Pendulum::L)
      .def_readonly("g", &Pendulum::g)
      .def("omega", &Pendulum::omega, "k = sqrt(g/L) [rad/s], Eq. (16).")
      .def("period", &Pendulum::period, "T_n = 2 pi sqrt(L/g) [s], Eq. (19).");

  py::class_<TrolleyData> trolley(m, "TrolleyData",
                                  "Trolley and load data of paper 2, Sec. 3 (defaults published).");
  trolley.def(py::init([](const py::kwargs& fields) {
    TrolleyData t;
    py::object obj = py::cast(&t, py::return_value_policy::reference);
    for (const auto& item : fields) {
      const std::string key = py::str(item.first);
      if (!py::hasattr(obj, key.c_str())) throw py::type_error("TrolleyData: unknown field '" + key + "'");
      obj.attr(key.c_str()) = item.second;
    }
    t.validate();
    return t;
  }));
  trolley.def_readwrite("m1", &TrolleyData::m1, "Cargo and grab [kg].")
      .def_readwrite("m2", &TrolleyData::m2, "Trolley [kg].")
      .def_readwrite("m_w", &TrolleyData::m_w, "One wheel [kg].")
      .def_readwrite("r_w", &TrolleyData::r_w, "Wheel radius [m].")
      .def_readwrite("d", &TrolleyData::d, "Axle diameter [m].")
      .def_readwrite("mu", &TrolleyData::mu, "Bearing friction [-].")
      .def_readwrite("f", &TrolleyData::f, "Rolling friction [m].")
      .def_readwrite("beta", &TrolleyData::beta, "Flange friction factor [-].")
      .def("validate", &TrolleyData::validate);
  m.def("motion_resistance", &motion_resistance, py::arg("trolley") = TrolleyData{},
        py::arg("g") = kStandardGravity, "F_w = g (m1 + m2)(2 f + mu d) beta / D_w [N], Eq. (1).");

  py::class_<ControlStage>(m, "ControlStage", "A stage of constant trolley acceleration.")
      .def_readonly("duration", &ControlStage::duration, "[s]")
      .def_readonly("u", &ControlStage::u, "[m/s^2]")
      .def("__repr__", [](const ControlStage& s) {
        return "ControlStage(duration=" + float_repr(s.duration) + ", u=" + float_repr(s.u) + ")";
      });
  py::class_<ShaperImpulse>(m, "ShaperImpulse", "Amplitude A_i [-] at time t_i [s].")
      .def_readonly("amplitude", &ShaperImpulse::amplitude)
      .def_readonly("time", &ShaperImpulse::time);
  m.def(
      "shaper_impulses",
      [](const std::string& shaper, double L, double g) {
        return shaper_impulses(parse_enum<Shaper>(shaper), pendulum(L, g));
      },
      py::arg("shaper"), py::arg("L"), py::arg("g") = kStandardGravity,
      "Impulses of the ZV, ZVD or EI shaper (Singer & Seering 1990) for the pendulum's period.");
  m.def(
      "shaped_command",
      [](const std::string& shaper, double L, double dv, std::optional<double> u_max, double g) {
        return shaped_command(parse_enum<Shaper>(shaper), pendulum(L, g), dv, u_max);
      },
      py::arg("shaper"), py::arg("L"), py::arg("dv"), py::arg("u_max") = py::none(),
      py::arg("g") = kStandardGravity, "Input-shaped ramp changing the velocity by dv [m/s] (stages).");
  m.def(
      "adaptive_damping",
      [](double L, double dv, std::optional<double> u_max, double g) {
        return adaptive_damping(pendulum(L, g), dv, u_max);
      },
      py::arg("L"), py::arg("dv"), py::arg("u_max") = py::none(), py::arg("g") = kStandardGravity,
      "Adaptive damping, Eqs. (17)-(19): constant acceleration over n natural periods.");
  m.def(
      "digital_damping",
      [](double L, double dv, std::optional<double> u_max, double g) {
        return digital_damping(pendulum(L, g), dv, u_max);
      },
      py::arg("L"), py::arg("dv"), py::arg("u_max") = py::none(), py::arg("g") = kStandardGravity,
      "Digital damping, Eqs. (20)-(24): three stages.");

  py::class_<OptimalSolution>(m, "OptimalSolution", "Exact solution of the BVP (13): X(t) = exp(A t) X0.")
      .def_readonly("T", &OptimalSolution::T, "[s]")
      .def_readonly("initial", &OptimalSolution::initial, "X0 = [psi, psi', v, lambda1, lambda2, lambda3].")
      .def_readonly("condition_number", &OptimalSolution::condition_number)
      .def_property_readonly("well_conditioned", &OptimalSolution::well_conditioned)
      .def_property_readonly("conditioning",
                             [](const OptimalSolution& s) { return enum_name(s.conditioning); })
      .def_readonly("message", &OptimalSolution::message)
      .def("state_at", &optimal_state_at, py::arg("t"), "X(t) [6] for 0 <= t <= T.")
      .def("cost", &optimal_cost, "Exact cost of Eq. (8).");
  m.def(
      "integration_constants",
      [](double L, const std::string& task, double V, double T, double g) {
        return integration_constants(pendulum(L, g), parse_enum<crane::Task>(task), V, T);
      },
      py::arg("L"), py::arg("task"), py::arg("V"), py::arg("T"), py::arg("g") = kStandardGravity,
      "C1..C6 of Eqs. (25)-(28) (paper 2, Tables 1-2) for task 'brake' or 'accelerate', V [m/s], T [s].");
  m.def(
      "solve_optimal",
      [](double L, const std::string& task, double V, double T, double g) {
        return solve_optimal_exact(pendulum(L, g), parse_enum<crane::Task>(task), V, T);
      },
      py::arg("L"), py::arg("task"), py::arg("V"), py::arg("T"), py::arg("g") = kStandardGravity,
      "The optimal manoeuvre by one 3x3 solve of the BVP (13) with (6) or (7).");

  py::class_<Manoeuvre>(m, "Manoeuvre", "A planned braking or acceleration manoeuvre of the trolley.",
                        py::dynamic_attr())
      .def_readonly("T", &Manoeuvre::T, "Duration [s].")
      .def_property_readonly("task", [](const Manoeuvre& x) { return enum_name(x.request.task); })
      .def_property_readonly("method", [](const Manoeuvre& x) { return enum_name(x.request.method); })
      .def_property_readonly("L", [](const Manoeuvre& x) { return x.request.pendulum.L; })
      .def_property_readonly("V", [](const Manoeuvre& x) { return x.request.V; })
      .def_readonly("start", &Manoeuvre::start, "[psi, psi', v] at t = 0.")
      .def_readonly("stages", &Manoeuvre::stages, "The command (every method except 'optimal').")
      .def_readonly("optimal", &Manoeuvre::optimal, "'optimal' only: the solution of the BVP (13).")
      .def(
          "sample",
          [](const Manoeuvre& x, double dt, const TrolleyData& t) {
            std::vector<MotionPoint> points;
            {
              py::gil_scoped_release release;
              points =
                  x.request.model ? sample_response(x, *x.request.model, t, dt) : sample_manoeuvre(x, t, dt);
            }
            return trajectory(points);
          },
          py::arg("dt") = kDefaultSampleStep, py::arg("trolley") = TrolleyData{},
          "Trajectory at t = 0, dt, ... and T: dict of arrays t [s], psi [rad], psi_dot [rad/s], v [m/s], u "
          "[m/s^2], F_d [N] (the CLI's csv columns); of the plan's model when planned with nonlinear, "
          "hoist_speed or length_profile.")
      .def_property_readonly(
          "status", [](const Manoeuvre& x) { return enum_name(x.status); }, "'planned' (a plan is usable).")
      .def(
          "model_response",
          [](const py::object& self) -> py::object {
            const Manoeuvre& x = self.cast<const Manoeuvre&>();
            if (!x.request.model) return py::none();
            ModelResponse r;
            {
              py::gil_scoped_release release;
              r = model_response(x, *x.request.model);
            }
            // The `sway_model` group of the program: the options, L at T, then the response's fields.
            SwayModelOptions options;  // a plan of plan() keeps the options it was given
            options.nonlinear = x.request.model->nonlinear;
            if (py::hasattr(self, kPlantAttribute))
              options = self.attr(kPlantAttribute).cast<SwayModelOptions>();
            py::dict d;
            d["nonlinear"] = options.nonlinear;
            d["hoist_speed"] = options.hoist_speed;
            d["length_profile"] = options.length_profile;
            d["L_end"] = x.request.model->length.length(x.T);
            for (const auto& item : field_dict(r)) d[item.first] = item.second;
            return d;
          },
          "The plan's model driven by its u(t), as the `sway_model` group of `liftdyn pendulum brake ... "
          "--nonlinear | --hoist-speed S | --length-profile FILE`: nonlinear, hoist_speed [m/s], "
          "length_profile, L_end [m], status, residual [rad], psi_max [rad], terminal_psi [rad], "
          "terminal_psi_dot [rad/s], terminal_v [m/s]; None for paper 2's model.")
      .def("summary", &summarize, py::arg("trolley") = TrolleyData{}, "T, cost (Eq. 8), peaks, residuals.")
      .def(
          "residual_sway", [](const Manoeuvre& x, double e) { return residual_sway(x, e); },
          py::arg("length_error"), "Residual sway amplitude [rad] with the actual rope L (1 + length_error).")
      .def(
          "terminal_state",
          [](const Manoeuvre& x, double L) { return terminal_state(x, pendulum(L, x.request.pendulum.g)); },
          py::arg("L_actual"), "[psi, psi', v] at T for a pendulum of length L_actual [m].");
  py::class_<ManoeuvreSummary>(m, "ManoeuvreSummary", "Summary of a manoeuvre (the CLI's json keys).")
      .def_readonly("T", &ManoeuvreSummary::T, "[s]")
      .def_readonly("cost", &ManoeuvreSummary::cost, "Eq. (8) [-].")
      .def_readonly("psi_max", &ManoeuvreSummary::psi_max, "[rad]")
      .def_readonly("u_peak", &ManoeuvreSummary::u_peak, "[m/s^2]")
      .def_readonly("F_max", &ManoeuvreSummary::F_max, "[N]")
      .def_readonly("residual_psi", &ManoeuvreSummary::residual_psi, "[rad]")
      .def_readonly("residual_psi_dot", &ManoeuvreSummary::residual_psi_dot, "[rad/s]");
  py::class_<SwayModelOptions>(m, "_SwayModelKeywords")
      .def(
          py::init([](bool nonlinear, std::optional<double> hoist_speed, std::optional<std::string> profile) {
            SwayModelOptions o;
            o.nonlinear = nonlinear;
            o.hoist_speed = hoist_speed;
            o.length_profile = profile;
            return o;
          }),
          py::arg("nonlinear"), py::arg("hoist_speed"), py::arg("length_profile"));
  m.def(
      "_plan",
      [](const std::string& task, const std::string& method, double L, double V, std::optional<double> T,
         std::optional<double> u_max, double g, const SwayModelOptions& keywords) {
        ManoeuvreRequest r;
        r.task = parse_enum<crane::Task>(task);
        r.method = parse_enum<crane::Method>(method);
        r.pendulum = Pendulum{L, g};
        r.V = V;
        r.T = T;
        r.u_max = u_max;
        const std::optional<SwayModel> model = keywords.model(L);
        const bool optimal = r.method == Method::kOptimal;
        if (optimal && T) keywords.check_rope(model, *T);
        // The other methods are designed for the constant rope length L; the model is what they drive.
        if (optimal) r.model = model;
        Manoeuvre m;
        {
          py::gil_scoped_release release;
          m = plan_manoeuvre(r);
        }
        require_planned(m);
        keywords.check_rope(model, m.T);
        m.request.model = model;
        py::object plan = py::cast(std::move(m));
        plan.attr(kPlantAttribute) = keywords;  // for model_response(): the options as given
        return plan;
      },
      py::arg("task"), py::arg("method"), py::arg("L"), py::arg("V"), py::arg("T"), py::arg("u_max"),
      py::arg("g"), py::arg("keywords"));
}

}  // namespace liftdyn::python
