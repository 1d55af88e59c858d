// Benchmarks of the time domain, GouPitan2 of the bundled data with its damping: the time-domain
// bisection for a_cr to 1 mm with each integrator (paper 1, Sec. 4: 500 s runs from alpha0 = 0.24 deg,
// theta0 = 0.2 deg), and one 500 s run at a0 per integrator. bench/scipy_time_bisection.py times the
// same RK45 bisection with scipy.integrate.solve_ivp.
#include <benchmark/benchmark.h>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/divergence.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace {

const liftdyn::LiftParameters& goupitan() {
  static const liftdyn::LiftParameters p = liftdyn::bundled_lift_table().find("GouPitan2").parameters;
  return p;
}

void BM_TimeBisection(benchmark::State& state) {
  liftdyn::TimeCriticalDistanceOptions options;
  options.bisection.integrator.kind = static_cast<liftdyn::IntegratorKind>(state.range(0));
  int runs = 0;
  for (auto _ : state) {
    const liftdyn::CriticalDistance c = liftdyn::a_cr_time(goupitan(), options);
    runs = c.evaluations;
    benchmark::DoNotOptimize(c);
  }
  state.counters["runs"] = runs;
  state.SetLabel(enum_name(options.bisection.integrator.kind));
}
BENCHMARK(BM_TimeBisection)
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kRk45))
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kExact))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TimeBisection)
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kCvode))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Run500s(benchmark::State& state) {
  const liftdyn::StateMatrix A = liftdyn::state_matrix(goupitan(), goupitan().a0);
  liftdyn::IntegratorOptions options;
  options.kind = static_cast<liftdyn::IntegratorKind>(state.range(0));
  const liftdyn::DivergenceRule rule;
  for (auto _ : state) {
    const liftdyn::DivergenceRun run =
        liftdyn::classify_run(A, liftdyn::paper_initial_state(), rule, options);
    benchmark::DoNotOptimize(run);
  }
  state.SetLabel(enum_name(options.kind));
}
BENCHMARK(BM_Run500s)
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kRk45))
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kCvode))
    ->Arg(static_cast<int>(liftdyn::IntegratorKind::kExact))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
