#pragma once
/// \file model_response.hpp
/// What a planned manoeuvre does to a pendulum other than the one it was designed for: the nonlinear
/// pendulum, a rope that is hoisted or lowered during the manoeuvre, or both (sway_model.hpp). The
/// plan's trolley acceleration u(t) drives (S1) of the model, integrated by RK45 (stage by stage for
/// the piecewise-constant methods; beside the planned state-costate system for the optimal ones).

#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/sway_model.hpp"
#include "liftdyn/field_table.hpp"

namespace liftdyn::crane {

/// The response of a model to a plan.
struct ModelResponse {
  numerics::IntegrationStatus status = numerics::IntegrationStatus::kSuccess;  ///< Of the RK45 run(s).
  SwayState terminal = SwayState::Zero();                                      ///< [psi, psi', v] at t = T.
  double residual = 0.0;  ///< sway_amplitude() of the terminal state at T [rad].
  double psi_max = 0.0;   ///< Peak |psi| over the RK45 steps and their midpoints [rad].
};

/// RK45 tolerances of the responses: rtol 1e-11, atol 1e-13.
numerics::Rk45Options response_rk45_options();

/// The model driven by the plan's u(t) from [0, 0, v_start]. Calls visit(t, x, u), if given, at t = 0
/// and at every RK45 step end and midpoint.
ModelResponse model_response(const Manoeuvre& manoeuvre, const SwayModel& model,
                             const std::function<void(double, const SwayState&, double)>& visit = {});

/// The response sampled at t = 0, dt, ... and T (as sample_manoeuvre(), with drive_force() of the
/// model). Throws std::invalid_argument for dt <= 0 or more than kMaxSamples points.
std::vector<MotionPoint> sample_response(const Manoeuvre& manoeuvre, const SwayModel& model,
                                         const TrolleyData& trolley, double dt);

}  // namespace liftdyn::crane

namespace liftdyn {

/// The entries of a response (the `sway_model` group of the pendulum commands): status (of the
/// integration), residual [rad], psi_max [rad], terminal_psi [rad], terminal_psi_dot [rad/s],
/// terminal_v [m/s].
template <>
const FieldTable<crane::ModelResponse>& field_table<crane::ModelResponse>();

}  // namespace liftdyn
