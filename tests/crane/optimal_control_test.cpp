// Tests of optimal_control.hpp: the bounded optimum equals the unbounded one when the bound is
// inactive, touches the bound where it is active and matches the NLopt transcription; the nonlinear
// optimum tends to the linear one as V -> 0 and reaches 30 degrees of sway; the varying-length optimum
// tends to the constant-length one as the hoist speed -> 0, and RK45 and CVODE shooting agree.
#include "liftdyn/crane/optimal_control.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/transcription.hpp"

namespace liftdyn::crane {
namespace {

const Pendulum kPendulum{7.0};
const double kDigitalT = 0.75 * kPendulum.period();  // Table 2's T, peak |u| 0.53 m/s^2 at V = 1.05

OptimalControlProblem problem(double V, double T, std::optional<double> u_max) {
  return {SwayModel::linear(kPendulum), Task::kBrake, V, T, u_max};
}

/// The solution from the problem's own linear start.
OptimalControl solve(const OptimalControlProblem& p, const OptimalControlOptions& options = {}) {
  return solve_optimal_control(p, linear_start(p), options);
}

TEST(OptimalControl, InactiveBoundGivesTheUnboundedOptimum) {
  const OptimalSolution exact = solve_optimal_exact(kPendulum, Task::kBrake, 1.05, kDigitalT);
  for (const std::optional<double> u_max : {std::optional<double>(), std::optional<double>(1.0)}) {
    const OptimalControl c = solve(problem(1.05, kDigitalT, u_max));
    ASSERT_EQ(c.status, OptimalControlStatus::kConverged);
    EXPECT_LT((c.lambda0 - exact.initial.tail<3>()).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_NEAR(c.cost, optimal_cost(exact), 1e-9);
    EXPECT_LT(c.u_peak, 0.55);
  }
}

TEST(OptimalControl, ActiveBoundIsTouchedAndCostsMore) {
  const double unbounded = solve(problem(1.05, kDigitalT, {})).cost;
  for (const double u_max : {0.5, 0.45, 0.4}) {
    const OptimalControl c = solve(problem(1.05, kDigitalT, u_max));
    ASSERT_EQ(c.status, OptimalControlStatus::kConverged) << u_max;
    EXPECT_NEAR(c.u_peak, u_max, 1e-12);
    EXPECT_LT(c.report.residual_norm, 1e-9);
    EXPECT_GT(c.cost, unbounded);
  }
}

TEST(OptimalControl, MatchesTheNloptTranscription) {
  for (const double u_max : {0.5, 0.42}) {
    const OptimalControl c = solve(problem(1.05, kDigitalT, u_max));
    const Transcription t = transcribe_optimal(kPendulum, Task::kBrake, 1.05, kDigitalT, u_max, 100);
    ASSERT_TRUE(t.solved);
    EXPECT_NEAR(c.cost, t.cost, 1e-6) << u_max;
    // The transcription's controls are also within the bound and reach it.
    double peak = 0.0;
    for (const double u : t.u) peak = std::max(peak, std::abs(u));
    EXPECT_NEAR(peak, u_max, 1e-9);
  }
}

TEST(OptimalControl, InfeasibleBoundNamesTheShortestTime) {
  // At T = T_n the smallest possible peak is V / T_n (adaptive damping): any lower bound is infeasible.
  const double T = kPendulum.period();
  const OptimalControl c = solve(problem(1.05, T, 0.95 * 1.05 / T));
  EXPECT_EQ(c.status, OptimalControlStatus::kInfeasible);
  EXPECT_GT(c.shortest_feasible_T, T);
  // NLopt cannot satisfy the constraints either.
  EXPECT_FALSE(transcribe_optimal(kPendulum, Task::kBrake, 1.05, T, 0.95 * 1.05 / T, 50).solved);
}

TEST(OptimalControl, NonlinearTendsToLinearAsVTendsToZero) {
  double previous = INFINITY;
  for (const double V : {1.0, 0.5, 0.25}) {
    OptimalControlProblem p = problem(V, kDigitalT, {});
    const double linear = solve(p).cost;
    p.model.nonlinear = true;
    const OptimalControl c = solve(p);
    ASSERT_EQ(c.status, OptimalControlStatus::kConverged);
    const double relative = std::abs(c.cost / linear - 1.0);
    EXPECT_LT(relative, previous / 3.0) << V;  // O(V^2): a factor 4 per halving
    previous = relative;
  }
}

TEST(OptimalControl, NonlinearReachesThirtyDegrees) {
  OptimalControlProblem p = problem(11.0, kDigitalT, {});
  p.model.nonlinear = true;
  const OptimalControl c = solve(p);
  ASSERT_EQ(c.status, OptimalControlStatus::kConverged);
  double psi_max = 0.0;
  trace_optimal_control(
      p, c.lambda0, OptimalControlOptions{}.rk45,
      [&](double, const ControlState& X, double) { psi_max = std::max(psi_max, std::abs(X[0])); });
  EXPECT_GT(psi_max, 30.0 * kRadiansPerDegree);
  EXPECT_LT(c.report.residual_norm, 1e-9);
  // The nonlinear optimum costs more than the linear model predicts for the same V and T.
  EXPECT_GT(c.cost, solve(problem(11.0, kDigitalT, {})).cost);
}

TEST(OptimalControl, VaryingLengthTendsToConstantLength) {
  const double T = kPendulum.period();
  const Eigen::Vector3d constant = solve_optimal_exact(kPendulum, Task::kBrake, 1.05, T).initial.tail<3>();
  double previous = INFINITY;
  for (const double speed : {0.1, 0.01, 0.001}) {
    OptimalControlProblem p = problem(1.05, T, {});
    p.model.length = LengthProfile::constant_speed(kPendulum.L, -speed);
    const OptimalControl c = solve(p);
    ASSERT_EQ(c.status, OptimalControlStatus::kConverged);
    const double deviation = (c.lambda0 - constant).norm();
    EXPECT_LT(deviation, previous / 5.0) << speed;  // linear in the speed
    previous = deviation;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(OptimalControl, VaryingLengthRk45AgreesWithCvode) {
  OptimalControlProblem p = problem(1.05, kDigitalT, 0.4);
  p.model.length = LengthProfile::constant_speed(kPendulum.L, -0.5);
  const OptimalControl rk = solve(p);
  OptimalControlOptions options;
  options.use_cvode = true;
  const OptimalControl cv = solve(p, options);
  ASSERT_EQ(rk.status, OptimalControlStatus::kConverged);
  ASSERT_EQ(cv.status, OptimalControlStatus::kConverged);
  EXPECT_LT((rk.lambda0 - cv.lambda0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(rk.cost, cv.cost, 1e-8);
  EXPECT_NEAR(rk.u_peak, 0.4, 1e-12);  // the bound is active
}

// The `bounded` entries: status, continuation steps and the last Newton solve's counts and residual.
TEST(OptimalControl, FieldsReadTheSolutionAndItsLastSolve) {
  const OptimalControl c = solve(problem(1.05, kDigitalT, 0.4));
  ASSERT_EQ(c.status, OptimalControlStatus::kConverged);
  EXPECT_EQ(field_values(c),
            (std::vector<FieldValue>{std::string("converged"), std::int64_t{c.continuation_steps},
                                     std::int64_t{c.report.iterations},
                                     std::int64_t{c.report.flow_evaluations}, c.report.residual_norm}));
}

TEST(OptimalControl, BadProblemsThrow) {
  const OptimalSolution start = linear_start(problem(1.0, 5.0, {}));
  EXPECT_THROW(solve_optimal_control(problem(-1.0, 5.0, {}), start), std::invalid_argument);
  EXPECT_THROW(solve_optimal_control(problem(1.0, 0.0, {}), start), std::invalid_argument);
  EXPECT_THROW(solve_optimal_control(problem(1.0, 5.0, 0.0), start), std::invalid_argument);
  OptimalControlProblem p = problem(1.0, 5.0, {});
  p.model.length = LengthProfile::constant_speed(7.0, -2.0);  // reaches 0 at 3.5 s
  EXPECT_THROW(solve_optimal_control(p, start), std::invalid_argument);
}

// The linear start is the caller's (a plan has it): one of another rope length or T is refused, so the
// solver can neither recompute it nor start from the wrong one.
TEST(OptimalControl, TheLinearStartMustBeTheProblems) {
  const OptimalControlProblem p = problem(1.05, kDigitalT, 0.4);
  OptimalControlProblem longer = p;
  longer.T *= 1.01;
  EXPECT_THROW(solve_optimal_control(p, linear_start(longer)), std::invalid_argument);
  OptimalControlProblem other_rope = p;
  other_rope.model = SwayModel::linear(Pendulum{8.0});
  EXPECT_THROW(solve_optimal_control(p, linear_start(other_rope)), std::invalid_argument);
  // The start is the exact solution at L(0): for a hoisting rope that of its initial length.
  OptimalControlProblem hoisting = p;
  hoisting.model.length = LengthProfile::constant_speed(7.0, -0.1);
  const OptimalSolution start = linear_start(hoisting);
  EXPECT_EQ(start.pendulum.L, 7.0);
  EXPECT_EQ(solve_optimal_control(hoisting, start).status, OptimalControlStatus::kConverged);
}

// The start passed is the one the shooting uses: from the exact solution Newton has nothing left to do,
// from zero costates it takes a step (the unbounded linear problem is linear in lambda(0)), and both end
// at the same lambda(0).
TEST(OptimalControl, ShootsFromTheStartItIsGiven) {
  const OptimalControlProblem p = problem(1.05, kDigitalT, {});
  const OptimalSolution exact = linear_start(p);
  OptimalSolution zero = exact;
  zero.initial.tail<3>().setZero();
  const OptimalControl from_exact = solve_optimal_control(p, exact);
  const OptimalControl from_zero = solve_optimal_control(p, zero);
  ASSERT_EQ(from_exact.status, OptimalControlStatus::kConverged);
  ASSERT_EQ(from_zero.status, OptimalControlStatus::kConverged);
  EXPECT_LT(from_exact.report.iterations, from_zero.report.iterations);
  EXPECT_LT((from_exact.lambda0 - from_zero.lambda0).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace liftdyn::crane
