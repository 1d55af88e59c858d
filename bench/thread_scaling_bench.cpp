// Thread scaling of every parallel path, each on 1 and 2 threads (wall time): the (H, d) grid, a
// parameter sweep, the design batches behind the vectorised Python calls, and Monte Carlo. Beside
// them, a loop of independent arithmetic with nothing shared, the machine's own limit for the ratio.
// bench/thread_scaling.py runs this program and prints the speed-ups against that limit and the
// target (>= 1.8x on 2 cores).
// Run: build-bench/bench/thread_scaling_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/design_batch.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace {

liftdyn::LiftParameters lift(const char* name) { return liftdyn::bundled_lift_table().find(name).parameters; }
int threads(const benchmark::State& state) { return static_cast<int>(state.range(0)); }

// The limit: 1e6 items of 50 dependent square roots each and one store, nothing shared.
void BM_IndependentArithmetic(benchmark::State& state) {
  std::vector<double> out(1'000'000);
  for (auto _ : state) {
    liftdyn::numerics::parallel_for(out.size(), threads(state), [&](std::size_t i) {
      double x = 1.0 + 1e-7 * static_cast<double>(i);
      for (int k = 0; k < 50; ++k) x = std::sqrt(x * 1.000001 + 0.5);
      out[i] = x;
    });
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_HdGrid1000x1000(benchmark::State& state) {
  const liftdyn::LiftParameters p = lift("ShuiKou");
  for (auto _ : state) {
    const liftdyn::HdGrid grid = liftdyn::evaluate_hd_grid(p, 1000, 1000, {}, threads(state));
    benchmark::DoNotOptimize(grid.exact.data());
  }
}

// Fig. 4's sweep of t2 with every column, the eigen critical distance included.
void BM_SweepT2(benchmark::State& state) {
  const liftdyn::LiftParameters p = lift("GouPitan2");
  liftdyn::SweepOptions o;
  o.parameter = "t2";
  o.from = 0.2;
  o.to = 6.0;
  o.steps = 20000;
  o.threads = threads(state);
  for (auto _ : state) benchmark::DoNotOptimize(liftdyn::run_sweep(p, o).data());
}

/// n designs: GouPitan2 with K, C, t2 and Cs scaled by 0.8..1.25 in a fixed pattern, as columns.
class DesignSet {
 public:
  explicit DesignSet(std::size_t n) : n_(n) {
    const liftdyn::LiftParameters base = lift("GouPitan2");
    for (std::size_t i = 0; i < n; ++i) {
      liftdyn::LiftParameters p = base;
      p.K *= 0.8 + 0.45 * static_cast<double>((i * 7) % 11) / 10.0;
      p.C *= 0.8 + 0.45 * static_cast<double>((i * 3) % 7) / 6.0;
      p.t2 *= 0.8 + 0.45 * static_cast<double>((i * 5) % 13) / 12.0;
      p.Cs *= 0.8 + 0.45 * static_cast<double>((i * 11) % 17) / 16.0;
      for (const char* f : {"K", "C", "t2", "Cs"}) values_[f].push_back(liftdyn::parameter_value(p, f));
    }
    for (const std::string& f : liftdyn::parameter_names()) {
      if (values_.count(f) == 0 && liftdyn::model_input_index(f.c_str()) >= 0) {
        constants_[f] = liftdyn::parameter_value(base, f);
      }
    }
  }
  liftdyn::DesignColumns columns() const {
    liftdyn::DesignColumns d;
    for (const auto& [field, v] : values_) d.add(field, {v.data(), sizeof(double), n_});
    for (const auto& [field, v] : constants_) d.add(field, {&v, 0, n_});
    return d;
  }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_;
  std::map<std::string, std::vector<double>> values_;
  std::map<std::string, double> constants_;
};

// The batch behind Python's stable(designs, a).
void BM_StableBatch(benchmark::State& state) {
  const DesignSet designs(200'000);
  const double a = 30.0;
  std::vector<liftdyn::TriState> out(designs.size());
  liftdyn::DesignBatchOptions batch;
  batch.threads = threads(state);
  for (auto _ : state) {
    liftdyn::stable_batch(designs.columns(), {&a, 0, designs.size()}, liftdyn::ModelVariant::kEq12, batch,
                          out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

// The batch behind Python's a_cr_eigen(designs).
void BM_AcrEigenBatch(benchmark::State& state) {
  const DesignSet designs(50'000);
  std::vector<double> a_cr(designs.size());
  std::vector<std::int8_t> status(designs.size());
  std::vector<std::int32_t> evaluations(designs.size());
  liftdyn::DesignBatchOptions batch;
  batch.threads = threads(state);
  for (auto _ : state) {
    liftdyn::a_cr_eigen_batch(designs.columns(), {}, batch, {a_cr.data(), status.data(), evaluations.data()});
    benchmark::DoNotOptimize(a_cr.data());
  }
}

liftdyn::UncertaintyProblem example_problem(liftdyn::UncertaintyCriterion criterion, std::uint64_t samples) {
  return liftdyn::make_uncertainty_problem(
      lift("GouPitan2"),
      liftdyn::read_uncertainty_spec(std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv"), criterion,
      liftdyn::ModelVariant::kEq12, samples, 1, 1.9);
}

void run_monte_carlo(benchmark::State& state, liftdyn::UncertaintyCriterion criterion,
                     std::uint64_t samples) {
  const liftdyn::UncertaintyProblem problem = example_problem(criterion, samples);
  for (auto _ : state) {
    const liftdyn::UncertaintyPartial partial = liftdyn::run_uncertainty_chunks(
        problem, 0, liftdyn::uncertainty_chunk_count(problem), threads(state));
    benchmark::DoNotOptimize(partial.chunks.data());
  }
}
void BM_MonteCarloStatic(benchmark::State& state) {
  run_monte_carlo(state, liftdyn::UncertaintyCriterion::kStatic, 4'000'000);
}
void BM_MonteCarloEigen(benchmark::State& state) {
  run_monte_carlo(state, liftdyn::UncertaintyCriterion::kEigen, 100'000);
}

}  // namespace

#define LIFTDYN_THREADS_BENCHMARK(name) \
  BENCHMARK(name)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()
LIFTDYN_THREADS_BENCHMARK(BM_IndependentArithmetic);
LIFTDYN_THREADS_BENCHMARK(BM_HdGrid1000x1000);
LIFTDYN_THREADS_BENCHMARK(BM_SweepT2);
LIFTDYN_THREADS_BENCHMARK(BM_StableBatch);
LIFTDYN_THREADS_BENCHMARK(BM_AcrEigenBatch);
LIFTDYN_THREADS_BENCHMARK(BM_MonteCarloStatic);
LIFTDYN_THREADS_BENCHMARK(BM_MonteCarloEigen);

BENCHMARK_MAIN();
