// Benchmarks of issue 13: the static criterion in closed form and the eigenvalue criterion from the static
// root (designs per second), the Monte Carlo of 1e7 samples on one thread, and the sensitivities of all 18
// inputs at one design (GouPitan2 of the bundled data, data/uncertainty_example.csv).
#include <benchmark/benchmark.h>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace {

const liftdyn::LiftParameters& goupitan() {
  static const liftdyn::LiftParameters p = liftdyn::bundled_lift_table().find("GouPitan2").parameters;
  return p;
}

const liftdyn::UncertaintyProblem& example(std::uint64_t samples) {
  static liftdyn::UncertaintyProblem problem = liftdyn::make_uncertainty_problem(
      goupitan(), liftdyn::read_uncertainty_spec(std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv"),
      liftdyn::UncertaintyCriterion::kStatic, liftdyn::ModelVariant::kEq12, samples, 1, 1.9);
  problem.samples = samples;
  return problem;
}

/// 1024 designs of the example spec, so the benchmark does not time one design over and over.
const std::vector<liftdyn::ModelInputs<double>>& designs() {
  static const std::vector<liftdyn::ModelInputs<double>> d = [] {
    std::vector<liftdyn::ModelInputs<double>> v;
    for (std::uint64_t j = 0; j < 1024; ++j) v.push_back(liftdyn::sample_inputs(example(1024), j));
    return v;
  }();
  return d;
}

void BM_StaticClosedForm(benchmark::State& state) {
  const auto& d = designs();
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(liftdyn::static_critical_distance(d[j++ & 1023]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_StaticClosedForm);

void BM_AcrStaticWithMessage(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::a_cr_static(goupitan()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AcrStaticWithMessage);

void BM_AcrStaticBracketingSearch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::a_cr_static_search(goupitan()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AcrStaticBracketingSearch);

void BM_AcrEigenFromStaticRoot(benchmark::State& state) {
  const auto& d = designs();
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(liftdyn::a_cr_eigen(liftdyn::with_model_inputs(goupitan(), d[j++ & 1023])));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AcrEigenFromStaticRoot);

void BM_AcrEigenBracketingSearch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::a_cr_eigen_search(goupitan()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AcrEigenBracketingSearch);

void BM_MonteCarlo1e7OneThread(benchmark::State& state) {
  const liftdyn::UncertaintyProblem& problem = example(10'000'000);
  for (auto _ : state) {
    const auto partial =
        liftdyn::run_uncertainty_chunks(problem, 0, liftdyn::uncertainty_chunk_count(problem), 1);
    benchmark::DoNotOptimize(liftdyn::summarize_uncertainty(problem, partial));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 10'000'000);
}
BENCHMARK(BM_MonteCarlo1e7OneThread)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Sensitivities18Inputs(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(liftdyn::static_distance_gradient(goupitan()));
    benchmark::DoNotOptimize(liftdyn::eq18_gradient(goupitan()));
    benchmark::DoNotOptimize(liftdyn::eq23_gradient(goupitan()));
    benchmark::DoNotOptimize(liftdyn::eq29_gradient(goupitan()));
  }
}
BENCHMARK(BM_Sensitivities18Inputs)->Unit(benchmark::kMicrosecond);

void BM_SensitivityReportWithEigenvalues(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::sensitivity_report(goupitan(), std::nullopt));
}
BENCHMARK(BM_SensitivityReportWithEigenvalues)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
