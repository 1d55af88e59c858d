#pragma once
/// \file simulation.hpp
/// Time response of the lift model X' = A X (paper 1, Sec. 4): the initial disturbance of Sec. 4 and
/// the response sampled on a regular grid.

#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/shiplift/integrator.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// Initial pitch angle of the chamber alpha0 = 0.24 deg [rad], paper 1, Sec. 4.
inline constexpr double kPaperInitialAlpha = 0.24 * kPi / 180.0;
/// Initial angle of the sloshing free surface theta0 = 0.2 deg [rad], paper 1, Sec. 4.
inline constexpr double kPaperInitialTheta = 0.2 * kPi / 180.0;
/// Simulated time of paper 1, Sec. 4 [s].
inline constexpr double kPaperSimulationTime = 500.0;

/// The state of Eq. (15) with positions q0 [rad, m] and velocities v0 [rad/s, m/s] (Dof order).
StateVector initial_state(const DofVector& q0, const DofVector& v0 = DofVector::Zero());
/// Paper 1, Sec. 4: alpha0 = 0.24 deg, theta0 = 0.2 deg, phi1 = phi2 = y1 = y2 = y3 = 0, at rest.
StateVector paper_initial_state();

/// Weights of the pitch-angle norm sqrt(alpha^2 + theta^2) [rad]: 1 on the positions alpha and theta,
/// 0 on every other state of Eq. (15). The divergence rule of divergence.hpp and the optional early stop
/// of simulate() watch this norm.
StateVector pitch_norm_weights();

/// Output grid and integrator of simulate().
struct SimulationOptions {
  double t_end = kPaperSimulationTime;  ///< End time [s], finite and > 0.
  double dt = 0.1;                      ///< Output step [s], finite and > 0 (rows at 0, dt, 2 dt, ...).
  IntegratorOptions integrator;         ///< Integrator and its tolerances.
  /// The stop-on-divergence rule (off by default: an unstable design is carried to t_end, as long as
  /// its state stays within the range of double). On: the run ends at the first time the pitch norm
  /// sqrt(alpha^2 + theta^2) reaches divergence_factor times its initial value, the rule by which the
  /// time-domain critical distance calls a run diverging (divergence.hpp); x0 must then have a
  /// non-zero alpha or theta.
  bool stop_on_divergence = false;
  double divergence_factor = 2.0;  ///< Growth factor of the rule [-], finite and > 1.

  /// Throws std::invalid_argument("dt must be finite and > 0, got 0") for the first bad field
  /// (the integrator's options included).
  void validate() const;
};

/// The sampled response x(t_k) at t_k = k dt <= t_end; shorter than the grid when the integrator
/// failed or the stop-on-divergence rule ended the run (summary says why and where).
struct Simulation {
  std::vector<double> t;                 ///< [s]
  std::vector<StateVector> x;            ///< State of Eq. (15) at t[k].
  numerics::IntegrationSummary summary;  ///< Status, counters and message of the integrator.
  /// The stop-on-divergence rule ended the run at summary.t_final [s] (summary.status kStopped).
  bool stopped_on_divergence = false;
};

/// Integrates X' = A X from x0 over [0, t_end] and samples it every dt. Throws std::invalid_argument
/// for bad options (SimulationOptions::validate) or, with stop_on_divergence, a zero pitch norm of x0.
/// A state that leaves the range of double ends the run with summary.status kOverflow.
Simulation simulate(const StateMatrix& A, const StateVector& x0, const SimulationOptions& options = {});

/// Sample k of a simulation: the time and the state there (a view into Simulation::t and x).
struct SimulationSample {
  double t;              ///< [s]
  const StateVector& x;  ///< State of Eq. (15).
};

/// The columns of `simulate`'s trajectory: t [s], then the position of every degree of freedom in Dof
/// order, named by EnumNames<Dof> (phi1, phi2, alpha, theta [rad]; y1, y2, y3 [m]).
template <>
const FieldTable<SimulationSample>& field_table<SimulationSample>();

}  // namespace liftdyn
