#pragma once
/// \file bindings.hpp
/// Internal to the Python module liftdyn._liftdyn (pybind11): one bind_* function per part of the
/// engine, and the argument conversions they share. Everything is bound through the public headers.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "liftdyn/liftdyn.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn::python {

namespace py = pybind11;
using namespace liftdyn::numerics;  // the general layer's types (integration summaries, search options)

void bind_parameters(py::module_& m);
void bind_stability(py::module_& m);
void bind_critical(py::module_& m);
void bind_simulation(py::module_& m);
void bind_studies(py::module_& m);
void bind_vectorised(py::module_& m);
void bind_sampling(py::module_& m);
void bind_reports(py::module_& m);
void bind_reliability(py::module_& m);
void bind_loads(py::module_& m);
void bind_crane(py::module_& crane);
void bind_crane_studies(py::module_& crane);

/// The integrator keyword arguments of simulate() and a_cr_time(): integrator "rk45" | "cvode" |
/// "exact", the tolerances of rk45 and cvode, CVODE's family "bdf" | "adams" and the exact
/// propagator's step [s] (used without an output grid). Invalid names throw std::invalid_argument.
IntegratorOptions integrator_options(const std::string& kind, double rtol, double atol,
                                     const std::string& cvode_method, double exact_step);

/// f(p), or f(p.undamped()) when `undamped`: the copy is made for the undamped model only.
template <class F>
decltype(auto) with_damping(const LiftParameters& p, bool undamped, F&& f) {
  return undamped ? f(p.undamped()) : f(p);
}

/// max Re(lambda) of A(a) [1/s] for one design, and whether A(a) is stable (spectral verdict) as a code
/// NumPy can hold: 1 true, 0 false (shown unstable), -1 unresolved (marginal); python/liftdyn turns the
/// codes into True, False and None.
double design_spectral_abscissa(const LiftParameters& p, double a, ModelVariant variant);
std::int8_t design_stable(const LiftParameters& p, double a, ModelVariant variant);
/// The same code of a TriState.
std::int8_t tri_state_code(TriState v);

/// Options of the matrix methods a_cr_static / a_cr_eigen from the keyword arguments, not validated (the
/// library's calls validate them: CriticalDistanceOptions::validate()).
CriticalDistanceOptions critical_options(const std::string& model, double a_min, double a_max,
                                         double step_ratio, double relative_tolerance);

/// The problem of the program's --spec, --samples, --max-samples, --seed, --criterion and --n-required
/// (sampling.cpp): `spec` a file's path, or the text of a spec when `spec_is_text`.
UncertaintyProblem sampling_problem(const LiftParameters& p, const std::string& spec, bool spec_is_text,
                                    std::uint64_t samples, std::uint64_t max_samples, std::uint64_t seed,
                                    const std::string& criterion, double n_required,
                                    const std::string& model);

/// A field value (field_table.hpp) as a Python object: None (not computed), float, int, True / False /
/// None (an unresolved flag), str.
py::object field_object(const FieldValue& value);

/// to_dict() of a self-describing result: field name -> field_object(), in the order of its field table
/// (the CLI's columns and keys).
template <class T>
py::dict field_dict(const T& result) {
  py::dict d;
  for (const Field<T>& field : field_table<T>()) d[field.name] = field_object(field.get(result));
  return d;
}

/// Rows of a self-describing result as columns, keyed by the names of its field table (the CLI's columns):
/// a field of numbers is a float array (NaN where a row has no value; a status field says why), any other
/// (texts, flags, counts) a list of field_object() values (None where a row has no value).
template <class T>
py::dict field_columns(const std::vector<T>& rows) {
  py::dict d;
  for (const Field<T>& field : field_table<T>()) {
    bool numbers = true;
    for (const T& r : rows) {
      const FieldValue v = field.get(r);
      numbers = numbers && (std::holds_alternative<double>(v) || std::holds_alternative<std::monostate>(v));
    }
    if (!numbers) {
      py::list values;
      for (const T& r : rows) values.append(field_object(field.get(r)));
      d[field.name] = values;
      continue;
    }
    py::array_t<double> column(static_cast<py::ssize_t>(rows.size()));
    auto o = column.mutable_unchecked<1>();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const FieldValue v = field.get(rows[k]);
      const double* x = std::get_if<double>(&v);
      o(static_cast<py::ssize_t>(k)) = x ? *x : std::numeric_limits<double>::quiet_NaN();
    }
    d[field.name] = column;
  }
  return d;
}

/// The library's progress callback (numerics/progress.hpp) for a call that runs without the GIL. Every
/// 20 ms at most it takes the GIL and runs the Python signal handlers (PyErr_CheckSignals: Ctrl-C
/// raises KeyboardInterrupt); unless `callback` is None it then calls callback(done, total), at the
/// start, at most every 0.1 s and at the end (done == total). What either raises stops the work and is
/// raised by the call. `callback` must outlive the call (it is not copied: no reference counting
/// without the GIL).
numerics::Progress python_progress(const py::object& callback);

/// repr() of a double as Python writes it (shortest round-trip form).
std::string float_repr(double value);

}  // namespace liftdyn::python
