/// The critical distance of the lifting points a_cr: the printed design formulas of paper 1
/// (Eqs. 18-32) and the engine's criteria (det S(a) = 0, max Re(lambda) = 0, time-domain bisection).

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

std::string critical_repr(const CriticalDistance& c) {
  const std::string a = c.value() ? float_repr(c.a_cr) : "None";
  return "CriticalDistance(a_cr=" + a + ", status='" + enum_name(c.status) +
         "', evaluations=" + std::to_string(c.evaluations) + ")";
}

/// print(): six significant digits, "a_cr = 18.0224 m (found)", or why there is none.
std::string critical_str(const CriticalDistance& c) {
  if (!c.value()) return std::string("no a_cr (") + enum_name(c.status) + "): " + c.message;
  return "a_cr = " + py::str(py::float_(c.a_cr).attr("__format__")(".6g")).cast<std::string>() + " m (found)";
}

}  // namespace

CriticalDistanceOptions critical_options(const std::string& model, double a_min, double a_max,
                                         double step_ratio, double relative_tolerance) {
  CriticalDistanceOptions options;
  options.variant = parse_enum<ModelVariant>(model);
  options.search.a_min = a_min;
  options.search.a_max = a_max;
  options.search.step_ratio = step_ratio;
  options.search.relative_tolerance = relative_tolerance;
  return options;
}

void bind_critical(py::module_& m) {
  py::class_<RootSearchOptions>(m, "RootSearchOptions",
                                "The search options of a_cr_static / a_cr_eigen with the library's defaults.")
      .def(py::init<>())
      .def_readonly("a_min", &RootSearchOptions::a_min, "Smallest distance probed [m], > 0.")
      .def_readonly("a_max", &RootSearchOptions::a_max, "Largest distance probed [m], > a_min.")
      .def_readonly("step_ratio", &RootSearchOptions::step_ratio, "Ratio of successive probes, > 1.")
      .def_readonly("relative_tolerance", &RootSearchOptions::relative_tolerance,
                    "Root tolerance relative to max(1, a_cr), >= 0.");
  py::enum_<CriticalStatus>(m, "CriticalStatus", "Outcome of a critical-distance search.")
      .value("found", CriticalStatus::kFound)
      .value("no_crossing", CriticalStatus::kNoCrossing)
      .value("unstable_at_maximum", CriticalStatus::kUnstableAtMaximum)
      .value("failed", CriticalStatus::kFailed);
  m.attr("CRITICAL_STATUS_NAMES") =
      py::make_tuple(enum_name(CriticalStatus::kFound), enum_name(CriticalStatus::kNoCrossing),
                     enum_name(CriticalStatus::kUnstableAtMaximum), enum_name(CriticalStatus::kFailed));
  py::class_<CriticalDistance>(m, "CriticalDistance",
                               "A critical distance a_cr [m] with its status and message.")
      .def_property_readonly(
          "a_cr", [](const CriticalDistance& c) { return c.value(); },
          "a_cr [m] when status is 'found', None otherwise.")
      .def_property_readonly(
          "status", [](const CriticalDistance& c) { return enum_name(c.status); },
          "'found', 'no-crossing', 'unstable-at-maximum' or 'failed'.")
      .def_readonly("evaluations", &CriticalDistance::evaluations,
                    "Determinants, eigen decompositions or runs.")
      .def_readonly("message", &CriticalDistance::message, "One line for people: what was found, or why not.")
      .def_property_readonly("found",
                             [](const CriticalDistance& c) { return c.status == CriticalStatus::kFound; })
      .def("__float__",
           [](const CriticalDistance& c) {
             if (!c.value()) throw py::value_error("no critical distance: " + c.message);
             return c.a_cr;
           })
      .def("__repr__", &critical_repr)
      .def("__str__", &critical_str);

  // Design formulas of paper 1 as printed: None where the formula has no real value.
  m.def("a_cr_eq18", &a_cr_eq18, py::arg("p"), "a_cr [m], Eq. (18) as printed; None without a real value.");
  m.def("a_prime_eq23", &a_prime_eq23, py::arg("p"), "a' [m], Eq. (23) (Eq. 18 with t2 = 0).");
  m.def("a_dprime_eq29", &a_dprime_eq29, py::arg("p"), "a'' = sqrt(2 Cs / K) [m], Eq. (29).");
  m.def("eta_eq24", &eta_eq24, py::arg("p"), py::arg("t2"), "eta = a / a' [-] at t2, Eq. (24).");
  m.def("deta_dt2_eq25", &deta_dt2_eq25, py::arg("p"), py::arg("t2"),
        "d eta / d t2 [-], Eq. (25) as printed (not the derivative of Eq. 24: docs/model.md).");
  m.def("deta_dt2_exact", &deta_dt2_exact, py::arg("p"), py::arg("t2"),
        "The exact derivative of Eq. (24) [-].");
  m.def("t2_extrema_eq26_printed", &t2_extrema_eq26_printed, py::arg("p"),
        "The two extreme points t2' of eta, Eq. (26) as printed.");
  m.def("t2_extrema_of_eta", &t2_extrema_of_eta, py::arg("p"), "The zeros of deta_dt2_exact(), ascending.");
  m.def("xi_eq30", &xi_eq30, py::arg("p"), "xi = a' / a'' [-], Eq. (30).");
  m.def("dxi_dC_eq31", &dxi_dC_eq31, py::arg("p"), "d xi / d C [rad / (N m)], Eq. (31).");
  m.def("rope_stiffness_eq32", &rope_stiffness_eq32, py::arg("E"), py::arg("d"), py::arg("N"), py::arg("H"),
        "K = E pi (d/2)^2 N / H [N/m], Eq. (32): E [Pa], d [m], N [-], H [m].");
  m.def("safety_factor", &safety_factor, py::arg("a0"), py::arg("a"), "n = a0 / a [-] (Sec. 3.3).");
  py::class_<Eq19Terms>(m, "Eq19Terms", "A1, A2 (Eqs. 19.1-19.2) and B1, B2, B3 (Eqs. 19.3-19.5).")
      .def_readonly("A1", &Eq19Terms::A1)
      .def_readonly("A2", &Eq19Terms::A2)
      .def_readonly("B1", &Eq19Terms::B1)
      .def_readonly("B2", &Eq19Terms::B2)
      .def_readonly("B3", &Eq19Terms::B3);
  m.def("eq19_terms", &eq19_terms, py::arg("p"), "The auxiliary quantities of Eq. (19).");
  m.def("a_cr_eq18_result", &a_cr_eq18_result, py::arg("p"),
        "Eq. (18) as printed as a CriticalDistance [m]: 'found', or 'failed' without a real value.");

  // The engine's criteria.
  const auto matrix_method =
      [&m](const char* name,
           CriticalDistance (*method)(const LiftParameters&, const CriticalDistanceOptions&),
           const char* doc) {
        m.def(
            name,
            [method](const LiftParameters& p, const std::string& model, bool undamped, double a_min,
                     double a_max, double step_ratio, double relative_tolerance) {
              const CriticalDistanceOptions o =
                  critical_options(model, a_min, a_max, step_ratio, relative_tolerance);
              py::gil_scoped_release release;
              return with_damping(p, undamped, [&](const LiftParameters& q) { return method(q, o); });
            },
            py::arg("p"), py::kw_only(), py::arg("model") = "eq12", py::arg("undamped") = false,
            py::arg("a_min") = RootSearchOptions{}.a_min, py::arg("a_max") = RootSearchOptions{}.a_max,
            py::arg("step_ratio") = RootSearchOptions{}.step_ratio,
            py::arg("relative_tolerance") = RootSearchOptions{}.relative_tolerance, doc);
      };
  matrix_method("_a_cr_static", &a_cr_static,
                "The largest root of det S(a) on (0, a_max] [m], S the stiffness matrix of Eqs. (12).");
  matrix_method("_a_cr_eigen", &a_cr_eigen,
                "The smallest a [m] above which every eigenvalue of A(a) has Re < 0 (Re <= tol undamped).");
  m.def(
      "a_cr_static_closed_form",
      [](const LiftParameters& p, const std::string& model) {
        return a_cr_static_closed_form(p, parse_enum<ModelVariant>(model));
      },
      py::arg("p"), py::kw_only(), py::arg("model") = "eq12",
      "det S(a) = c0 + c2 a^2 from two LU determinants: the static a_cr [m] in closed form, or None.");
  m.def(
      "a_cr_time",
      [](const LiftParameters& p, const std::string& integrator, bool undamped, const std::string& model,
         double tolerance, double t_end, double growth_factor, double rtol, double atol,
         const std::string& cvode_method, double step) {
        TimeCriticalDistanceOptions o;
        o.variant = parse_enum<ModelVariant>(model);
        o.bisection.integrator = integrator_options(integrator, rtol, atol, cvode_method, step);
        o.bisection.tolerance = tolerance;
        o.bisection.rule.t_end = t_end;
        o.bisection.rule.growth_factor = growth_factor;
        py::gil_scoped_release release;
        return with_damping(p, undamped, [&](const LiftParameters& q) { return a_cr_time(q, o); });
      },
      py::arg("p"), py::kw_only(), py::arg("integrator") = "rk45", py::arg("undamped") = false,
      py::arg("model") = "eq12", py::arg("tolerance") = 1e-3, py::arg("t_end") = kPaperSimulationTime,
      py::arg("growth_factor") = 2.0, py::arg("rtol") = Rk45Options{}.rtol,
      py::arg("atol") = Rk45Options{}.atol, py::arg("cvode_method") = enum_name(CvodeOptions{}.method),
      py::arg("step") = ExactPropagatorOptions{}.step,
      "Time-domain a_cr [m] of paper 1, Sec. 4: the smallest a whose run from alpha0 = 0.24 deg, theta0 = "
      "0.2 deg does not diverge in t_end [s], bisected to `tolerance` [m]. integrator: 'rk45', 'cvode' or "
      "'exact'.");
}

}  // namespace liftdyn::python
