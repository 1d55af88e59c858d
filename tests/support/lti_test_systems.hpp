#pragma once
/// Synthetic 14x14 state matrices with closed-form solutions for the time-domain tests: seven
/// decoupled damped oscillators in the state order of Eq. (15), X = [v0, q0, v1, q1, ...].

#include <array>
#include <cmath>

#include "liftdyn/shiplift/lti_problem.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn::test {

/// Natural frequencies [rad/s] and damping ratios [-] of the seven oscillators (underdamped, so the
/// closed form below applies); the spread of frequencies mimics the lift's slow pitch and fast ropes.
inline constexpr std::array<double, kNumDof> kOmega = {0.3, 0.8, 1.5, 2.0, 4.0, 7.0, 12.0};
inline constexpr std::array<double, kNumDof> kZeta = {0.02, 0.05, 0.0, 0.1, 0.01, 0.2, 0.03};

/// A of q_i'' + 2 zeta_i omega_i q_i' + omega_i^2 q_i = 0; `zeta_scale` multiplies every zeta.
inline StateMatrix oscillator_matrix(double zeta_scale = 1.0) {
  StateMatrix A = StateMatrix::Zero();
  for (int i = 0; i < kNumDof; ++i) {
    A(2 * i, 2 * i) = -2.0 * zeta_scale * kZeta[i] * kOmega[i];
    A(2 * i, 2 * i + 1) = -kOmega[i] * kOmega[i];
    A(2 * i + 1, 2 * i) = 1.0;
  }
  return A;
}

/// Closed-form state at t of oscillator_matrix(zeta_scale) from q_i(0) = q0_i, v_i(0) = 0.
inline StateVector oscillator_solution(double t, const DofVector& q0, double zeta_scale = 1.0) {
  StateVector x;
  for (int i = 0; i < kNumDof; ++i) {
    const double zeta = zeta_scale * kZeta[i];
    const double sigma = zeta * kOmega[i];
    const double wd = kOmega[i] * std::sqrt(1.0 - zeta * zeta);
    const double decay = std::exp(-sigma * t);
    x(2 * i + 1) = q0(i) * decay * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    x(2 * i) = -q0(i) * decay * (kOmega[i] * kOmega[i] / wd) * std::sin(wd * t);
  }
  return x;
}

/// Initial positions of the oscillators (velocities zero).
inline DofVector oscillator_q0() {
  DofVector q0;
  q0 << 1.0, -0.5, 0.25, 2.0, -1.0, 0.3, 0.1;
  return q0;
}

/// A family A(a) with a known critical a = kSyntheticCritical: oscillator_matrix(zeta_scale) whose
/// alpha oscillator (DOF 2, the pitch) has the stiffness a - kSyntheticCritical and the damping
/// 0.1 zeta_scale [1/s], so the pitch diverges (a real eigenvalue > 0) for a < kSyntheticCritical.
inline constexpr double kSyntheticCritical = 2.0;
inline StateMatrix synthetic_family(double a, double zeta_scale) {
  StateMatrix A = oscillator_matrix(zeta_scale);
  const int alpha = static_cast<int>(Dof::kAlpha);
  A(2 * alpha, 2 * alpha) = -0.1 * zeta_scale;
  A(2 * alpha, 2 * alpha + 1) = -(a - kSyntheticCritical);
  return A;
}

/// The seven oscillators from oscillator_q0() at rest, sampled every output_step up to t_end [s].
inline LtiProblem oscillator_problem(double t_end, double output_step) {
  LtiProblem problem;
  problem.A = oscillator_matrix();
  problem.x0 = oscillator_solution(0.0, oscillator_q0());
  problem.t_end = t_end;
  problem.output_step = output_step;
  return problem;
}

/// q'' = q for the pitch from q(0) = 1 at rest, stopped where the pitch reaches 10: the weighted norm
/// is cosh t, so the run must stop at t = acosh(10) = 2.993 s.
inline LtiProblem cosh_threshold_problem() {
  LtiProblem problem;
  problem.A = synthetic_family(kSyntheticCritical - 1.0, 0.0);
  problem.x0 = StateVector::Zero();
  problem.x0(position_index(Dof::kAlpha)) = 1.0;
  problem.stop_weights = StateVector::Zero();
  problem.stop_weights(position_index(Dof::kAlpha)) = 1.0;
  problem.stop_threshold = 10.0;
  problem.t_end = 100.0;
  return problem;
}

}  // namespace liftdyn::test
