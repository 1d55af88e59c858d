#include "liftdyn/shiplift/sensitivity.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "liftdyn/numerics/determinant.hpp"
#include "liftdyn/numerics/dual.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {
namespace {

constexpr int kInputs = kNumModelInputs;
using D18 = numerics::Dual<kInputs>;
using D19 = numerics::Dual<kInputs + 1>;  // the 18 inputs and a
using DualStateArray = numerics::SquareArray<D19, kNumStates>;

template <class Dual>
ModelInputs<Dual> dual_inputs(const LiftParameters& p) {
  const ModelInputs<double> x = model_inputs(p);
  ModelInputs<Dual> y;
  for (int k = 0; k < kInputs; ++k) y[k] = Dual::variable(x[k], k);
  return y;
}

DistanceGradient from_dual(const D18& a) {
  DistanceGradient g;
  if (!std::isfinite(a.v)) return g;
  g.value = a.v;
  for (int k = 0; k < kInputs; ++k)
    g.derivative[static_cast<std::size_t>(k)] = a.d[static_cast<std::size_t>(k)];
  return g;
}

/// sqrt(numerator / denominator) with its gradient, empty where it has no real value.
DistanceGradient from_squared(const SquaredDistance<D18>& a2) {
  if (a2.denominator.v == 0.0 || !(a2.numerator.v / a2.denominator.v >= 0.0)) return {};
  return from_dual(numerics::sqrt(a2.numerator / a2.denominator));
}

/// The dual state matrix A(a) over the 18 inputs and a (variable 18), after the double assembly has
/// validated p and a and refused matrices that overflow (assemble_second_order(), same message).
DualStateArray dual_state_matrix(const LiftParameters& p, double a, ModelVariant variant) {
  assemble_second_order(p, a, variant);
  return state_matrix_of(assemble_model(dual_inputs<D19>(p), D19::variable(a, kInputs), variant));
}

/// The derivatives left^T (dA / dx_k) right / scale of a bilinear form over the dual state matrix:
/// d lambda / dx_k of a simple eigenvalue with right vector `right`, left vector `left` and
/// scale = left^T right (first-order perturbation theory).
EigenvalueGradient eigenvalue_derivatives(const DualStateArray& A, std::complex<double> lambda,
                                          const ComplexStateVector& left, const ComplexStateVector& right,
                                          std::complex<double> scale) {
  EigenvalueGradient g;
  g.lambda = lambda;
  for (int k = 0; k <= kInputs; ++k) {
    std::complex<double> d = 0.0;
    for (int i = 0; i < kNumStates; ++i) {
      for (int j = 0; j < kNumStates; ++j) {
        const double dA =
            A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].d[static_cast<std::size_t>(k)];
        if (dA != 0.0) d += left(i) * dA * right(j);
      }
    }
    if (k < kInputs)
      g.derivative[static_cast<std::size_t>(k)] = d / scale;
    else
      g.d_da = d / scale;
  }
  return g;
}

/// d a_cr / dp_k = -(d lambda / dp_k) / (d lambda / da) of the critical eigenvalue, empty without it.
std::optional<double> eigen_route_derivative(const std::optional<EigenvalueGradient>& critical, int k) {
  if (!critical || critical->d_da.real() == 0.0) return std::nullopt;
  return -critical->derivative[static_cast<std::size_t>(k)].real() / critical->d_da.real();
}

}  // namespace

std::optional<double> DistanceGradient::elasticity(const ModelInputs<double>& x, int k) const {
  if (!value) return std::nullopt;
  return x[k] / *value * derivative[static_cast<std::size_t>(k)];
}

DistanceGradient static_distance_gradient(const LiftParameters& p, ModelVariant variant) {
  p.validate();
  const StaticCriticalDistance s = static_critical_distance(model_inputs(p));
  if (s.status != CriticalStatus::kFound) return {};
  const ModelInputs<D18> x = dual_inputs<D18>(p);
  DofArray<D18> s0 = assemble_model(x, D18(0.0), variant).S, s1 = assemble_model(x, D18(s.a_cr), variant).S;
  // The rows of both scaled by the same powers of 2 (exact), each row of S(a_cr) to a largest |entry| in
  // [1, 2): c0 / c2 is unchanged and the determinants stay in the range of double however stiff the
  // lift (det S of GouPitan2 with K x 1e60 is 1e360).
  for (std::size_t i = 0; i < s1.size(); ++i) {
    double largest = 0.0;
    for (const D18& entry : s1[i]) largest = std::max(largest, std::abs(entry.v));
    if (largest == 0.0) continue;
    const double scale = std::ldexp(1.0, -std::ilogb(largest));
    for (std::size_t j = 0; j < s1.size(); ++j) {
      s0[i][j] = s0[i][j] * scale;
      s1[i][j] = s1[i][j] * scale;
    }
  }
  const D18 c0 = numerics::determinant(s0);
  const D18 c2 = (numerics::determinant(s1) - c0) / (s.a_cr * s.a_cr);
  return from_dual(numerics::sqrt(-1.0 * c0 / c2));
}

DistanceGradient eq18_gradient(const LiftParameters& p) {
  return from_squared(eq18_squared(dual_inputs<D18>(p)));
}
DistanceGradient eq23_gradient(const LiftParameters& p) {
  return from_squared(eq23_squared(dual_inputs<D18>(p)));
}
DistanceGradient eq29_gradient(const LiftParameters& p) {
  return from_squared(eq29_squared(dual_inputs<D18>(p)));
}

EigenvalueGradient abscissa_eigenvalue_gradient(const LiftParameters& p, double a, ModelVariant variant) {
  const DualStateArray dual_A = dual_state_matrix(p, a, variant);
  StateMatrix A;
  for (int i = 0; i < kNumStates; ++i)
    for (int j = 0; j < kNumStates; ++j)
      A(i, j) = dual_A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].v;
  const Eigen::EigenSolver<StateMatrix> solver(A, true);
  const auto& lambda = solver.eigenvalues();
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> V = solver.eigenvectors();
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> W = V.inverse();  // rows: left vectors
  int pick = 0;
  for (int i = 1; i < kNumStates; ++i) {
    if (lambda(i).real() > lambda(pick).real() ||
        (lambda(i).real() == lambda(pick).real() && lambda(i).imag() > lambda(pick).imag()))
      pick = i;
  }
  return eigenvalue_derivatives(dual_A, lambda(pick), W.row(pick).transpose(), V.col(pick), 1.0);
}

std::optional<EigenvalueGradient> critical_eigenvalue_gradient(const LiftParameters& p,
                                                               ModelVariant variant) {
  p.validate();
  const StaticCriticalDistance s = static_critical_distance(model_inputs(p));
  if (s.status != CriticalStatus::kFound) return std::nullopt;
  const SecondOrderSystem system = assemble_second_order(p, s.a_cr, variant);
  // S(a_cr) is singular: u and w are its right and left singular vectors of the smallest singular value.
  const Eigen::JacobiSVD<DofMatrix> svd(system.S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const DofVector u = svd.matrixV().col(kNumDof - 1), w = svd.matrixU().col(kNumDof - 1);
  const DofVector Mw = system.M.transpose() * w, Dw = system.D.transpose() * w;
  ComplexStateVector X = ComplexStateVector::Zero(), Y;
  for (int i = 0; i < kNumDof; ++i) {  // Eq. (15): v_i at 2 i, q_i at 2 i + 1
    X(2 * i + 1) = u(i);
    Y(2 * i) = Mw(i);
    Y(2 * i + 1) = Dw(i);
  }
  const double yx = w.dot(system.D * u);  // Y^T X
  if (yx == 0.0) return std::nullopt;     // no damper reaches the critical mode: lambda = 0 is double
  return eigenvalue_derivatives(dual_state_matrix(p, s.a_cr, variant), 0.0, Y, X, yx);
}

SensitivityReport sensitivity_report(const LiftParameters& p, std::optional<double> a, ModelVariant variant) {
  p.validate();
  SensitivityReport r;
  r.lift = p.name;
  r.a = a.value_or(p.a0);
  const EigenvalueGradient sigma = abscissa_eigenvalue_gradient(p, r.a, variant);
  r.spectral_abscissa = sigma.lambda.real();
  const ModelInputs<double> x = model_inputs(p);
  const DistanceGradient st = static_distance_gradient(p, variant), e18 = eq18_gradient(p);
  const DistanceGradient e23 = eq23_gradient(p), e29 = eq29_gradient(p);
  r.a_cr_static = st.value;
  r.a_cr_eq18 = e18.value;
  r.a_prime_eq23 = e23.value;
  r.a_dprime_eq29 = e29.value;
  const std::optional<EigenvalueGradient> critical =
      st.value ? critical_eigenvalue_gradient(p, variant) : std::nullopt;
  // Without a root of the closed form, its message; with one, the dual determinants still fail where
  // rounding leaves det S(0) and det S(a_cr) - det S(0) without opposite signs (K R^2 / C beyond 1e16).
  CriticalDistanceOptions options;
  options.variant = variant;
  const CriticalDistance closed_form = a_cr_static(p, options);
  r.status = closed_form.status != CriticalStatus::kFound ? closed_form.message
             : !st.value ? "static: det S(a) keeps no digit in double at these stiffnesses, no derivatives"
             : !critical ? "undamped: lambda = 0 is double at a_cr, no eigenvalue route"
                         : "ok";
  for (int k = 0; k < kInputs; ++k) {
    ParameterSensitivity row;
    row.parameter = model_input_name(k);
    row.value = x[k];
    if (st.value) row.d_static = st.derivative[static_cast<std::size_t>(k)];
    row.elasticity_static = st.elasticity(x, k);
    if (const std::optional<double> da = eigen_route_derivative(critical, k))
      row.elasticity_static_eigen = x[k] / *st.value * *da;
    row.elasticity_eq18 = e18.elasticity(x, k);
    row.elasticity_eq23 = e23.elasticity(x, k);
    row.elasticity_eq29 = e29.elasticity(x, k);
    row.d_sigma = sigma.derivative[static_cast<std::size_t>(k)].real();
    r.rows.push_back(row);
  }
  return r;
}

template <>
const FieldTable<ParameterSensitivity>& field_table<ParameterSensitivity>() {
  using R = const ParameterSensitivity&;
  static const FieldTable<ParameterSensitivity> table = {
      {"parameter", "", [](R s) -> FieldValue { return s.parameter; }},
      {"unit", "", [](R s) -> FieldValue { return std::string(parameter_unit(s.parameter)); }},
      {"value", "unit", [](R s) { return field_number(s.value); }},
      {"d_a_cr_static", "m/unit", [](R s) { return field_number(s.d_static); }},
      {"elasticity_static", "-", [](R s) { return field_number(s.elasticity_static); },
       kElasticityResolution},
      {"elasticity_static_eigen", "-", [](R s) { return field_number(s.elasticity_static_eigen); },
       kElasticityResolution},
      {"elasticity_eq18", "-", [](R s) { return field_number(s.elasticity_eq18); }, kElasticityResolution},
      {"elasticity_eq23", "-", [](R s) { return field_number(s.elasticity_eq23); }, kElasticityResolution},
      {"elasticity_eq29", "-", [](R s) { return field_number(s.elasticity_eq29); }, kElasticityResolution},
      {"d_sigma", "1/s/unit", [](R s) { return field_number(s.d_sigma); }},
  };
  return table;
}

template <>
const FieldTable<SensitivityReport>& field_table<SensitivityReport>() {
  using R = const SensitivityReport&;
  static const FieldTable<SensitivityReport> table = {
      {"lift", "", [](R r) -> FieldValue { return r.lift; }},
      {"a", "m", [](R r) { return field_number(r.a); }},
      {"a_cr_static", "m", [](R r) { return field_number(r.a_cr_static); }},
      {"a_cr_eq18", "m", [](R r) { return field_number(r.a_cr_eq18); }},
      {"a_prime_eq23", "m", [](R r) { return field_number(r.a_prime_eq23); }},
      {"a_dprime_eq29", "m", [](R r) { return field_number(r.a_dprime_eq29); }},
      {"spectral_abscissa", "1/s", [](R r) { return field_number(r.spectral_abscissa); }},
      {"status", "", [](R r) -> FieldValue { return r.status; }},
  };
  return table;
}

}  // namespace liftdyn
