// The C++ side of the Python benchmarks (bench/python_overhead.py runs this program and the same calls
// from Python side by side): exactly the work each binding does for one call, so the difference of the
// medians is the cost of crossing from Python. GouPitan2 of the bundled data at a = a0.
#include <benchmark/benchmark.h>

#include "liftdyn/liftdyn.hpp"

namespace {

const liftdyn::LiftParameters& goupitan() {
  static const liftdyn::LiftParameters p = liftdyn::bundled_lift_table().find("GouPitan2").parameters;
  return p;
}

// liftdyn.state_matrix(p, a): the 14 x 14 matrix of Eq. (14).
void BM_PyStateMatrix(benchmark::State& state) {
  const liftdyn::LiftParameters& p = goupitan();
  for (auto _ : state) {
    liftdyn::StateMatrix A = liftdyn::state_matrix(p, p.a0);
    benchmark::DoNotOptimize(A);
  }
}
BENCHMARK(BM_PyStateMatrix);

// liftdyn.stability(p, a): M, D, S, A, the stability report and the modal table.
void BM_PyStability(benchmark::State& state) {
  const liftdyn::LiftParameters& p = goupitan();
  for (auto _ : state) {
    const liftdyn::SecondOrderSystem system = liftdyn::assemble_second_order(p, p.a0);
    const liftdyn::StateMatrix A = liftdyn::state_matrix(system);
    liftdyn::StabilityReport report = liftdyn::analyze_stability(A);
    std::vector<liftdyn::Mode> modes = liftdyn::modal_table(A, system.M.diagonal());
    benchmark::DoNotOptimize(report);
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_PyStability);

// liftdyn.a_cr_static(p) for one design.
void BM_PyACrStatic(benchmark::State& state) {
  for (auto _ : state) {
    liftdyn::CriticalDistance c = liftdyn::a_cr_static(goupitan());
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_PyACrStatic);

}  // namespace

BENCHMARK_MAIN();
