// Benchmarks of the stability core: assembling A and deciding stability from its eigenvalues for one design,
// and the critical distance by the static and the eigenvalue criteria (GouPitan2 of the bundled data).
#include <benchmark/benchmark.h>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace {

const liftdyn::LiftParameters& goupitan() {
  static const liftdyn::LiftParameters p = liftdyn::bundled_lift_table().find("GouPitan2").parameters;
  return p;
}

void BM_AssembleAndDecide(benchmark::State& state) {
  const liftdyn::LiftParameters& p = goupitan();
  double a = p.a0;
  for (auto _ : state) {
    const liftdyn::StateMatrix A = liftdyn::state_matrix(p, a);
    const liftdyn::Verdict v = liftdyn::spectral_verdict(A);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_AssembleAndDecide);

void BM_EigenvaluesOnly(benchmark::State& state) {
  const liftdyn::StateMatrix A = liftdyn::state_matrix(goupitan(), goupitan().a0);
  for (auto _ : state) {
    liftdyn::ComplexStateVector lambda = liftdyn::eigenvalues(A);
    benchmark::DoNotOptimize(lambda);
  }
}
BENCHMARK(BM_EigenvaluesOnly);

void BM_FullStabilityReport(benchmark::State& state) {
  const liftdyn::StateMatrix A = liftdyn::state_matrix(goupitan(), goupitan().a0);
  for (auto _ : state) {
    liftdyn::StabilityReport report = liftdyn::analyze_stability(A);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_FullStabilityReport);

void BM_CriticalDistanceStatic(benchmark::State& state) {
  for (auto _ : state) {
    liftdyn::CriticalDistance c = liftdyn::a_cr_static(goupitan());
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_CriticalDistanceStatic);

void BM_CriticalDistanceEigen(benchmark::State& state) {
  for (auto _ : state) {
    liftdyn::CriticalDistance c = liftdyn::a_cr_eigen(goupitan());
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_CriticalDistanceEigen);

}  // namespace

BENCHMARK_MAIN();
