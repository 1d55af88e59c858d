// Tests of optimal_arcs.hpp: without a bound the arc flow is exp(A T) X0 with the exact cost; with a
// bound its sensitivity matches central differences, and the bounded optimum it gives agrees with an
// independent RK45 integration of the saturated state-costate system (terminal state, cost, and the
// switching times, where |w| = u_max and the saturation begins or ends).
#include "liftdyn/crane/optimal_arcs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "liftdyn/crane/optimal_control.hpp"
#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::crane {
namespace {

const Pendulum kPendulum{7.0};

numerics::Rk45Options tight() {
  numerics::Rk45Options o;
  o.rtol = 1e-13;
  o.atol = 1e-15;
  o.max_steps = 10000000;
  return o;
}

// X(t) and the cost accumulated by RK45 on optimal_control_rhs (the saturated law), from lambda0.
ControlState rk45_state(const OptimalControlProblem& problem, const Eigen::Vector3d& lambda0, double t) {
  ControlState X = optimal_control_start(problem, lambda0);
  const auto rhs = [&](double s, const ControlState& x, ControlState& dxdt) {
    dxdt = optimal_control_rhs(problem, s, x);
  };
  EXPECT_EQ(numerics::rk45_integrate(rhs, 0.0, t, X, tight()).status, numerics::IntegrationStatus::kSuccess);
  return X;
}

TEST(OptimalArcs, UnboundedFlowIsTheMatrixExponential) {
  const double T = kPendulum.period();
  const OptimalSolution exact = solve_optimal_exact(kPendulum, Task::kBrake, 1.05, T);
  const ArcFlow flow = ArcPropagator(kPendulum, T).flow(exact.initial, {}, true);
  ASSERT_EQ(flow.status, numerics::IntegrationStatus::kSuccess);
  const CostateMatrix Phi = (state_costate_matrix(kPendulum) * T).exp();
  EXPECT_LT((flow.X_end - Phi * exact.initial).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((flow.dX_dlambda0 - Phi.rightCols<3>()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(flow.cost, optimal_cost(exact), 1e-13);
  EXPECT_EQ(flow.switches, 0);
  EXPECT_NEAR(flow.u_peak, std::abs(control_row(kPendulum) * exact.initial),
              1e-12);  // braking peaks at t = 0
}

TEST(OptimalArcs, SensitivityMatchesCentralDifferences) {
  const double T = 0.75 * kPendulum.period();
  const ArcPropagator arcs(kPendulum, T);
  CostateVector X0 = solve_optimal_exact(kPendulum, Task::kBrake, 1.05, T).initial;
  const ArcFlow flow = arcs.flow(X0, 0.45, false);
  ASSERT_EQ(flow.switches, 2);  // saturated at both ends
  constexpr double kH = 1e-6;
  for (int j = 0; j < 3; ++j) {
    CostateVector plus = X0, minus = X0;
    plus[3 + j] += kH;
    minus[3 + j] -= kH;
    const CostateVector difference =
        (arcs.flow(plus, 0.45, false).X_end - arcs.flow(minus, 0.45, false).X_end) / (2.0 * kH);
    EXPECT_LT((difference - flow.dX_dlambda0.col(j)).cwiseAbs().maxCoeff(), 1e-7) << j;
  }
}

// The bounded optimum by the arcs against RK45 on the saturated system: at T = 0.75 T_n the bound is
// active at both ends (2 switches), at T = 2.5 T_n on two interior arcs (4 switches).
TEST(OptimalArcs, AgreesWithRk45OnTheSaturatedSystem) {
  struct Case {
    double T_factor, u_max;
    int switches;
  };
  for (const Case& k : {Case{0.75, 0.45, 2}, Case{0.75, 0.4, 2}, Case{2.5, 0.098, 4}}) {
    const OptimalControlProblem problem{SwayModel::linear(kPendulum), Task::kBrake, 1.05,
                                        k.T_factor * kPendulum.period(), k.u_max};
    const OptimalControl c = solve_optimal_control(problem, linear_start(problem));
    ASSERT_EQ(c.status, OptimalControlStatus::kConverged) << k.T_factor;
    const ArcFlow flow =
        ArcPropagator(kPendulum, problem.T).flow(c.report.initial_state.head<6>(), k.u_max, true);
    ASSERT_EQ(flow.switches, k.switches) << k.T_factor;
    const ControlState end = rk45_state(problem, c.lambda0, problem.T);
    EXPECT_LT(std::abs(end[0]), 1e-9);  // no residual sway by the independent integration either
    EXPECT_LT(std::abs(end[1]), 1e-9);
    EXPECT_LT(std::abs(end[2]), 1e-9);  // v(T) = 0 (braking)
    EXPECT_NEAR(end[6], c.cost, 1e-9);
    EXPECT_NEAR(flow.cost, c.cost, 1e-15);
    double previous = 0.0;
    for (int i = 0; i < flow.switches; ++i) {
      const double ts = flow.switching_times[i];
      EXPECT_GT(ts, previous);
      previous = ts;
      // At a switch the unbounded law w is at the bound: a time off by dt misses it by |w'| dt.
      const ControlState X = rk45_state(problem, c.lambda0, ts);
      const double w = X[5] - X[4] / kPendulum.L;
      EXPECT_NEAR(std::abs(w), k.u_max, 1e-9) << k.T_factor << " switch " << i;
      // Saturated on one side only, 1 ms away.
      const auto saturated = [&](double t) {
        const ControlState Y = rk45_state(problem, c.lambda0, t);
        return std::abs(Y[5] - Y[4] / kPendulum.L) > k.u_max;
      };
      EXPECT_NE(saturated(ts - 1e-3), saturated(ts + 1e-3)) << k.T_factor << " switch " << i;
    }
    EXPECT_NEAR(c.u_peak, k.u_max, 1e-12);
  }
}

TEST(OptimalArcs, ReportsFailures) {
  CostateVector X0 = CostateVector::Zero();
  X0[3] = std::nan("");
  EXPECT_EQ(ArcPropagator(kPendulum, 5.0).flow(X0, 0.4, false).status,
            numerics::IntegrationStatus::kNonFiniteState);
  // 1e6 s needs about 1e7 steps of 1/4 / ||A||: refused.
  EXPECT_EQ(ArcPropagator(kPendulum, 1e6).flow(CostateVector::Zero(), 0.4, false).status,
            numerics::IntegrationStatus::kMaxSteps);
}

}  // namespace
}  // namespace liftdyn::crane
