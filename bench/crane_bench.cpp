// Benchmarks of the crane module (targets; the extensions at the end): one optimal solve by shooting (<= 100
// us), by the exact propagator (<= 20 us), and a 100 x 100 robustness grid (< 1 s): 100 rope lengths from 5
// to 15 m, each planned once, times 100 rope-length errors from -20 % to +20 %.
#include <benchmark/benchmark.h>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/optimal_control.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/crane/transcription.hpp"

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

// Extensions (targets: bounded optimal <= 200 us, time-optimal <= 50 us, nonlinear optimal <= 2 ms).
// L = 7 m, V = 1.05 m/s, T = 0.75 T_n, where the unbounded peak is 0.53 m/s^2.
OptimalControlProblem extension_problem(double V, std::optional<double> u_max, bool nonlinear) {
  OptimalControlProblem p{SwayModel::linear(kPendulum), Task::kBrake, V, 0.75 * kPendulum.period(), u_max};
  p.model.nonlinear = nonlinear;
  return p;
}

// state.range(0) = u_max in 0.01 m/s^2 (50, 45, 40: from mildly to strongly active).
void BM_BoundedOptimal(benchmark::State& state) {
  const OptimalControlProblem p = extension_problem(kSpeed, state.range(0) * 0.01, false);
  for (auto _ : state) benchmark::DoNotOptimize(solve_optimal_control(p, linear_start(p)));
}
BENCHMARK(BM_BoundedOptimal)->Arg(50)->Arg(45)->Arg(40)->Unit(benchmark::kMicrosecond);

void BM_TimeOptimal(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(time_optimal(kPendulum, Task::kBrake, kSpeed, 0.3));
}
BENCHMARK(BM_TimeOptimal)->Unit(benchmark::kMicrosecond);

void BM_ShortestFeasibleTimeDual(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(shortest_feasible_time(kPendulum, kSpeed, 0.3));
}
BENCHMARK(BM_ShortestFeasibleTimeDual)->Unit(benchmark::kMicrosecond);

// V = 11 m/s: the optimal sway peaks above 30 degrees.
void BM_NonlinearOptimal(benchmark::State& state) {
  const OptimalControlProblem p = extension_problem(11.0, {}, true);
  for (auto _ : state) benchmark::DoNotOptimize(solve_optimal_control(p, linear_start(p)));
}
BENCHMARK(BM_NonlinearOptimal)->Unit(benchmark::kMicrosecond);

// Hoisting at 0.5 m/s during the manoeuvre, bounded at 0.4 m/s^2: RK45 and CVODE shooting.
void BM_HoistingOptimal(benchmark::State& state) {
  OptimalControlProblem p = extension_problem(kSpeed, 0.4, false);
  p.model.length = LengthProfile::constant_speed(kPendulum.L, -0.5);
  OptimalControlOptions options;
  options.use_cvode = state.range(0) == 1;
  state.SetLabel(options.use_cvode ? "cvode" : "rk45");
  for (auto _ : state) benchmark::DoNotOptimize(solve_optimal_control(p, linear_start(p), options));
}
BENCHMARK(BM_HoistingOptimal)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Transcription(benchmark::State& state) {
  const double T = 0.75 * kPendulum.period();
  for (auto _ : state)
    benchmark::DoNotOptimize(transcribe_optimal(kPendulum, Task::kBrake, kSpeed, T, 0.45, 100));
}
BENCHMARK(BM_Transcription)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
