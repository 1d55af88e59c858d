// Benchmarks of the crane module (targets): one optimal solve by shooting (<= 100 us), by the
// exact propagator (<= 20 us), and a 100 x 100 robustness grid (< 1 s): 100 rope lengths from 5 to
// 15 m, each planned once, times 100 rope-length errors from -20 % to +20 %.
#include <benchmark/benchmark.h>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"

namespace {

using namespace liftdyn::crane;

const Pendulum kPendulum{7.0};
constexpr double kSpeed = 1.05;

void BM_OptimalShooting(benchmark::State& state) {
  const double T = kPendulum.period();
  for (auto _ : state) benchmark::DoNotOptimize(solve_optimal_shooting(kPendulum, Task::kBrake, kSpeed, T));
}
BENCHMARK(BM_OptimalShooting)->Unit(benchmark::kMicrosecond);

void BM_OptimalExact(benchmark::State& state) {
  const double T = kPendulum.period();
  for (auto _ : state) benchmark::DoNotOptimize(solve_optimal_exact(kPendulum, Task::kBrake, kSpeed, T));
}
BENCHMARK(BM_OptimalExact)->Unit(benchmark::kMicrosecond);

void BM_IntegrationConstants(benchmark::State& state) {
  const double T = kPendulum.period();
  for (auto _ : state) benchmark::DoNotOptimize(integration_constants(kPendulum, Task::kBrake, kSpeed, T));
}
BENCHMARK(BM_IntegrationConstants)->Unit(benchmark::kMicrosecond);

void BM_OptimalCost(benchmark::State& state) {
  const OptimalSolution s = solve_optimal_exact(kPendulum, Task::kBrake, kSpeed, kPendulum.period());
  for (auto _ : state) benchmark::DoNotOptimize(optimal_cost(s));
}
BENCHMARK(BM_OptimalCost)->Unit(benchmark::kMicrosecond);

// state.range(0) indexes kAllMethods.
void BM_RobustnessGrid(benchmark::State& state) {
  const Method method = kAllMethods[state.range(0)];
  state.SetLabel(liftdyn::enum_name(method));
  constexpr int kLengths = 100;
  constexpr int kErrors = 100;
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < kLengths; ++i) {
      ManoeuvreRequest request;
      request.method = method;
      request.pendulum.L = 5.0 + 10.0 * i / (kLengths - 1);
      request.V = kSpeed;
      request.T = request.pendulum.period();
      const Manoeuvre m = plan_manoeuvre(request);
      for (int j = 0; j < kErrors; ++j) sum += residual_sway(m, -0.2 + 0.4 * j / (kErrors - 1));
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_RobustnessGrid)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
