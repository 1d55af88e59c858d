#include "liftdyn/shiplift/reliability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using numerics::Distribution;
using numerics::normal_cdf;

UncertaintyProblem problem_of(std::vector<UncertainInput> inputs, double n_required) {
  return make_uncertainty_problem(test::goupitan(), std::move(inputs), UncertaintyCriterion::kStatic,
                                  ModelVariant::kEq12, 1, 1, n_required);
}

UncertaintyProblem example_problem(double n_required) {
  return problem_of(read_uncertainty_spec(LIFTDYN_DATA_DIR "/uncertainty_example.csv"), n_required);
}

ReliabilityOptions options(ReliabilityMethod method, std::uint64_t samples = 0, int threads = 1) {
  ReliabilityOptions o;
  o.method = method;
  o.samples = samples;
  o.seed = 5;
  o.threads = threads;
  return o;
}

bool inside(const ReliabilityResult& r, double p) {
  return r.pf_lower && r.pf_upper && *r.pf_lower <= p && p <= *r.pf_upper;
}

TEST(Reliability, OneNormalInputMatchesTheExactPfOfTheClosedForm) {
  // Only Cs uncertain: a_cr = sqrt(c Cs), so g <= 0 exactly when Cs >= (a0 / n)^2 / c.
  const double mu = 4.77e9, sd = 1.2e8, n = 1.9;
  const UncertaintyProblem problem = problem_of({{model_input_index("Cs"), Distribution::normal(mu, sd)}}, n);
  const ModelInputs<double> x = model_inputs(test::goupitan());
  const double c = static_critical_distance_squared(x) / x.Cs;
  const double beta = ((x.a0 / n) * (x.a0 / n) / c - mu) / sd;
  const ReliabilityResult form = run_reliability(problem, options(ReliabilityMethod::kForm));
  ASSERT_EQ(form.status, ReliabilityStatus::kOk) << form.message;
  EXPECT_NEAR(*form.beta, beta, 1e-8);
  EXPECT_NEAR(*form.pf / normal_cdf(-beta), 1.0, 1e-7);
  ASSERT_EQ(form.design_points.size(), 1u);
  EXPECT_NEAR(form.design_points[0].x[0], mu + beta * sd, 1e-6 * sd);
  EXPECT_NEAR(form.design_points[0].importance[0], 1.0, 1e-15);
  EXPECT_NEAR(form.design_points[0].a_cr, x.a0 / n, 1e-8);
  // One dimension: no curvature, SORM is FORM.
  const ReliabilityResult sorm = run_reliability(problem, options(ReliabilityMethod::kSorm));
  EXPECT_TRUE(sorm.curvatures.empty());
  EXPECT_NEAR(*sorm.pf_tvedt / *form.pf, 1.0, 1e-12);
}

TEST(Reliability, NormalA0AloneGivesTheLinearBeta) {
  const double mu = 36.2, sd = 0.8, n = 1.85;
  const UncertaintyProblem problem = problem_of({{model_input_index("a0"), Distribution::normal(mu, sd)}}, n);
  const double a_cr = std::sqrt(static_critical_distance_squared(model_inputs(test::goupitan())));
  const ReliabilityResult r = run_reliability(problem, options(ReliabilityMethod::kForm));
  EXPECT_NEAR(*r.beta, (mu - n * a_cr) / sd, 1e-9);
}

TEST(Reliability, AllMethodsAgreeOnTheExampleSpecAtPfOf1e3) {
  const UncertaintyProblem problem = example_problem(1.85);
  const ReliabilityResult form = run_reliability(problem, options(ReliabilityMethod::kForm));
  const ReliabilityResult sorm = run_reliability(problem, options(ReliabilityMethod::kSorm));
  const ReliabilityResult is = run_reliability(problem, options(ReliabilityMethod::kImportance, 4000, 2));
  const ReliabilityResult ss = run_reliability(problem, options(ReliabilityMethod::kSubset, 2000, 2));
  const ReliabilityResult mc = run_reliability(problem, options(ReliabilityMethod::kMonteCarlo, 200000, 2));
  for (const ReliabilityResult* r : {&form, &sorm, &is, &ss, &mc}) {
    ASSERT_EQ(r->status, ReliabilityStatus::kOk) << r->message;
    std::printf("%-12s pf %.5g [%s, %s] cov %s, %llu evaluations\n", enum_name(r->method), *r->pf,
                r->pf_lower ? std::to_string(*r->pf_lower).c_str() : "-",
                r->pf_upper ? std::to_string(*r->pf_upper).c_str() : "-",
                r->cov ? std::to_string(*r->cov).c_str() : "-",
                static_cast<unsigned long long>(r->model_evaluations));
  }
  EXPECT_GT(*form.pf, 1e-3);
  EXPECT_LT(*form.pf, 2e-3);
  EXPECT_TRUE(inside(is, *sorm.pf));
  EXPECT_TRUE(inside(mc, *sorm.pf));
  EXPECT_TRUE(inside(ss, *is.pf));
  EXPECT_TRUE(inside(mc, *is.pf));
  // The importance factors: K and Cs dominate a_cr = sqrt(2 Cs / K (1 + ...)); t2 does not enter the static
  // form.
  const ReliabilityDesignPoint& p = form.design_points[0];
  double sum = 0.0;
  for (double a : p.importance) sum += a;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(p.importance[6], 0.0);                    // t2
  EXPECT_GT(p.importance[1] + p.importance[2], 0.5);  // Cs, K
  EXPECT_NEAR(p.a_cr * 1.85, p.x[0], 1e-7);           // on g = 0: a0 = n a_cr
}

TEST(Reliability, MethodsAgreeAtPfOf1e6WithinTheirStatedUncertainty) {
  const UncertaintyProblem problem = example_problem(1.765);
  const ReliabilityResult sorm = run_reliability(problem, options(ReliabilityMethod::kSorm));
  const ReliabilityResult is = run_reliability(problem, options(ReliabilityMethod::kImportance, 20000, 2));
  const ReliabilityResult ss = run_reliability(problem, options(ReliabilityMethod::kSubset, 10000, 2));
  std::printf(
      "Pf ~ 1e-6: FORM %.5g SORM %.5g importance %.5g [%.5g, %.5g] subset %.5g [%.5g, %.5g] (%llu "
      "evaluations)\n",
      *sorm.pf_form, *sorm.pf, *is.pf, *is.pf_lower, *is.pf_upper, *ss.pf, *ss.pf_lower, *ss.pf_upper,
      static_cast<unsigned long long>(ss.model_evaluations));
  EXPECT_GT(*sorm.pf, 5e-7);
  EXPECT_LT(*sorm.pf, 2e-6);
  EXPECT_TRUE(inside(is, *sorm.pf));
  EXPECT_TRUE(inside(ss, *is.pf));
  EXPECT_LT(*ss.cov, 0.2);
  EXPECT_LT(ss.model_evaluations, 100000u);
}

TEST(Reliability, FormConvergesWhereTheMeritNoLongerResolvesItsDecrease) {
  // The six inputs the static criterion sees, a0 near the 1e-4 design: the line search used to reject
  // every step once |d| ~ 5e-8 (the merit's decrease below its rounding) and stop "not converged".
  std::vector<UncertainInput> inputs = example_problem(1.85).inputs;
  inputs.erase(inputs.begin() + 6, inputs.end());  // a0, Cs, K, C, R, t1
  inputs[0].distribution = Distribution::normal(36.927052, 0.025);
  const ReliabilityResult r = run_reliability(problem_of(inputs, 1.85), options(ReliabilityMethod::kForm));
  ASSERT_EQ(r.status, ReliabilityStatus::kOk) << r.message;
  EXPECT_NEAR(*r.beta, 3.71901680943, 1e-9);
}

TEST(Reliability, SamplingIsBitIdenticalForOneAndTwoThreads) {
  const UncertaintyProblem problem = example_problem(1.85);
  for (ReliabilityMethod m :
       {ReliabilityMethod::kImportance, ReliabilityMethod::kSubset, ReliabilityMethod::kMonteCarlo}) {
    const ReliabilityResult a = run_reliability(problem, options(m, 1000, 1));
    const ReliabilityResult b = run_reliability(problem, options(m, 1000, 2));
    EXPECT_EQ(*a.pf, *b.pf) << enum_name(m);
    EXPECT_EQ(*a.cov, *b.cov) << enum_name(m);
    EXPECT_EQ(a.model_evaluations, b.model_evaluations) << enum_name(m);
    EXPECT_EQ(a.message, b.message);
  }
}

TEST(Reliability, TinyPfIsResolvedByFormAndImportanceNotByMonteCarlo) {
  const UncertaintyProblem problem = example_problem(1.0);  // the lift unstable: Pf ~ 4e-146
  const ReliabilityResult sorm = run_reliability(problem, options(ReliabilityMethod::kSorm));
  ASSERT_EQ(sorm.status, ReliabilityStatus::kOk);
  EXPECT_GT(*sorm.beta, 20.0);
  const ReliabilityResult is = run_reliability(problem, options(ReliabilityMethod::kImportance, 4000));
  EXPECT_TRUE(inside(is, *sorm.pf)) << is.message;
  const ReliabilityResult mc = run_reliability(problem, options(ReliabilityMethod::kMonteCarlo, 1000));
  EXPECT_EQ(mc.status, ReliabilityStatus::kBelowResolution);
  EXPECT_FALSE(mc.pf);  // never 0
  EXPECT_FALSE(mc.beta);
  ASSERT_TRUE(mc.pf_upper);
  EXPECT_NE(mc.message.find("Pf < 0.00368"), std::string::npos) << mc.message;
  ReliabilityOptions few = options(ReliabilityMethod::kSubset, 100);
  const ReliabilityResult ss = run_reliability(problem, few);
  EXPECT_EQ(ss.status, ReliabilityStatus::kBelowResolution);
  EXPECT_FALSE(ss.pf);
  EXPECT_NE(ss.message.find("below about 1e-20"), std::string::npos) << ss.message;
}

TEST(Reliability, FailingEverywhereAndNotConverged) {
  // n = 10: a0 / a_cr ~ 2 everywhere, the margin is missed by every input.
  const ReliabilityResult mc =
      run_reliability(example_problem(10.0), options(ReliabilityMethod::kMonteCarlo, 100));
  EXPECT_EQ(mc.status, ReliabilityStatus::kAllFail);
  EXPECT_EQ(*mc.pf, 1.0);
  const ReliabilityResult form = run_reliability(example_problem(10.0), options(ReliabilityMethod::kForm));
  EXPECT_TRUE(form.status == ReliabilityStatus::kAllFail ||
              (form.status == ReliabilityStatus::kOk && *form.beta < -8.0))
      << form.message;
}

TEST(Reliability, DesignOfA0MeetsTheTargetAndIsCheckedByImportanceSampling) {
  const UncertaintyProblem problem = example_problem(1.85);
  const ReliabilityDesign d =
      reliability_design_a0(problem, 1e-5, options(ReliabilityMethod::kImportance, 4000));
  ASSERT_EQ(d.status, ReliabilityStatus::kOk) << d.message;
  EXPECT_GT(*d.a0, 36.2);  // Pf = 1.4e-3 at 36.2
  EXPECT_NEAR(*d.pf_form / 1e-5, 1.0, 1e-6);
  EXPECT_TRUE(d.check.pf_lower && *d.check.pf_lower <= 1.2e-5 && 0.8e-5 <= *d.check.pf_upper) << d.message;
  // Independently: the spec with a0's mean moved to the design gives FORM's Pf = 1e-5.
  std::vector<UncertainInput> inputs = problem.inputs;
  inputs[0].distribution = Distribution::normal(*d.a0, 0.025);
  const ReliabilityResult moved =
      run_reliability(problem_of(inputs, 1.85), options(ReliabilityMethod::kForm));
  EXPECT_NEAR(*moved.pf / 1e-5, 1.0, 1e-5);
  // A smaller target needs a larger a0.
  EXPECT_GT(*reliability_design_a0(problem, 1e-7, options(ReliabilityMethod::kImportance, 1000)).a0, *d.a0);
}

TEST(Reliability, TargetCovIsMetOrTheMessageSaysSo) {
  const UncertaintyProblem problem = example_problem(1.9);
  ReliabilityOptions o = options(ReliabilityMethod::kImportance, 200);
  o.target_cov = 0.02;
  const ReliabilityResult met = run_reliability(problem, o);
  EXPECT_LE(*met.cov, 0.02);
  EXPECT_EQ(met.message.find("not met"), std::string::npos) << met.message;
  o.method = ReliabilityMethod::kMonteCarlo;
  o.target_cov = 1e-6;
  o.max_samples = 1000;
  const ReliabilityResult short_of = run_reliability(problem, o);
  EXPECT_GT(*short_of.cov, 1e-6);
  EXPECT_NE(short_of.message.find("the target c.o.v. 1e-06 was not met within 1000 evaluations"),
            std::string::npos)
      << short_of.message;
}

TEST(Reliability, BadOptionsNameTheField) {
  const UncertaintyProblem problem = example_problem(1.85);
  auto message = [&](const ReliabilityOptions& o) {
    try {
      run_reliability(problem, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(options(ReliabilityMethod::kSubset, 105)).find("multiple of 10"), std::string::npos);
  EXPECT_NE(message(options(ReliabilityMethod::kImportance, 0)).find("samples"), std::string::npos);
  ReliabilityOptions o = options(ReliabilityMethod::kForm);
  o.max_design_points = 0;
  EXPECT_NE(message(o).find("design-points"), std::string::npos);
  EXPECT_THROW(reliability_design_a0(problem, 0.0, options(ReliabilityMethod::kImportance, 10)),
               std::invalid_argument);
  EXPECT_THROW(reliability_design_a0(problem, 0.7, options(ReliabilityMethod::kImportance, 10)),
               std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
