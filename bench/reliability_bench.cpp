// Benchmarks of the reliability analysis (docs/reliability-analysis.md, "Cost"): FORM with the static
// criterion per design (plain and with the multi-FORM restarts), subset simulation to Pf ~ 1e-6 on one
// core, and reliability-design of a0 and of (H, d), GouPitan2 with data/uncertainty_example.csv.
#include <benchmark/benchmark.h>

#include <vector>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/form.hpp"
#include "liftdyn/shiplift/limit_state.hpp"
#include "liftdyn/shiplift/reliability.hpp"
#include "liftdyn/shiplift/reliability_hd_design.hpp"

namespace {

liftdyn::UncertaintyProblem example(double n_required) {
  return liftdyn::make_uncertainty_problem(
      liftdyn::bundled_lift_table().find("GouPitan2").parameters,
      liftdyn::read_uncertainty_spec(std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv"),
      liftdyn::UncertaintyCriterion::kStatic, liftdyn::ModelVariant::kEq12, 1, 1, n_required);
}

/// 64 designs: the example spec with the mean of a0 moved by 0 .. 0.63 m (Pf 1.4e-3 .. 1e-5 at n = 1.85).
const std::vector<liftdyn::LiftLimitState>& designs() {
  static const std::vector<liftdyn::LiftLimitState> d = [] {
    std::vector<liftdyn::LiftLimitState> v;
    for (int k = 0; k < 64; ++k) {
      liftdyn::UncertaintyProblem p = example(1.85);
      p.inputs[0].distribution = liftdyn::numerics::Distribution::normal(36.2 + 0.01 * k, 0.025);
      v.emplace_back(p);
    }
    return v;
  }();
  return d;
}

void form_per_design(benchmark::State& state, int design_points) {
  liftdyn::numerics::FormOptions o;
  o.max_design_points = design_points;
  std::vector<liftdyn::numerics::StandardLimitState> g;
  for (const liftdyn::LiftLimitState& ls : designs()) g.push_back(ls.standard_limit_state());
  std::size_t j = 0;
  std::uint64_t evaluations = 0;
  for (auto _ : state) {
    const liftdyn::numerics::FormResult f = liftdyn::numerics::form(g[j++ & 63], o);
    evaluations += f.evaluations;
    benchmark::DoNotOptimize(f.points.data());
  }
  state.counters["evaluations"] =
      static_cast<double>(evaluations) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_FormStaticPlain(benchmark::State& state) { form_per_design(state, 1); }
BENCHMARK(BM_FormStaticPlain)->Unit(benchmark::kMicrosecond);

void BM_FormStaticMultiForm(benchmark::State& state) { form_per_design(state, 4); }
BENCHMARK(BM_FormStaticMultiForm)->Unit(benchmark::kMicrosecond);

/// The whole `reliability --method form --design-points 1` analysis of one design (limit state, FORM,
/// the design point in physical units).
void BM_RunReliabilityForm(benchmark::State& state) {
  const liftdyn::UncertaintyProblem problem = example(1.85);
  liftdyn::ReliabilityOptions o;
  o.max_design_points = 1;
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::run_reliability(problem, o).pf);
}
BENCHMARK(BM_RunReliabilityForm)->Unit(benchmark::kMicrosecond);

/// Subset simulation at n_required = 1.765 (Pf = 1.2e-6), one thread, N samples a level.
void BM_SubsetPf1e6OneThread(benchmark::State& state) {
  const liftdyn::UncertaintyProblem problem = example(1.765);
  liftdyn::ReliabilityOptions o;
  o.method = liftdyn::ReliabilityMethod::kSubset;
  o.samples = static_cast<std::uint64_t>(state.range(0));
  o.threads = 1;
  liftdyn::ReliabilityResult r;
  for (auto _ : state) {
    r = liftdyn::run_reliability(problem, o);
    ++o.seed;  // a new seed a run: the counters are of the last one
  }
  state.counters["pf"] = r.pf.value_or(0.0);
  state.counters["cov"] = r.cov.value_or(0.0);
  state.counters["evaluations"] = static_cast<double>(r.model_evaluations);
}
BENCHMARK(BM_SubsetPf1e6OneThread)->Arg(10000)->Arg(18000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReliabilityDesignA0(benchmark::State& state) {
  const liftdyn::UncertaintyProblem problem = example(1.85);
  liftdyn::ReliabilityOptions check;
  check.samples = 4000;
  check.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::reliability_design_a0(problem, 1e-6, check).a0);
}
BENCHMARK(BM_ReliabilityDesignA0)->Unit(benchmark::kMillisecond);

void BM_ReliabilityDesignHdRope(benchmark::State& state) {
  const liftdyn::UncertaintyProblem problem = example(1.85);
  liftdyn::ReliabilityOptions check;
  check.samples = 4000;
  check.threads = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        liftdyn::reliability_design_hd(problem, 1e-6, {}, check, liftdyn::HdCost::kRopeVolume).d);
  }
}
BENCHMARK(BM_ReliabilityDesignHdRope)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
