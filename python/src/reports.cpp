/// The program's table-shaped commands that work on lifts and not on one matrix: the batch over a lifts
/// file, the local sensitivities of a_cr (forward AD), the coefficient curves b10..b14(a) and the
/// reproduction report. Each is the library call the program makes, returned as the program's columns.

#include "bindings.hpp"
#include "liftdyn/report/reproduction_report.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"

namespace liftdyn::python {

void bind_reports(py::module_& m) {
  m.def(
      "_sensitivity",
      [](const LiftParameters& p, std::optional<double> a, const std::string& model) {
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        SensitivityReport r;
        {
          py::gil_scoped_release release;
          r = sensitivity_report(p, a, variant);
        }
        py::dict d = field_dict(r);
        d["rows"] = field_columns(r.rows);
        py::dict units;
        for (const Field<ParameterSensitivity>& f : field_table<ParameterSensitivity>())
          units[f.name] = f.unit;
        for (const Field<SensitivityReport>& f : field_table<SensitivityReport>()) units[f.name] = f.unit;
        d["units"] = units;
        return d;
      },
      py::arg("p"), py::arg("a"), py::arg("model"));
  m.def(
      "_batch",
      [](const LiftTable& table, bool time_domain, const std::string& model, const std::string& integrator) {
        BatchOptions o;
        o.variant = parse_enum<ModelVariant>(model);
        o.time_domain = time_domain;
        o.time_integrator = IntegratorOptions{}.with_kind(parse_enum<IntegratorKind>(integrator));
        std::vector<BatchRow> rows;
        {
          py::gil_scoped_release release;
          for (const LiftRecord& record : table.lifts) rows.push_back(evaluate_batch_row(record, o));
        }
        return py::make_tuple(field_columns(rows), rows);
      },
      py::arg("table"), py::arg("time_domain"), py::arg("model"), py::arg("integrator"));
  m.def(
      "coeff_curve",
      [](const LiftParameters& p, double a_min, double a_max, int steps, const std::string& model,
         int threads) {
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        CoefficientCurve curve;
        {
          py::gil_scoped_release release;
          curve = coefficient_curve(p, a_min, a_max, steps, variant, threads);
        }
        const auto n = static_cast<py::ssize_t>(curve.a.size());
        py::dict d;
        d["a"] = py::array_t<double>(n, curve.a.data());
        for (int i = kFirstSearchedCoefficient; i <= kLastSearchedCoefficient; ++i) {
          py::array_t<double> b(n);
          for (py::ssize_t k = 0; k < n; ++k) b.mutable_at(k) = curve.b[static_cast<std::size_t>(k)](i);
          d[("b" + std::to_string(i)).c_str()] = b;
        }
        return d;
      },
      py::arg("p"), py::kw_only(), py::arg("a_min") = kCurveFrom, py::arg("a_max") = kCurveTo,
      py::arg("steps") = kCurveSteps, py::arg("model") = "eq12", py::arg("threads") = 0,
      "b10..b14 of the monic characteristic polynomial (as stability()) at `steps` values of a from a_min to "
      "a_max [m] (paper 1, Fig. 3), as `liftdyn coeff-curve`: dict of arrays a [m], b10 .. b14 [1/s^i]; a = "
      "0 "
      "is evaluated at 1e-6 m.");
  m.def(
      "report",
      [] {
        py::gil_scoped_release release;
        return report::reproduction_report();
      },
      "The reproduction report docs/reproduction.md (Markdown), as `liftdyn report`: every published number "
      "of the papers beside the engine's.");
}

}  // namespace liftdyn::python
