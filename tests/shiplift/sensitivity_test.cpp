#include "liftdyn/shiplift/sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <sstream>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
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

/// Designs nobody tuned to: H03 (S(a_cr) has an exactly zero last pivot in double), X08 (gamma2 = 0),
/// X16 (gamma1 = gamma2 = 0: a second eigenvalue within 1e-7 of the critical one at a_cr), X28
/// (gamma1 = gamma3 = 0). SI units, columns as in data/ship_lifts.csv.
std::vector<LiftParameters> review_designs() {
  std::istringstream in(
      "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3\n"
      "H03,9.5231,48.844,3.082,2.686583e+06,2.511111e+06,1.325576e+07,1.282258e+07,6.716051e+08,"
      "1.527152e+08,9.721778e+08,4.337809e+07,1.075635e+09,1.79101,3.3352,7.0739,1.553851e+07,"
      "3.943469e+07,6.106753e+05\n");
  std::vector<LiftParameters> designs = {parse_lift_table(in, "review designs").lifts.front().parameters};
  for (const LiftRecord& record : test::partly_damped_designs().lifts) designs.push_back(record.parameters);
  return designs;
}

/// `count` designs: every input of GouPitan2 times a factor log-uniform on [0.3, 3], each gamma set to
/// 0 with probability 1/2 (so about one in eight undamped), from a counter-based stream of seed 19.
std::vector<LiftParameters> random_designs(int count) {
  const numerics::CounterRng rng(19);
  const ModelInputs<double> base = model_inputs(test::goupitan());
  std::vector<LiftParameters> designs;
  for (int i = 0; i < count; ++i) {
    ModelInputs<double> x = base;
    const auto index = static_cast<std::uint64_t>(i);
    for (int k = 0; k < kNumModelInputs; ++k) x[k] *= 0.3 * std::pow(10.0, rng.uniform(index, k));
    for (double* gamma : {&x.gamma1, &x.gamma2, &x.gamma3}) {
      if (rng.uniform(index, static_cast<std::uint32_t>(kNumModelInputs + (gamma - &x.gamma1))) < 0.5)
        *gamma = 0.0;
    }
    LiftParameters p = with_model_inputs(test::goupitan(), x);
    p.name = "random" + std::to_string(i);
    designs.push_back(p);
  }
  return designs;
}

/// The closed form a_cr = sqrt(2 Cs / K + 2 Cs R^2 / ((2 + t1) C)) in double (static_criterion.hpp).
double closed_form_a_cr(const LiftParameters& q) {
  return std::sqrt(static_critical_distance_squared(model_inputs(q)));
}

/// Both elasticity columns of `liftdyn sensitivity` against central differences (h = 1e-5) of the closed
/// form, to 1e-6, in both model variants; an input that is 0 has elasticity 0. An undamped design has no
/// eigenvalue route, every other one must have it.
void expect_elasticities_match_central_differences(const LiftParameters& p) {
  SCOPED_TRACE(p.name);
  const ModelInputs<double> x = model_inputs(p);
  const double a_cr = closed_form_a_cr(p);
  const bool damped = p.gamma1 > 0.0 || p.gamma2 > 0.0 || p.gamma3 > 0.0;
  for (const ModelVariant v : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
    const SensitivityReport r = sensitivity_report(p, std::nullopt, v);
    ASSERT_TRUE(r.a_cr_static);
    EXPECT_TRUE(test::RelNear(*r.a_cr_static, a_cr, 1e-12));
    EXPECT_EQ(r.status, damped ? "ok" : "undamped: lambda = 0 is double at a_cr, no eigenvalue route");
    for (int k = 0; k < kNumModelInputs; ++k) {
      const ParameterSensitivity& row = r.rows[static_cast<std::size_t>(k)];
      SCOPED_TRACE(row.parameter);
      const double expected =
          x[k] == 0.0 ? 0.0 : x[k] / a_cr * central_difference(p, k, 1e-5, closed_form_a_cr);
      ASSERT_TRUE(row.elasticity_static);
      EXPECT_NEAR(*row.elasticity_static, expected, 1e-6);
      ASSERT_EQ(row.elasticity_static_eigen.has_value(), damped);
      if (damped) {
        EXPECT_NEAR(*row.elasticity_static_eigen, expected, 1e-6);
      }
    }
  }
}

TEST(Sensitivity, BothElasticityColumnsMatchCentralDifferencesOfTheClosedForm) {
  for (const LiftParameters& p : review_designs()) expect_elasticities_match_central_differences(p);
  for (const LiftRecord& record : test::bundled_lifts().lifts)
    expect_elasticities_match_central_differences(record.parameters);
  int undamped = 0, partly_damped = 0;
  for (const LiftParameters& p : random_designs(32)) {
    const int zeros = (p.gamma1 == 0.0) + (p.gamma2 == 0.0) + (p.gamma3 == 0.0);
    undamped += zeros == 3;
    partly_damped += zeros == 1 || zeros == 2;
    expect_elasticities_match_central_differences(p);
  }
  EXPECT_GE(undamped, 1);  // the stream covers every kind of design
  EXPECT_GE(partly_damped, 10);
}

TEST(Sensitivity, StiffLiftKeepsItsGradients) {
  // Every mass, inertia, stiffness and damping x 1e50 (a unit of force 1e50 N): A, a_cr and every
  // elasticity are GouPitan2's, every entry of S is in range, det S (about 1e430) is not.
  LiftParameters p = test::goupitan();
  for (double* force :
       {&p.m1, &p.m2, &p.J1, &p.J2, &p.J3, &p.Js, &p.Cs, &p.K, &p.C, &p.gamma1, &p.gamma2, &p.gamma3})
    *force *= 1e50;
  p.name = "GouPitan2 in units of 1e50 N";
  expect_elasticities_match_central_differences(p);
  // K x 1e60 alone: K R^2 / C = 9e58, so det S keeps no digit in double (the closed form still has
  // a_cr = 2.6 m). The status says so instead of printing derivatives of rounding errors.
  LiftParameters q = test::goupitan();
  q.K *= 1e60;
  const SensitivityReport r = sensitivity_report(q, std::nullopt);
  EXPECT_FALSE(r.a_cr_static);
  EXPECT_EQ(r.status, "static: det S(a) keeps no digit in double at these stiffnesses, no derivatives");
  EXPECT_FALSE(r.rows[0].elasticity_static || r.rows[0].elasticity_static_eigen);
}

TEST(Sensitivity, CriticalEigenvalueDerivativeMatchesTheCharacteristicDeterminant) {
  // At a_cr the eigensolver of A sees X16's critical eigenvalue and its neighbour as one complex pair
  // (-3.6e-9 +- 5.8e-8 i): no eigenvector of A separates them, the null vectors of S do. Independent
  // check without eigenvectors: P(lambda, a) = det(M lambda^2 + D lambda + S(a)) has P(0, a_cr) = 0, so
  // d lambda / da = -P_a / P_lambda, with P_a and P_lambda = d det(S + lambda D) / d lambda at lambda = 0
  // from one dual determinant.
  std::vector<LiftParameters> designs = review_designs();
  designs.push_back(test::goupitan());
  for (const LiftParameters& p : designs) {
    SCOPED_TRACE(p.name);
    const std::optional<EigenvalueGradient> g = critical_eigenvalue_gradient(p);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->lambda, 0.0);
    using D2 = numerics::Dual<2>;
    const auto x = convert_inputs<D2>(model_inputs(p));
    const auto s = assemble_model(x, D2::variable(closed_form_a_cr(p), 0), ModelVariant::kEq12);
    DofArray<D2> pencil = s.S;
    for (std::size_t i = 0; i < pencil.size(); ++i)
      for (std::size_t j = 0; j < pencil.size(); ++j) pencil[i][j] += D2::variable(0.0, 1) * s.D[i][j];
    const D2 det = numerics::determinant(pencil);
    EXPECT_TRUE(test::RelNear(g->d_da.real(), -det.d[0] / det.d[1], 1e-7)) << g->d_da;
    EXPECT_EQ(g->d_da.imag(), 0.0);
    EXPECT_FALSE(critical_eigenvalue_gradient(p.undamped()));
  }
}

TEST(Sensitivity, UndampedAndInvalidInputs) {
  const SensitivityReport r = sensitivity_report(test::goupitan().undamped(), 20.0);
  EXPECT_NE(r.status.find("undamped"), std::string::npos);
  EXPECT_FALSE(r.rows[0].elasticity_static_eigen);
  EXPECT_TRUE(r.rows[0].elasticity_static);
  EXPECT_THROW(abscissa_eigenvalue_gradient(test::goupitan(), -1.0), std::invalid_argument);
  // K = 1e308 overflows the matrices at every a: the message of assemble_second_order(), as `stability`
  // gives it, not a spectral abscissa of 0 or a missing root.
  LiftParameters huge = test::goupitan();
  huge.K = 1e308;
  try {
    sensitivity_report(huge, std::nullopt);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a = 36.2 m makes the model matrices overflow (non-finite entries)");
  }
  // Without a root the status is a_cr_static()'s message.
  LiftParameters no_root = test::goupitan();
  no_root.t1 = 0.0;
  EXPECT_EQ(sensitivity_report(no_root, std::nullopt).status, a_cr_static(no_root).message);
}

// The field tables read the members of the report and of its rows, with their units.
TEST(Sensitivity, FieldTablesReadTheMembers) {
  const SensitivityReport r = sensitivity_report(test::goupitan(), std::nullopt);
  EXPECT_EQ(find_field<SensitivityReport>("a").get(r), FieldValue(r.a));
  EXPECT_EQ(find_field<SensitivityReport>("a_cr_static").get(r), FieldValue(*r.a_cr_static));
  EXPECT_EQ(find_field<SensitivityReport>("spectral_abscissa").get(r), FieldValue(r.spectral_abscissa));
  EXPECT_EQ(find_field<SensitivityReport>("status").get(r), FieldValue(r.status));
  EXPECT_STREQ(find_field<SensitivityReport>("spectral_abscissa").unit, "1/s");
  ASSERT_FALSE(r.rows.empty());
  const auto is_k = [](const ParameterSensitivity& s) { return s.parameter == "K"; };
  const ParameterSensitivity& k = *std::find_if(r.rows.begin(), r.rows.end(), is_k);
  EXPECT_EQ(find_field<ParameterSensitivity>("parameter").get(k), FieldValue(std::string("K")));
  EXPECT_EQ(find_field<ParameterSensitivity>("unit").get(k), FieldValue(std::string("N/m")));
  EXPECT_EQ(find_field<ParameterSensitivity>("value").get(k), FieldValue(k.value));
  EXPECT_EQ(find_field<ParameterSensitivity>("d_a_cr_static").get(k), FieldValue(*k.d_static));
  EXPECT_EQ(find_field<ParameterSensitivity>("elasticity_eq18").get(k), FieldValue(*k.elasticity_eq18));
  EXPECT_EQ(find_field<ParameterSensitivity>("elasticity_static").resolution, kElasticityResolution);
  EXPECT_STREQ(find_field<ParameterSensitivity>("d_sigma").unit, "1/s/unit");
  EXPECT_EQ(field_table<ParameterSensitivity>().size(), 10u);
}

}  // namespace
}  // namespace liftdyn
