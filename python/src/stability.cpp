/// The model matrices (paper 1, Eqs. 11-14) and the stability analysis of the state matrix
/// (eigenvalues, modal table, Eq. 16 coefficients, Descartes Eq. 17, Hurwitz Eq. 21, verdict).

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

/// stability(): the report of analyze_stability() with the modal table and the matrix it came from.
struct Stability {
  StabilityReport report;
  std::vector<Mode> modes;
  StateMatrix A;
};

Stability stability_of(const LiftParameters& p, double a, const std::string& model, bool undamped) {
  const SecondOrderSystem system = with_damping(p, undamped, [&](const LiftParameters& q) {
    return assemble_second_order(q, a, parse_enum<ModelVariant>(model));
  });
  Stability s;
  s.A = state_matrix(system);
  s.report = analyze_stability(s.A);
  s.modes = modal_table(s.A, system.M.diagonal());
  return s;
}

template <class F>
Eigen::Matrix<double, kPolynomialDegree - 1, 1> hurwitz_column(F&& f) {
  Eigen::Matrix<double, kPolynomialDegree - 1, 1> v;
  for (int k = 0; k < kPolynomialDegree - 1; ++k) v(k) = f(k);
  return v;
}

}  // namespace

double design_spectral_abscissa(const LiftParameters& p, double a, ModelVariant variant) {
  return spectral_abscissa(state_matrix(p, a, variant));
}

std::int8_t tri_state_code(TriState v) { return v == TriState::kTrue ? 1 : v == TriState::kFalse ? 0 : -1; }

std::int8_t design_stable(const LiftParameters& p, double a, ModelVariant variant) {
  return tri_state_code(is_stable(model_verdict(p, a, variant)));
}

void bind_stability(py::module_& m) {
  m.def(
      "state_space",
      [](const LiftParameters& p, double a, std::optional<std::vector<std::string>> inputs,
         std::optional<std::vector<std::string>> outputs, const std::string& model) {
        const StateSpaceModel s =
            state_space(p, a, inputs ? parse_enum_list<LoadInput>(*inputs) : every_load_input(),
                        outputs ? parse_enum_list<ResponseOutput>(*outputs) : every_response_output(),
                        parse_enum<ModelVariant>(model));
        const Eigen::MatrixXd B = s.B, C = s.C;
        return py::make_tuple(StateMatrix(s.A), B, C, s.D);
      },
      py::arg("p"), py::arg("a"), py::kw_only(), py::arg("inputs") = py::none(),
      py::arg("outputs") = py::none(), py::arg("model") = "eq12",
      "(A, B, C, D) of the forced model X' = A X + B u, y = C X + D u at a [m] (docs/model.md, \"Loads\"), "
      "usable by control.ss and scipy.signal.StateSpace; inputs and outputs by the names of `liftdyn "
      "state-space` (default: all, in table order); states in the order of Eq. (15).");
  py::class_<SecondOrderSystem>(m, "SecondOrderSystem",
                                "M q'' + D q' + S q = 0, q = [phi1, phi2, alpha, theta, y1, y2, y3].")
      .def_readonly("M", &SecondOrderSystem::M, "Mass matrix (7 x 7, diagonal) [kg, kg m^2].")
      .def_readonly("D", &SecondOrderSystem::D, "Damping matrix (7 x 7) [N s/m, N m s/rad].")
      .def_readonly("S", &SecondOrderSystem::S,
                    "Stiffness matrix (7 x 7, not symmetric: Eq. 5) [N/m, N m/rad].");
  m.def(
      "second_order_system",
      [](const LiftParameters& p, double a, const std::string& model, bool undamped) {
        return with_damping(p, undamped, [&](const LiftParameters& q) {
          return assemble_second_order(q, a, parse_enum<ModelVariant>(model));
        });
      },
      py::arg("p"), py::arg("a"), py::kw_only(), py::arg("model") = "eq12", py::arg("undamped") = false,
      "M, D and S of Eqs. (12.1)-(12.7) at the distance of the lifting points a [m]. model: 'eq12' or "
      "'appendix-a'.");
  m.def(
      "state_matrix",
      [](const LiftParameters& p, double a, const std::string& model, bool undamped) {
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        return with_damping(p, undamped,
                            [&](const LiftParameters& q) { return state_matrix(q, a, variant); });
      },
      py::arg("p"), py::arg("a"), py::kw_only(), py::arg("model") = "eq12", py::arg("undamped") = false,
      "The 14 x 14 state matrix A of Eq. (14) [1/s, ...] at a [m], state order of Eq. (15): "
      "[phi1', phi1, phi2', phi2, alpha', alpha, theta', theta, y1', y1, y2', y2, y3', y3].");
  m.def("eigenvalues", py::overload_cast<const StateMatrix&>(&eigenvalues), py::arg("A"),
        "The 14 eigenvalues of A [1/s] (complex array), by decreasing real part.");
  m.def("balance", &balance, py::arg("A"), "Parlett-Reinsch balancing D^-1 A D with powers of two.");
  m.def("characteristic_polynomial", &characteristic_polynomial, py::arg("eigenvalues"),
        "b0 = 1, b1..b14 of det(r I - A) = sum b_i r^(14-i), Eq. (16) [1/s^i].");
  m.def("coefficient_scales", &coefficient_scales, py::arg("eigenvalues"),
        "Coefficients of prod (r + |lambda_i|): the natural size of each b_i.");
  m.def("descartes_sign_changes", &descartes_sign_changes, py::arg("b"),
        py::arg("scales") = PolynomialCoefficients::Zero().eval(), "Sign changes in b0..b14, Eq. (17).");

  py::class_<Mode>(m, "Mode", "One mode of A: a real eigenvalue or the Im > 0 one of a complex pair.")
      .def_readonly("eigenvalue", &Mode::eigenvalue, "lambda [1/s].")
      .def_readonly("natural_frequency", &Mode::natural_frequency, "|lambda| [rad/s].")
      .def_readonly("damping_ratio", &Mode::damping_ratio, "-Re(lambda) / |lambda| [-].")
      .def_property_readonly(
          "dominant_dof", [](const Mode& mode) { return enum_name(mode.dominant_dof); },
          "Degree of freedom with the largest mass-scaled amplitude ('phi1', ..., 'y3').")
      .def("__repr__", [](const Mode& mode) {
        return "Mode(eigenvalue=" + py::repr(py::cast(mode.eigenvalue)).cast<std::string>() +
               ", dominant_dof='" + enum_name(mode.dominant_dof) + "')";
      });

  py::class_<Stability>(m, "Stability", "The stability of A(a): what `liftdyn stability` reports.")
      .def_property_readonly(
          "eigenvalues", [](const Stability& s) { return s.report.eigenvalues; },
          "The 14 eigenvalues [1/s] (complex array), by decreasing real part.")
      .def_property_readonly(
          "spectral_abscissa", [](const Stability& s) { return s.report.spectral_abscissa; },
          "max Re(lambda) [1/s].")
      .def_property_readonly(
          "coefficients", [](const Stability& s) { return s.report.coefficients; },
          "b0..b14 of the monic characteristic polynomial, Eq. (16) [1/s^i].")
      .def_property_readonly(
          "b14_determinant_mismatch", [](const Stability& s) { return s.report.b14_determinant_mismatch; },
          "|b14 - det(-A)| / |det(-A)| [-].")
      .def_property_readonly(
          "sign_changes", [](const Stability& s) { return s.report.sign_changes; },
          "Descartes' count on b0..b14, Eq. (17).")
      .def_property_readonly(
          "hurwitz_positive",
          [](const Stability& s) -> std::optional<bool> {
            const TriState v = s.report.hurwitz.positive;
            if (v == TriState::kUnresolved) return std::nullopt;
            return v == TriState::kTrue;
          },
          "Every Hurwitz determinant Delta_1..Delta_13 > 0, Eq. (21): True, False (some Delta_k certainly "
          "< 0) or None (some sign not certified by its relative uncertainty).")
      .def_property_readonly(
          "hurwitz_sign",
          [](const Stability& s) {
            return hurwitz_column([&](int k) { return double(s.report.hurwitz.delta[k].sign); });
          },
          "Sign (-1, 0, +1) of Delta_1..Delta_13.")
      .def_property_readonly(
          "hurwitz_log10_abs",
          [](const Stability& s) {
            return hurwitz_column([&](int k) { return s.report.hurwitz.delta[k].log10_abs; });
          },
          "log10 |Delta_k|, k = 1..13 (meaningless where the sign is 0).")
      .def_property_readonly(
          "hurwitz_values",
          [](const Stability& s) {
            return hurwitz_column([&](int k) { return s.report.hurwitz.delta[k].value(); });
          },
          "Delta_1..Delta_13 as double (+-inf where they overflow).")
      .def_property_readonly(
          "hurwitz_relative_uncertainty",
          [](const Stability& s) {
            return hurwitz_column([&](int k) { return s.report.hurwitz.relative_uncertainty[k]; });
          },
          "First-order bound on |dDelta_k / Delta_k| [-]; >= 1: sign indeterminate.")
      .def_property_readonly(
          "verdict", [](const Stability& s) { return enum_name(s.report.verdict); },
          "'stable', 'marginal' or 'unstable' from the eigenvalues.")
      .def_property_readonly(
          "hurwitz_verdict", [](const Stability& s) { return enum_name(s.report.hurwitz_verdict); },
          "The Routh-Hurwitz verdict.")
      .def_property_readonly("verdicts_agree", [](const Stability& s) { return s.report.verdicts_agree; })
      .def_readonly("modes", &Stability::modes, "Modal table, by increasing natural frequency.")
      .def_readonly("state_matrix", &Stability::A, "The state matrix A analysed.")
      .def("__repr__", [](const Stability& s) {
        return std::string("Stability(verdict='") + enum_name(s.report.verdict) +
               "', spectral_abscissa=" + float_repr(s.report.spectral_abscissa) + ")";
      });
  m.def("stability", &stability_of, py::arg("p"), py::arg("a"), py::kw_only(), py::arg("model") = "eq12",
        py::arg("undamped") = false,
        "Eigenvalues, modal table, Eq. (16) coefficients, Descartes (Eq. 17), Hurwitz (Eq. 21) and the "
        "verdict of A(a) at the distance of the lifting points a [m].");
}

}  // namespace liftdyn::python
