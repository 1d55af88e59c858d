// Benchmarks of the loads of the forced model (GouPitan2 of the bundled data at a0): the forced response to
// the bundled 4001-sample synthetic accelerogram (every output), a 1000-point frequency response with its
// H-infinity norm, and the stationary random response under Kanai-Tajimi ground acceleration. Targets:
// <= 1 ms, <= 2 ms, <= 0.2 ms. The model's assembly is inside each timed loop, as the commands do it.
#include <benchmark/benchmark.h>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/forced_response.hpp"
#include "liftdyn/shiplift/frequency_response.hpp"
#include "liftdyn/shiplift/random_response.hpp"
#include "liftdyn/shiplift/synthetic_accelerogram.hpp"

namespace {

const liftdyn::LiftParameters& goupitan() {
  static const liftdyn::LiftParameters p = liftdyn::bundled_lift_table().find("GouPitan2").parameters;
  return p;
}

liftdyn::StateSpaceModel model(liftdyn::LoadInput input) {
  return liftdyn::state_space(goupitan(), goupitan().a0, {input}, liftdyn::every_response_output());
}

void BM_ForcedResponse4000Samples(benchmark::State& state) {
  const liftdyn::LoadRecord record = liftdyn::synthetic_accelerogram({});
  for (auto _ : state) {
    const liftdyn::ForcedResponse r =
        liftdyn::forced_response(model(liftdyn::LoadInput::kGroundAcceleration), 0, record);
    benchmark::DoNotOptimize(r.peaks.data());
  }
}
BENCHMARK(BM_ForcedResponse4000Samples)->Unit(benchmark::kMicrosecond);

void BM_FrequencyResponse1000Points(benchmark::State& state) {
  for (auto _ : state) {
    const liftdyn::StateSpaceModel m =
        liftdyn::state_space(goupitan(), goupitan().a0, {liftdyn::LoadInput::kGroundAcceleration},
                             {liftdyn::ResponseOutput::kChamberPitch});
    const liftdyn::FrequencyResponse r = liftdyn::frequency_response(m, 0, 0, 0.0, 20.0, 1000);
    benchmark::DoNotOptimize(r.hinf.norm);
  }
}
BENCHMARK(BM_FrequencyResponse1000Points)->Unit(benchmark::kMicrosecond);

void BM_RandomResponseKanaiTajimi(benchmark::State& state) {
  const liftdyn::GroundSpectrum s{liftdyn::SpectrumKind::kKanaiTajimi, 1e-3, 15.6, 0.6, 0.0, 0.0};
  for (auto _ : state) {
    const liftdyn::RandomResponse r =
        liftdyn::random_response(model(liftdyn::LoadInput::kGroundAcceleration), 0, s, 20.0);
    benchmark::DoNotOptimize(r.outputs.data());
  }
}
BENCHMARK(BM_RandomResponseKanaiTajimi)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
