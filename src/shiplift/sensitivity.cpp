#include "liftdyn/shiplift/sensitivity.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "internal/argument_checks.hpp"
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

/// Eigen decomposition of A (values of a dual state matrix) and the diagonal of V^-1 dA V per variable.
template <int N>
EigenvalueGradient eigenvalue_gradient(const numerics::SquareArray<numerics::Dual<N>, kNumStates>& dual_A,
                                       bool nearest_zero) {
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
    const bool better =
        nearest_zero ? std::abs(lambda(i)) < std::abs(lambda(pick))
                     : lambda(i).real() > lambda(pick).real() || (lambda(i).real() == lambda(pick).real() &&
                                                                  lambda(i).imag() > lambda(pick).imag());
    if (better) pick = i;
  }
  EigenvalueGradient g;
  g.lambda = lambda(pick);
  for (int k = 0; k < N; ++k) {
    std::complex<double> d = 0.0;
    for (int i = 0; i < kNumStates; ++i) {
      for (int j = 0; j < kNumStates; ++j) {
        const double dA =
            dual_A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].d[static_cast<std::size_t>(k)];
        if (dA != 0.0) d += W(pick, i) * dA * V(j, pick);
      }
    }
    if (k < kInputs)
      g.derivative[static_cast<std::size_t>(k)] = d;
    else
      g.d_da = d;
  }
  return g;
}

EigenvalueGradient eigen_gradient_at(const LiftParameters& p, double a, ModelVariant variant,
                                     bool nearest_zero) {
  p.validate();
  detail::require_positive("a", a);
  const ModelInputs<D19> x = dual_inputs<D19>(p);
  const auto A = state_matrix_of(assemble_model(x, D19::variable(a, kInputs), variant));
  return eigenvalue_gradient<kInputs + 1>(A, nearest_zero);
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
  const D18 c0 = numerics::determinant(assemble_model(x, D18(0.0), variant).S);
  const D18 c2 = (numerics::determinant(assemble_model(x, D18(s.a_cr), variant).S) - c0) / (s.a_cr * s.a_cr);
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
  return eigen_gradient_at(p, a, variant, false);
}

EigenvalueGradient critical_eigenvalue_gradient(const LiftParameters& p, double a, ModelVariant variant) {
  return eigen_gradient_at(p, a, variant, true);
}

SensitivityReport sensitivity_report(const LiftParameters& p, std::optional<double> a, ModelVariant variant) {
  p.validate();
  SensitivityReport r;
  r.lift = p.name;
  r.a = a.value_or(p.a0);
  const ModelInputs<double> x = model_inputs(p);
  const DistanceGradient st = static_distance_gradient(p, variant), e18 = eq18_gradient(p);
  const DistanceGradient e23 = eq23_gradient(p), e29 = eq29_gradient(p);
  r.a_cr_static = st.value;
  r.a_cr_eq18 = e18.value;
  r.a_prime_eq23 = e23.value;
  r.a_dprime_eq29 = e29.value;
  const EigenvalueGradient sigma = abscissa_eigenvalue_gradient(p, r.a, variant);
  r.spectral_abscissa = sigma.lambda.real();
  const bool damped = p.gamma1 > 0.0 || p.gamma2 > 0.0 || p.gamma3 > 0.0;
  std::optional<EigenvalueGradient> critical;
  if (st.value && damped) critical = critical_eigenvalue_gradient(p, *st.value, variant);
  r.status = !st.value ? "static: no root of det S = 0 (t1 = 0 or t2 = 0)"
             : !damped ? "undamped: lambda = 0 is double at a_cr, no eigenvalue route"
                       : "ok";
  for (int k = 0; k < kInputs; ++k) {
    ParameterSensitivity row;
    row.parameter = model_input_name(k);
    row.value = x[k];
    if (st.value) row.d_static = st.derivative[static_cast<std::size_t>(k)];
    row.elasticity_static = st.elasticity(x, k);
    if (critical && critical->d_da.real() != 0.0) {
      const double da = -critical->derivative[static_cast<std::size_t>(k)].real() / critical->d_da.real();
      row.elasticity_static_eigen = x[k] / *st.value * da;
    }
    row.elasticity_eq18 = e18.elasticity(x, k);
    row.elasticity_eq23 = e23.elasticity(x, k);
    row.elasticity_eq29 = e29.elasticity(x, k);
    row.d_sigma = sigma.derivative[static_cast<std::size_t>(k)].real();
    r.rows.push_back(row);
  }
  return r;
}

}  // namespace liftdyn
