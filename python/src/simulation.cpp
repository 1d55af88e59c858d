/// Time response of the lift model X' = A X (paper 1, Sec. 4) with any of the three integrators.

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

/// simulate(): the sampled response as arrays and the integrator's summary.
struct SimulationResult {
  py::array_t<double> t;  ///< (n,) [s]
  py::array_t<double> x;  ///< (n, 14) state of Eq. (15)
  py::array_t<double> q;  ///< (n, 7) positions phi1, phi2, alpha, theta [rad], y1, y2, y3 [m]
  IntegrationSummary summary;
};

SimulationResult to_arrays(const Simulation& s) {
  const auto n = static_cast<py::ssize_t>(s.t.size());
  SimulationResult r;
  r.t = py::array_t<double>(n);
  r.x = py::array_t<double>({n, py::ssize_t{kNumStates}});
  r.q = py::array_t<double>({n, py::ssize_t{kNumDof}});
  auto t = r.t.mutable_unchecked<1>();
  auto x = r.x.mutable_unchecked<2>();
  auto q = r.q.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    t(k) = s.t[static_cast<std::size_t>(k)];
    const StateVector& xk = s.x[static_cast<std::size_t>(k)];
    for (int i = 0; i < kNumStates; ++i) x(k, i) = xk(i);
    for (int i = 0; i < kNumDof; ++i) q(k, i) = xk(position_index(static_cast<Dof>(i)));
  }
  r.summary = s.summary;
  return r;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<IntegrationStatus>(m, "IntegrationStatus")
      .value("success", IntegrationStatus::kSuccess)
      .value("stopped", IntegrationStatus::kStopped)
      .value("step_size_underflow", IntegrationStatus::kStepSizeUnderflow)
      .value("max_steps", IntegrationStatus::kMaxSteps)
      .value("non_finite_state", IntegrationStatus::kNonFiniteState)
      .value("solver_failure", IntegrationStatus::kSolverFailure);
  py::class_<IntegrationSummary>(m, "IntegrationSummary", "Outcome and counters of one integration run.")
      .def_property_readonly(
          "status", [](const IntegrationSummary& s) { return enum_name(s.status); },
          "'success', 'stopped', 'step-size-underflow', 'max-steps', 'non-finite-state', 'solver-failure'.")
      .def_readonly("steps", &IntegrationSummary::steps)
      .def_readonly("rejected_steps", &IntegrationSummary::rejected_steps)
      .def_readonly("rhs_evaluations", &IntegrationSummary::rhs_evaluations)
      .def_readonly("t_final", &IntegrationSummary::t_final, "Time reached [s].")
      .def_readonly("message", &IntegrationSummary::message)
      .def_property_readonly("failed", &IntegrationSummary::failed)
      .def("__repr__", [](const IntegrationSummary& s) {
        return std::string("IntegrationSummary(status='") + enum_name(s.status) +
               "', t_final=" + float_repr(s.t_final) + ", steps=" + std::to_string(s.steps) + ")";
      });

  py::class_<SimulationResult>(m, "Simulation", "Sampled response x(t_k), t_k = k dt, of X' = A X.")
      .def_readonly("t", &SimulationResult::t, "Sample times (n,) [s].")
      .def_readonly("x", &SimulationResult::x, "States (n, 14) in the order of Eq. (15).")
      .def_readonly("q", &SimulationResult::q,
                    "Coordinates (n, 7): phi1, phi2, alpha, theta [rad], y1, y2, y3 [m] (DOFS order).")
      .def_readonly("summary", &SimulationResult::summary, "Status, counters and message of the integrator.")
      .def_property_readonly("status", [](const SimulationResult& r) { return enum_name(r.summary.status); })
      .def_property_readonly("message", [](const SimulationResult& r) { return r.summary.message; })
      .def("__len__", [](const SimulationResult& r) { return r.t.size(); })
      .def("__repr__", [](const SimulationResult& r) {
        return "Simulation(" + std::to_string(r.t.size()) + " samples, status='" +
               enum_name(r.summary.status) + "')";
      });

  py::tuple dofs(kNumDof);
  for (int i = 0; i < kNumDof; ++i) dofs[static_cast<std::size_t>(i)] = enum_name(static_cast<Dof>(i));
  m.attr("DOFS") = dofs;
  m.attr("PAPER_INITIAL_ALPHA") = kPaperInitialAlpha;
  m.attr("PAPER_INITIAL_THETA") = kPaperInitialTheta;
  m.attr("PAPER_SIMULATION_TIME") = kPaperSimulationTime;
  m.def("paper_initial_state", &paper_initial_state,
        "x0 of paper 1, Sec. 4: alpha0 = 0.24 deg, theta0 = 0.2 deg, everything else 0, at rest (14,).");
  m.def("initial_state", &initial_state, py::arg("q0"), py::arg("v0") = DofVector::Zero().eval(),
        "The state (14,) of Eq. (15) from positions q0 (7,) [rad, m] and velocities v0 (7,).");
  m.def(
      "simulate",
      [](const LiftParameters& p, double a, double t_end, double dt, const std::string& integrator,
         bool undamped, const std::string& model, const std::optional<DofVector>& q0,
         const std::optional<DofVector>& v0, double rtol, double atol, const std::string& cvode_method) {
        SimulationOptions options;
        options.t_end = t_end;
        options.dt = dt;
        options.integrator =
            integrator_options(integrator, rtol, atol, cvode_method, ExactPropagatorOptions{}.step);
        const StateVector paper = paper_initial_state();
        DofVector paper_q0;
        for (int i = 0; i < kNumDof; ++i) paper_q0(i) = paper(position_index(static_cast<Dof>(i)));
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        const StateMatrix A =
            with_damping(p, undamped, [&](const LiftParameters& q) { return state_matrix(q, a, variant); });
        const StateVector x0 = initial_state(q0.value_or(paper_q0), v0.value_or(DofVector::Zero()));
        Simulation s;
        {
          py::gil_scoped_release release;
          s = simulate(A, x0, options);
        }
        return to_arrays(s);
      },
      py::arg("p"), py::arg("a"), py::kw_only(), py::arg("t_end") = SimulationOptions{}.t_end,
      py::arg("dt") = SimulationOptions{}.dt, py::arg("integrator") = enum_name(IntegratorOptions{}.kind),
      py::arg("undamped") = false, py::arg("model") = "eq12", py::arg("q0") = py::none(),
      py::arg("v0") = py::none(), py::arg("rtol") = Rk45Options{}.rtol, py::arg("atol") = Rk45Options{}.atol,
      py::arg("cvode_method") = enum_name(CvodeOptions{}.method),
      "Response of X' = A(a) X from q0 (default paper 1, Sec. 4) sampled every dt [s] up to t_end [s]. "
      "A failed integration is a status (result.status, result.message), never an exception.");
}

}  // namespace liftdyn::python
