#include "liftdyn/shiplift/simulation.hpp"

#include <stdexcept>

#include "internal/argument_checks.hpp"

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

Simulation simulate(const StateMatrix& A, const StateVector& x0, const SimulationOptions& options) {
  detail::require_positive("simulate", "t_end", options.t_end);
  detail::require_positive("simulate", "dt", options.dt);
  LtiProblem problem;
  problem.A = A;
  problem.x0 = x0;
  problem.t_end = options.t_end;
  problem.output_step = options.dt;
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
  return simulation;
}

}  // namespace liftdyn
