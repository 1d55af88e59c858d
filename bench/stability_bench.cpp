// Benchmarks of the stability core: assembling A and deciding stability from its eigenvalues for one design,
// and the critical distance by the static and the eigenvalue criteria (GouPitan2 of the bundled data).
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/numerics/fixed_schur.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/energy_verdict.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/verdict_screen.hpp"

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

// The certified verdict of a design from its parameters as the many-design paths ask it: model_verdict()
// (validation, the energy verdict of energy_verdict.hpp, the spectral path only where that does not decide).
void BM_ModelVerdict(benchmark::State& state) {
  const liftdyn::LiftParameters& p = goupitan();
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::model_verdict(p, p.a0));
}
BENCHMARK(BM_ModelVerdict);

// The energy verdict alone: the assembly in BoundedReal arithmetic, the symmetric form, the certified
// Cholesky of S' and the pervasiveness test.
void BM_EnergyVerdict(benchmark::State& state) {
  const liftdyn::ModelInputs<double> x = liftdyn::model_inputs(goupitan());
  for (auto _ : state)
    benchmark::DoNotOptimize(liftdyn::energy_verdict(x, x.a0, liftdyn::ModelVariant::kEq12));
}
BENCHMARK(BM_EnergyVerdict);

// The same verdict without the screen of verdict_screen.hpp: bounded_spectrum() (Eigen's RealSchur).
void BM_AssembleAndDecideWithoutScreen(benchmark::State& state) {
  const liftdyn::LiftParameters& p = goupitan();
  for (auto _ : state) {
    const liftdyn::BoundedSpectrum s = liftdyn::bounded_spectrum(liftdyn::state_matrix(p, p.a0));
    const liftdyn::Verdict v = liftdyn::spectral_verdict(s.eigenvalues, s.error_bounds);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_AssembleAndDecideWithoutScreen);

// The parts: assembling A, balancing it, and the real Schur form of the balanced matrix by Eigen and by
// numerics/fixed_schur.hpp.
void BM_AssembleOnly(benchmark::State& state) {
  for (auto _ : state) {
    liftdyn::StateMatrix A = liftdyn::state_matrix(goupitan(), goupitan().a0);
    benchmark::DoNotOptimize(A);
  }
}
BENCHMARK(BM_AssembleOnly);

void BM_Balance(benchmark::State& state) {
  const liftdyn::StateMatrix A = liftdyn::state_matrix(goupitan(), goupitan().a0);
  for (auto _ : state) {
    liftdyn::StateMatrix B = liftdyn::balance(A);
    benchmark::DoNotOptimize(B);
  }
}
BENCHMARK(BM_Balance);

void BM_SchurEigen(benchmark::State& state) {
  const liftdyn::StateMatrix B = liftdyn::balance(liftdyn::state_matrix(goupitan(), goupitan().a0));
  for (auto _ : state) {
    const Eigen::RealSchur<liftdyn::StateMatrix> schur(B, /*computeU=*/false);
    benchmark::DoNotOptimize(schur.matrixT().data());
  }
}
BENCHMARK(BM_SchurEigen);

void BM_SchurFixed(benchmark::State& state) {
  const liftdyn::StateMatrix B = liftdyn::balance(liftdyn::state_matrix(goupitan(), goupitan().a0));
  for (auto _ : state) {
    liftdyn::StateMatrix T = B;
    benchmark::DoNotOptimize(liftdyn::numerics::real_schur_form<liftdyn::kNumStates>(T));
    benchmark::DoNotOptimize(T.data());
  }
}
BENCHMARK(BM_SchurFixed);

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
