/// The compiled part of the Python package liftdyn (see docs/python.md). The pure-Python package
/// (python/liftdyn) re-exports these names, adds the vectorised dispatch and the pandas conversions.

#include <cstdio>

#include "bindings.hpp"

namespace liftdyn::python {

IntegratorOptions integrator_options(const std::string& kind, double rtol, double atol,
                                     const std::string& cvode_method, double exact_step) {
  IntegratorOptions options;
  options.kind = parse_enum<IntegratorKind>(kind);
  options.rk45.rtol = options.cvode.rtol = rtol;
  options.rk45.atol = options.cvode.atol = atol;
  options.cvode.method = parse_enum<CvodeMethod>(cvode_method);
  options.exact.step = exact_step;
  return options;
}

std::string float_repr(double value) { return py::repr(py::float_(value)).cast<std::string>(); }

py::object field_object(const FieldValue& value) {
  if (const auto* x = std::get_if<double>(&value)) return py::float_(*x);
  if (const auto* n = std::get_if<std::int64_t>(&value)) return py::int_(*n);
  if (const auto* f = std::get_if<Flag>(&value))
    return *f ? py::object(py::bool_(**f)) : py::object(py::none());
  if (const auto* t = std::get_if<std::string>(&value)) return py::str(*t);
  return py::none();
}

}  // namespace liftdyn::python

PYBIND11_MODULE(_liftdyn, m) {
  namespace py = pybind11;
  using namespace liftdyn::python;
  m.doc() = "liftdyn engine (C++): ship-lift stability (paper 1) and crane anti-sway planning (paper 2)";
  m.attr("__version__") = liftdyn::version();
  py::register_exception<liftdyn::LiftDataError>(m, "LiftDataError", PyExc_ValueError);
  bind_parameters(m);
  bind_stability(m);
  bind_critical(m);
  bind_simulation(m);
  bind_studies(m);
  bind_vectorised(m);
  bind_sampling(m);
  bind_reports(m);
  bind_reliability(m);
  bind_loads(m);
  py::module_ crane = m.def_submodule("crane", "Crane trolley with a constant-length pendulum (paper 2)");
  bind_crane(crane);
  bind_crane_studies(crane);
}
