#include "liftdyn/shiplift/sensitivity.hpp"

#include <gtest/gtest.h>

#include <complex>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// Central difference of f(p with input k scaled by 1 +- h).
template <class F>
double central_difference(const LiftParameters& p, int k, double h, F&& f) {
  ModelInputs<double> up = model_inputs(p), down = up;
  const double step = h * up[k];
  up[k] += step;
  down[k] -= step;
  return (f(with_model_inputs(p, up)) - f(with_model_inputs(p, down))) / (2.0 * step);
}

/// |a - b| <= rel * scale, scale the largest derivative of the gradient (a zero derivative is exact).
::testing::AssertionResult Close(double a, double b, double rel, double scale) {
  if (std::abs(a - b) <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a << " vs " << b << ", difference " << std::abs(a - b) << " > " << rel * scale;
}

double largest(const std::array<double, kNumModelInputs>& g, const ModelInputs<double>& x) {
  double m = 0.0;
  for (int k = 0; k < kNumModelInputs; ++k) m = std::max(m, std::abs(g[static_cast<std::size_t>(k)] * x[k]));
  return m;
}

TEST(Sensitivity, StaticGradientMatchesClosedFormFiniteDifferencesAndComplexStep) {
  for (const auto& record : test::bundled_lifts().lifts) {
    const LiftParameters& p = record.parameters;
    SCOPED_TRACE(p.name);
    const ModelInputs<double> x = model_inputs(p);
    for (const ModelVariant v : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      const DistanceGradient g = static_distance_gradient(p, v);
      ASSERT_TRUE(g.value);
      EXPECT_TRUE(test::RelNear(*g.value, a_cr_static(p).a_cr, 1e-12));
      // Closed form: a_cr^2 = (2 Cs / K) (1 + K R^2 / ((2 + t1) C)), differentiated by dual numbers.
      ModelInputs<numerics::Dual<kNumModelInputs>> xd;
      for (int k = 0; k < kNumModelInputs; ++k) xd[k] = numerics::Dual<kNumModelInputs>::variable(x[k], k);
      const auto closed = numerics::sqrt(static_critical_distance_squared(xd));
      const double scale = largest(g.derivative, x);
      for (int k = 0; k < kNumModelInputs; ++k) {
        SCOPED_TRACE(model_input_name(k));
        const double d = g.derivative[static_cast<std::size_t>(k)];
        EXPECT_TRUE(Close(d * x[k], closed.d[static_cast<std::size_t>(k)] * x[k], 1e-9, scale));
        // Central differences of the bracketing search (an independent route to a_cr), h = 1e-5.
        const double fd = central_difference(p, k, 1e-5, [&](const LiftParameters& q) {
          CriticalDistanceOptions o;
          o.variant = v;
          return a_cr_static_search(q, o).a_cr;
        });
        EXPECT_TRUE(Close(d * x[k], fd * x[k], 1e-7, scale));
      }
    }
  }
  // Complex step on det S (analytic in every input): d det S(a) / dK = Im det S(K + i h) / h.
  const LiftParameters p = test::goupitan();
  const ModelInputs<double> x = model_inputs(p);
  ModelInputs<std::complex<double>> xc = convert_inputs<std::complex<double>>(x);
  const double h = 1e-20 * x.K;
  xc.K += std::complex<double>(0.0, h);
  const double a = 20.0;
  const double complex_step =
      numerics::determinant(assemble_model(xc, std::complex<double>(a), ModelVariant::kEq12).S).imag() / h;
  ModelInputs<numerics::Dual<1>> x1 = convert_inputs<numerics::Dual<1>>(x);
  x1.K.d[0] = 1.0;
  const double dual =
      numerics::determinant(assemble_model(x1, numerics::Dual<1>(a), ModelVariant::kEq12).S).d[0];
  EXPECT_TRUE(test::RelNear(dual, complex_step, 1e-12));
}

TEST(Sensitivity, LongDoubleAssemblyConfirmsTheDoubleDeterminants) {
  const ModelInputs<double> x = model_inputs(test::goupitan());
  const auto xl = convert_inputs<long double>(x);
  for (double a : {0.0, 10.0, 18.0, 30.0}) {
    const long double ext =
        numerics::determinant(assemble_model(xl, static_cast<long double>(a), ModelVariant::kEq12).S);
    const double dbl = numerics::determinant(assemble_model(x, a, ModelVariant::kEq12).S);
    const auto q = stiffness_determinant_coefficients(xl);
    EXPECT_NEAR(static_cast<double>((ext - (q.c0 + q.c2 * a * a)) / q.c0), 0.0, 1e-15) << a;
    EXPECT_NEAR(static_cast<double>((dbl - ext) / q.c0), 0.0, 1e-11) << a;
  }
}

TEST(Sensitivity, PrintedFormulaGradientsMatchFiniteDifferences) {
  const LiftParameters p = test::goupitan();
  const ModelInputs<double> x = model_inputs(p);
  const std::pair<DistanceGradient, double (*)(const LiftParameters&)> cases[] = {
      {eq18_gradient(p), [](const LiftParameters& q) { return *a_cr_eq18(q); }},
      {eq23_gradient(p), [](const LiftParameters& q) { return *a_prime_eq23(q); }},
      {eq29_gradient(p), [](const LiftParameters& q) { return a_dprime_eq29(q); }}};
  for (const auto& [g, f] : cases) {
    ASSERT_TRUE(g.value);
    EXPECT_TRUE(test::RelNear(*g.value, f(p), 1e-13));
    const double scale = largest(g.derivative, x);
    for (int k = 0; k < kNumModelInputs; ++k) {
      SCOPED_TRACE(model_input_name(k));
      const double fd = central_difference(p, k, 1e-5, f);
      EXPECT_TRUE(Close(g.derivative[static_cast<std::size_t>(k)] * x[k], fd * x[k], 1e-7, scale));
    }
  }
  // Eq. (29): elasticities 1/2 for Cs and -1/2 for K exactly; J3, Js, h, L cancel out of Eq. (18).
  EXPECT_NEAR(*eq29_gradient(p).elasticity(x, model_input_index("Cs")), 0.5, 1e-15);
  EXPECT_NEAR(*eq29_gradient(p).elasticity(x, model_input_index("K")), -0.5, 1e-15);
  for (const char* name : {"J3", "Js", "h", "L"})
    EXPECT_NEAR(*eq18_gradient(p).elasticity(x, model_input_index(name)), 0.0, 1e-12);
}

TEST(Sensitivity, EigenvalueDerivativesMatchFiniteDifferencesAndTheStaticRoute) {
  const LiftParameters p = test::goupitan();
  const ModelInputs<double> x = model_inputs(p);
  const double a = p.a0;
  const EigenvalueGradient g = abscissa_eigenvalue_gradient(p, a);
  EXPECT_NEAR(g.lambda.real(), spectral_abscissa(eigenvalues(state_matrix(p, a))), 1e-9 * std::abs(g.lambda));
  double scale = 0.0;
  for (int k = 0; k < kNumModelInputs; ++k)
    scale = std::max(scale, std::abs(g.derivative[static_cast<std::size_t>(k)].real() * x[k]));
  for (int k = 0; k < kNumModelInputs; ++k) {
    SCOPED_TRACE(model_input_name(k));
    const double fd = central_difference(p, k, 1e-6, [&](const LiftParameters& q) {
      return spectral_abscissa(eigenvalues(state_matrix(q, a)));
    });
    EXPECT_TRUE(Close(g.derivative[static_cast<std::size_t>(k)].real() * x[k], fd * x[k], 1e-6, scale));
  }
  // At a_cr the critical eigenvalue is 0; -(d lambda / dp) / (d lambda / da) is d a_cr / dp again.
  const SensitivityReport r = sensitivity_report(p, std::nullopt);
  EXPECT_EQ(r.status, "ok");
  ASSERT_EQ(r.rows.size(), 18u);
  for (const ParameterSensitivity& row : r.rows) {
    SCOPED_TRACE(row.parameter);
    ASSERT_TRUE(row.elasticity_static && row.elasticity_static_eigen);
    EXPECT_NEAR(*row.elasticity_static_eigen, *row.elasticity_static, 1e-7);
  }
  // Closed form of the model's elasticities with X = K R^2 / ((2 + t1) C): Cs 1/2, K -1/(2(1+X)), R X/(1+X).
  const double X = p.K * p.R * p.R / ((2 + p.t1) * p.C);
  EXPECT_NEAR(*r.rows[static_cast<std::size_t>(model_input_index("Cs"))].elasticity_static, 0.5, 1e-12);
  EXPECT_NEAR(*r.rows[static_cast<std::size_t>(model_input_index("K"))].elasticity_static, -0.5 / (1 + X),
              1e-12);
  EXPECT_NEAR(*r.rows[static_cast<std::size_t>(model_input_index("R"))].elasticity_static, X / (1 + X),
              1e-12);
  EXPECT_NEAR(*r.rows[static_cast<std::size_t>(model_input_index("t2"))].elasticity_static, 0.0, 1e-12);
}

TEST(Sensitivity, UndampedAndInvalidInputs) {
  const SensitivityReport r = sensitivity_report(test::goupitan().undamped(), 20.0);
  EXPECT_NE(r.status.find("undamped"), std::string::npos);
  EXPECT_FALSE(r.rows[0].elasticity_static_eigen);
  EXPECT_TRUE(r.rows[0].elasticity_static);
  EXPECT_THROW(abscissa_eigenvalue_gradient(test::goupitan(), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
