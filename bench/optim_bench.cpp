// Benchmarks of the optimisation and study layer: the bracketing static criterion over a grid,
// optimize-hd, and the coefficient search b10..b14 (the 1000 x 1000 (H, d) grid on 1 and 2 threads is in
// thread_scaling_bench.cpp).
// Run: build/bench/optim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/hd_design.hpp"

namespace {

liftdyn::LiftParameters lift(const char* name) { return liftdyn::bundled_lift_table().find(name).parameters; }

// For comparison: the bracketing search a_cr_static() on a 100 x 100 grid (1e4 designs; x 100 for 1e6).
void BM_BracketingStatic100x100(benchmark::State& state) {
  const liftdyn::LiftParameters p = lift("ShuiKou");
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) {
      for (int j = 0; j < 100; ++j) {
        sum += liftdyn::a_cr_static(liftdyn::hd_lift(p, 120.0 + 0.8 * i, 0.032 + 0.00048 * j)).a_cr;
      }
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_BracketingStatic100x100)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OptimizeHd(benchmark::State& state) {
  const liftdyn::LiftParameters p = lift("ShuiKou");
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::optimize_hd(p).exact.a_min);
}
BENCHMARK(BM_OptimizeHd)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CoeffMin(benchmark::State& state) {
  const liftdyn::LiftParameters p = lift("GouPitan2");
  liftdyn::CoefficientSearchOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::minimize_coefficients(p, options).back().min);
}
BENCHMARK(BM_CoeffMin)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
