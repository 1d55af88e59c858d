#include "liftdyn/shiplift/simulation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/work_limits.hpp"

namespace liftdyn {

StateVector initial_state(const DofVector& q0, const DofVector& v0) {
  StateVector x;
  for (int i = 0; i < kNumDof; ++i) {
    x(velocity_index(static_cast<Dof>(i))) = v0(i);
    x(position_index(static_cast<Dof>(i))) = q0(i);
  }
  return x;
}

StateVector paper_initial_state() {
  DofVector q0 = DofVector::Zero();
  q0(static_cast<int>(Dof::kAlpha)) = kPaperInitialAlpha;
  q0(static_cast<int>(Dof::kTheta)) = kPaperInitialTheta;
  return initial_state(q0);
}

StateVector pitch_norm_weights() {
  StateVector w = StateVector::Zero();
  w(position_index(Dof::kAlpha)) = 1.0;
  w(position_index(Dof::kTheta)) = 1.0;
  return w;
}

void SimulationOptions::validate() const {
  detail::require_positive("t_end", t_end);
  detail::require_positive("dt", dt);
  numerics::require_simulation_samples(t_end, dt);
  if (!std::isfinite(divergence_factor) || !(divergence_factor > 1.0))
    throw std::invalid_argument(
        fmt::format("divergence_factor must be finite and > 1, got {}", divergence_factor));
  integrator.validate();
}

Simulation simulate(const StateMatrix& A, const StateVector& x0, const SimulationOptions& options) {
  options.validate();
  LtiProblem problem{A, x0, options.t_end, options.dt};
  if (options.stop_on_divergence)
    problem.stop_on_growth(pitch_norm_weights(), options.divergence_factor, "sqrt(alpha^2 + theta^2)");
  Simulation simulation;
  const auto points = static_cast<std::size_t>(numerics::time_grid_size(options.t_end, options.dt));
  simulation.t.reserve(points);
  simulation.x.reserve(points);
  const LtiResult result = integrate_lti(problem, options.integrator, [&](double t, const StateVector& x) {
    simulation.t.push_back(t);
    simulation.x.push_back(x);
    return true;
  });
  simulation.summary = result.summary;
  simulation.stopped_on_divergence =
      options.stop_on_divergence && result.summary.status == numerics::IntegrationStatus::kStopped;
  if (simulation.stopped_on_divergence)
    simulation.summary.message = fmt::format(
        "stopped on divergence at t = {} s: sqrt(alpha^2 + theta^2) reached {:g} times its initial value",
        result.summary.t_final, options.divergence_factor);
  return simulation;
}

namespace {

/// The position of degree of freedom D in a sample.
template <Dof D>
FieldValue position(const SimulationSample& s) {
  return field_number(s.x(position_index(D)));
}

}  // namespace

template <>
const FieldTable<SimulationSample>& field_table<SimulationSample>() {
  static const FieldTable<SimulationSample> table = {
      {"t", "s", [](const SimulationSample& s) { return field_number(s.t); }},
      {enum_name(Dof::kPhi1), "rad", &position<Dof::kPhi1>},
      {enum_name(Dof::kPhi2), "rad", &position<Dof::kPhi2>},
      {enum_name(Dof::kAlpha), "rad", &position<Dof::kAlpha>},
      {enum_name(Dof::kTheta), "rad", &position<Dof::kTheta>},
      {enum_name(Dof::kY1), "m", &position<Dof::kY1>},
      {enum_name(Dof::kY2), "m", &position<Dof::kY2>},
      {enum_name(Dof::kY3), "m", &position<Dof::kY3>},
  };
  return table;
}

}  // namespace liftdyn
