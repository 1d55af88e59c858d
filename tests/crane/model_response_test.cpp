// Tests of model_response.hpp: on paper 2's own model the response is the exact terminal state of
// the plan; the nonlinear residual sway tends to the linear one as V -> 0; the sway each method leaves
// when the rope is hoisted tends to the constant-length value as the hoist speed -> 0.
#include "liftdyn/crane/model_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace liftdyn::crane {
namespace {

const Pendulum kPendulum{7.0};

Manoeuvre plan(Method method, double V, const Pendulum& p = kPendulum) {
  ManoeuvreRequest request;
  request.method = method;
  request.pendulum = p;
  request.V = V;
  request.T = p.period();
  return plan_manoeuvre(request);
}

TEST(ModelResponse, PaperModelReproducesTheExactTerminalState) {
  // The plan for 7 m driving a 7.7 m rope: RK45 on the model against the exact evaluation.
  const Pendulum actual{7.7};
  for (const Method method : kAllMethods) {
    const Manoeuvre m = plan(method, 1.05);
    const ModelResponse r = model_response(m, SwayModel::linear(actual));
    ASSERT_EQ(r.status, numerics::IntegrationStatus::kSuccess);
    const SwayState exact = terminal_state(m, actual);
    EXPECT_LT((r.terminal - exact).cwiseAbs().maxCoeff(), 1e-9) << enum_name(method);
    EXPECT_NEAR(r.residual, residual_sway(m, 0.1), 1e-9);
  }
}

// The response's fields: the integration status's name, then residual, psi_max and the terminal state.
TEST(ModelResponse, FieldsReadTheResponse) {
  const ModelResponse r = model_response(plan(Method::kZv, 1.05), SwayModel::linear(Pendulum{7.7}));
  EXPECT_EQ(field_values(r), (std::vector<FieldValue>{std::string("success"), r.residual, r.psi_max,
                                                      r.terminal[0], r.terminal[1], r.terminal[2]}));
}

TEST(ModelResponse, NonlinearResidualTendsToTheLinearOne) {
  // With a 10 % length error the linear residual is proportional to V; the nonlinear one agrees to
  // O(V^2) relative.
  const Pendulum actual{7.7};
  SwayModel nonlinear = SwayModel::linear(actual);
  nonlinear.nonlinear = true;
  for (const Method method : kAllMethods) {
    double previous = INFINITY;
    for (const double V : {2.0, 1.0, 0.5}) {
      const Manoeuvre m = plan(method, V);
      const double linear = model_response(m, SwayModel::linear(actual)).residual;
      const double relative = std::abs(model_response(m, nonlinear).residual / linear - 1.0);
      EXPECT_LT(relative, previous / 3.0) << enum_name(method) << " V = " << V;
      previous = relative;
    }
    EXPECT_LT(previous, 5e-3);
  }
}

TEST(ModelResponse, ExactLengthNonlinearResidualIsThirdOrderInV) {
  SwayModel nonlinear = SwayModel::linear(kPendulum);
  nonlinear.nonlinear = true;
  for (const Method method : {Method::kAdaptive, Method::kDigital, Method::kOptimal}) {
    const double r1 = model_response(plan(method, 2.0), nonlinear).residual;
    const double r2 = model_response(plan(method, 1.0), nonlinear).residual;
    EXPECT_NEAR(r1 / r2, 8.0, 0.5) << enum_name(method);
  }
}

TEST(ModelResponse, HoistingResidualTendsToConstantLength) {
  // EI leaves 5 % of the sway by design, the others none: the limit is each method's own residual.
  for (const Method method : kAllMethods) {
    const Manoeuvre m = plan(method, 1.05);
    const double constant = model_response(m, SwayModel::linear(kPendulum)).residual;
    double previous = INFINITY;
    for (const double speed : {0.1, 0.01, 0.001}) {
      SwayModel model = SwayModel::linear(kPendulum);
      model.length = LengthProfile::constant_speed(kPendulum.L, -speed);
      const double change = std::abs(model_response(m, model).residual - constant);
      EXPECT_LT(change, previous / 5.0) << enum_name(method);
      previous = change;
    }
    EXPECT_LT(previous, 1e-4);
  }
}

TEST(ModelResponse, SampledResponseEndsAtTheTerminalState) {
  SwayModel model = SwayModel::linear(kPendulum);
  model.nonlinear = true;
  model.length = LengthProfile::constant_speed(kPendulum.L, -0.3);
  const Manoeuvre m = plan(Method::kDigital, 1.05);
  const std::vector<MotionPoint> points = sample_response(m, model, TrolleyData{}, 0.1);
  ASSERT_EQ(points.size(), static_cast<std::size_t>(std::ceil(m.T / 0.1)) + 1);
  EXPECT_EQ(points.front().t, 0.0);
  EXPECT_EQ(points.back().t, m.T);
  const ModelResponse r = model_response(m, model);
  EXPECT_NEAR(points.back().psi, r.terminal[0], 1e-9);
  EXPECT_NEAR(points.back().v, 0.0, 1e-12);
}

}  // namespace
}  // namespace liftdyn::crane
