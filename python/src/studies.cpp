/// Parameter studies of paper 1: sweeps (Figs. 4-7), the (H, d) design (Sec. 3.4), the coefficient
/// extrema (Sec. 3.1), the root locus in a, and the `batch` row of Table 1.

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

/// The sweep's columns (field_columns()), the swept values under the parameter's name.
py::dict sweep_table(const std::vector<SweepRow>& rows, const std::string& parameter) {
  py::dict columns = field_columns(rows);
  py::dict d;
  for (const auto& item : columns) {
    const std::string name = py::str(item.first);
    d[(name == "value" ? parameter : name).c_str()] = item.second;
  }
  return d;
}

HdDesignOptions hd_options(double H_min, double H_max, double d_min, double d_max, double N, double E,
                           double ratio, const std::string& model) {
  HdDesignOptions o;
  o.box = {H_min, H_max, d_min, d_max};
  o.N = N;
  o.E = E;
  o.hoist_diameter_ratio = ratio;
  o.variant = parse_enum<ModelVariant>(model);
  return o;
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("with_parameter", &with_parameter, py::arg("p"), py::arg("name"), py::arg("value"),
        "The lift with one parameter set; 'H' and 'd' also recompute K by Eq. (32) ('d' also R = 33 d).");
  m.def(
      "sweep",
      [](const LiftParameters& p, const std::string& parameter, double start, double stop, int steps,
         const std::vector<std::pair<std::string, double>>& fixed, const std::string& model, int threads) {
        SweepOptions o;
        o.parameter = parameter;
        o.from = start;
        o.to = stop;
        o.steps = steps;
        o.fixed = fixed;
        o.variant = parse_enum<ModelVariant>(model);
        o.threads = threads;
        std::vector<SweepRow> rows;
        {
          py::gil_scoped_release release;
          rows = run_sweep(p, o);
        }
        return sweep_table(rows, parameter);
      },
      py::arg("p"), py::arg("parameter"), py::arg("start"), py::arg("stop"), py::arg("steps"), py::kw_only(),
      py::arg("fixed") = std::vector<std::pair<std::string, double>>{}, py::arg("model") = "eq12",
      py::arg("threads") = 0,
      "Every critical distance [m] while `parameter` runs over `steps` values from start to stop (paper 1, "
      "Figs. 4-7): dict of arrays (NaN where a row has no value; 'status' says why), keyed by the CLI's "
      "column names, the swept values under the parameter's name.");

  py::class_<SearchSummary>(m, "SearchSummary", "What a DIRECT-L + local polish search did.")
      .def_property_readonly("status", [](const SearchSummary& s) { return enum_name(s.status); })
      .def_readonly("global_evaluations", &SearchSummary::global_evaluations)
      .def_readonly("local_evaluations", &SearchSummary::local_evaluations)
      .def_readonly("global_result", &SearchSummary::global_result)
      .def_readonly("local_result", &SearchSummary::local_result)
      .def("brief_report", &SearchSummary::brief_report);
  py::class_<HdVariableKkt>(m, "HdVariableKkt", "First-order optimality of H or d at the optimum (KKT).")
      .def_readonly("at_lower", &HdVariableKkt::at_lower)
      .def_readonly("at_upper", &HdVariableKkt::at_upper)
      .def_readonly("derivative", &HdVariableKkt::derivative, "da/dH or da/dd [m/m].")
      .def_readonly("multiplier", &HdVariableKkt::multiplier, "Multiplier of the active bound [m/m].");
  py::class_<HdOptimum>(m, "HdOptimum", "The minimum of a(H, d) over the box, Eq. (33).")
      .def_property_readonly("criterion", [](const HdOptimum& o) { return enum_name(o.criterion); })
      .def_readonly("H", &HdOptimum::H, "[m]")
      .def_readonly("d", &HdOptimum::d, "[m]")
      .def_readonly("a_min", &HdOptimum::a_min, "a(H, d) at the optimum [m].")
      .def_readonly("K", &HdOptimum::K, "Eq. (32) at the optimum [N/m].")
      .def_readonly("R", &HdOptimum::R, "[m]")
      .def_readonly("kkt", &HdOptimum::kkt, "[H, d]")
      .def_readonly("summary", &HdOptimum::summary);
  py::class_<HdDesign>(m, "HdDesign", "Both (H, d) optima and the check of the static one.")
      .def_readonly("eq18", &HdDesign::eq18)
      .def_readonly("exact", &HdDesign::exact)
      .def_readonly("a_cr_static_check", &HdDesign::a_cr_static_check,
                    "a_cr_static() at the exact optimum [m].");
  m.def(
      "optimize_hd",
      [](const LiftParameters& p, double H_min, double H_max, double d_min, double d_max, double N, double E,
         double ratio, const std::string& model) {
        const HdDesignOptions o = hd_options(H_min, H_max, d_min, d_max, N, E, ratio, model);
        py::gil_scoped_release release;
        return optimize_hd(p, o);
      },
      py::arg("p"), py::kw_only(), py::arg("H_min") = HdBox{}.H_min, py::arg("H_max") = HdBox{}.H_max,
      py::arg("d_min") = HdBox{}.d_min, py::arg("d_max") = HdBox{}.d_max, py::arg("N") = kPaperRopeCount,
      py::arg("E") = kPaperRopeModulus, py::arg("hoist_diameter_ratio") = kPaperHoistDiameterRatio,
      py::arg("model") = "eq12",
      "Minimises a(H, d) (Eq. 18 with K from Eq. 32 and 2R = 66 d; and the static criterion) over H [m] x d "
      "[m] (paper 1, Sec. 3.4).");
  m.def(
      "hd_critical_distance",
      [](const LiftParameters& p, double H, double d, const std::string& criterion, double N, double E,
         double ratio, const std::string& model) {
        const HdBox box;
        return hd_critical_distance(
            p, H, d, parse_enum<HdCriterion>(criterion),
            hd_options(box.H_min, box.H_max, box.d_min, box.d_max, N, E, ratio, model));
      },
      py::arg("p"), py::arg("H"), py::arg("d"), py::kw_only(), py::arg("criterion") = "eq18",
      py::arg("N") = kPaperRopeCount, py::arg("E") = kPaperRopeModulus,
      py::arg("hoist_diameter_ratio") = kPaperHoistDiameterRatio, py::arg("model") = "eq12",
      "a(H, d) [m] of Eq. (33) by 'eq18' or 'static'; None where it has no value.");

  py::class_<CoefficientMinimum>(m, "CoefficientMinimum",
                                 "min b_i(a) over [a_min, a_max] (paper 1, Sec. 3.1).")
      .def_readonly("i", &CoefficientMinimum::i)
      .def_readonly("min", &CoefficientMinimum::min, "[1/s^i]")
      .def_readonly("argmin", &CoefficientMinimum::argmin, "[m]")
      .def_readonly("scale", &CoefficientMinimum::scale, "[1/s^i]")
      .def_readonly("summary", &CoefficientMinimum::summary)
      .def("__repr__", [](const CoefficientMinimum& c) {
        return "CoefficientMinimum(i=" + std::to_string(c.i) + ", min=" + float_repr(c.min) +
               ", argmin=" + float_repr(c.argmin) + ")";
      });
  m.def(
      "coeff_min",
      [](const LiftParameters& p, double a_min, double a_max, const std::string& model, int threads) {
        CoefficientSearchOptions o;
        o.a_min = a_min;
        o.a_max = a_max;
        o.variant = parse_enum<ModelVariant>(model);
        o.threads = threads;
        py::gil_scoped_release release;
        return minimize_coefficients(p, o);
      },
      py::arg("p"), py::kw_only(), py::arg("a_min") = CoefficientSearchOptions{}.a_min,
      py::arg("a_max") = CoefficientSearchOptions{}.a_max, py::arg("model") = "eq12", py::arg("threads") = 0,
      "min b_i(a), i = 10..14, over [a_min, a_max] [m] by DIRECT-L + COBYLA (NLopt).");
  m.def(
      "coefficients_at",
      [](const LiftParameters& p, double a, const std::string& model) {
        return coefficients_at(p, a, parse_enum<ModelVariant>(model));
      },
      py::arg("p"), py::arg("a"), py::kw_only(), py::arg("model") = "eq12",
      "b0..b14 of det(r I - A(a)), Eq. (16).");

  py::class_<RootLocusCrossing>(m, "RootLocusCrossing", "A branch whose real part changes sign.")
      .def_readonly("branch", &RootLocusCrossing::branch)
      .def_readonly("step", &RootLocusCrossing::step)
      .def_readonly("a", &RootLocusCrossing::a, "Where Re(lambda) = 0 on the branch [m].")
      .def_readonly("direction", &RootLocusCrossing::direction,
                    "-1: becomes stable as a grows; +1: the reverse.")
      .def_readonly("eigenvalue", &RootLocusCrossing::eigenvalue, "[1/s]")
      .def_property_readonly("dominant_dof",
                             [](const RootLocusCrossing& c) { return enum_name(c.dominant_dof); });
  py::class_<RootLocus>(m, "RootLocus", "The eigenvalues of A(a) joined into branches over a range of a.")
      .def_readonly("a", &RootLocus::a, "[m]")
      .def_property_readonly(
          "branches",
          [](const RootLocus& r) {
            py::array_t<std::complex<double>> out(
                {static_cast<py::ssize_t>(r.a.size()), py::ssize_t{kNumStates}});
            auto o = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < r.branches.size(); ++k)
              for (int j = 0; j < kNumStates; ++j) o(static_cast<py::ssize_t>(k), j) = r.branches[k](j);
            return out;
          },
          "(steps, 14) complex: branch j at a[k] [1/s].")
      .def_readonly("crossings", &RootLocus::crossings);
  m.def(
      "root_locus",
      [](const LiftParameters& p, double start, double stop, int steps, const std::string& model,
         int threads) {
        RootLocusOptions o{start, stop, steps, parse_enum<ModelVariant>(model), threads};
        py::gil_scoped_release release;
        return root_locus(p, o);
      },
      py::arg("p"), py::arg("start"), py::arg("stop"), py::arg("steps"), py::kw_only(),
      py::arg("model") = "eq12", py::arg("threads") = 0,
      "Root locus of A(a) for `steps` values of a from start to stop [m].");

  py::class_<BatchRow>(m, "BatchRow", "One row of `liftdyn batch`: every critical distance of one lift [m].")
      .def_readonly("name", &BatchRow::name)
      .def_readonly("a0", &BatchRow::a0)
      .def_readonly("a_cr_eq18", &BatchRow::a_cr_eq18)
      .def_readonly("a_prime_eq23", &BatchRow::a_prime_eq23)
      .def_readonly("a_dprime_eq29", &BatchRow::a_dprime_eq29)
      .def_readonly("a_cr_static", &BatchRow::a_cr_static)
      .def_readonly("a_cr_eigen", &BatchRow::a_cr_eigen)
      .def_readonly("a_cr_time_damped", &BatchRow::a_cr_time_damped)
      .def_readonly("a_cr_time_undamped", &BatchRow::a_cr_time_undamped)
      .def_readonly("n_eq18", &BatchRow::n_eq18)
      .def_readonly("n_eigen", &BatchRow::n_eigen)
      .def_property_readonly(
          "stable_at_a0",
          [](const BatchRow& r) -> std::optional<bool> {
            if (r.stable_at_a0 == TriState::kUnresolved) return std::nullopt;
            return r.stable_at_a0 == TriState::kTrue;
          },
          "The spectral verdict at a0: True, False (shown unstable) or None (unresolved: marginal).")
      .def_readonly("time_domain", &BatchRow::time_domain)
      .def_readonly("pub_a_cr", &BatchRow::pub_a_cr, "Paper 1, Table 1 [m] (None where the file has none).")
      .def_readonly("pub_a_prime", &BatchRow::pub_a_prime, "[m]")
      .def_readonly("pub_a_dprime", &BatchRow::pub_a_dprime, "[m]")
      .def_readonly("pub_n", &BatchRow::pub_n, "[-]")
      .def_readonly("dev_a_cr_eq18_pct", &BatchRow::dev_a_cr_eq18_pct, "100 (a_cr_eq18 / pub_a_cr - 1) [%].")
      .def_readonly("dev_a_prime_pct", &BatchRow::dev_a_prime_pct,
                    "100 (a_prime_eq23 / pub_a_prime - 1) [%].")
      .def_readonly("dev_a_dprime_pct", &BatchRow::dev_a_dprime_pct,
                    "100 (a_dprime_eq29 / pub_a_dprime - 1) [%].")
      .def_property_readonly("status", [](const BatchRow& r) { return enum_name(r.status); })
      .def_readonly("message", &BatchRow::message)
      .def("to_dict", &field_dict<BatchRow>, "Column name -> value, as the CSV row of `liftdyn batch`.");
  m.def(
      "batch_row",
      [](const LiftRecord& record, bool time_domain, const std::string& model) {
        BatchOptions o;
        o.time_domain = time_domain;
        o.variant = parse_enum<ModelVariant>(model);
        py::gil_scoped_release release;
        return evaluate_batch_row(record, o);
      },
      py::arg("record"), py::kw_only(), py::arg("time_domain") = false, py::arg("model") = "eq12",
      "The `batch` row of one lift record (read_lift_records()); time_domain adds the two bisections.");
}

}  // namespace liftdyn::python
