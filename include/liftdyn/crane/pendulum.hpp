#pragma once
/// \file pendulum.hpp
/// Crane trolley carrying a constant-length mathematical pendulum (paper 2, Bugaric & Vukovic 2002,
/// Secs. 3-4): the sway equation (3) with the trolley acceleration u as the control, its first-order
/// form (5), the boundary conditions of braking (7) and acceleration (6), and the trolley drive force
/// from the first equation of (2) with the motion resistance of Eq. (1).
///
/// Sign conventions: the trolley moves along +z; v = z' [m/s] and u = z'' [m/s^2]. The sway angle
/// psi [rad] is positive when the load hangs ahead of the trolley (+z side), so braking (u < 0)
/// swings the load forward (psi > 0), as Eq. (3) psi'' = -(g/L) psi - u/L states.

#include <Eigen/Core>
#include <string>

#include "liftdyn/constants.hpp"
#include "liftdyn/enum_names.hpp"

namespace liftdyn::crane {

/// State of Eq. (5): [y1, y2, y3] = [psi [rad], psi' [rad/s], v [m/s]], paper 2 Eq. (4).
using SwayState = Eigen::Vector3d;

/// Mathematical pendulum of constant length hanging from the trolley, paper 2 Eq. (3).
struct Pendulum {
  double L = 0.0;               ///< Rope length L [m], finite and > 0.
  double g = kStandardGravity;  ///< Gravity acceleration g [m/s^2], finite and > 0.

  /// Throws std::invalid_argument("L must be finite and > 0, got -1") for a bad field.
  void validate() const;
  /// Angular frequency of the small oscillations k = sqrt(g/L) [rad/s], paper 2 Eq. (16).
  double omega() const;
  /// Natural period T_n = 2 pi sqrt(L/g) [s], the braking time of adaptive damping, paper 2 Eq. (19).
  double period() const;
};

/// The two non-stationary regimes of paper 2: braking from V to rest, Eq. (7), and accelerating
/// from rest to V, Eq. (6). Both start and end with psi = psi' = 0.
enum class Task { kBrake, kAccelerate };

/// Trolley velocities at the start and the end of a task [m/s], Eqs. (6)-(7).
struct VelocityChange {
  double v_start = 0.0;  ///< y3(t0) [m/s].
  double v_end = 0.0;    ///< y3(tc) [m/s].
};
/// Boundary velocities of `task` for the stationary trolley speed V [m/s] (finite, >= 0);
/// throws std::invalid_argument("V must be finite and >= 0, got -1").
VelocityChange velocity_change(Task task, double V);

/// State after the trolley moves with constant acceleration u [m/s^2] for t [s] >= 0 from x0: the
/// exact solution of Eq. (14) with c = u, Eqs. (15)-(16) with general initial conditions.
SwayState propagate_constant_acceleration(const Pendulum& pendulum, const SwayState& x0, double u, double t);

/// Integral over [0, t] of (psi^2 + psi'^2 + u^2)/2 along propagate_constant_acceleration: the
/// cost of paper 2 Eq. (8) accumulated over one constant-acceleration stage, in closed form.
double constant_acceleration_cost(const Pendulum& pendulum, const SwayState& x0, double u, double t);

/// Amplitude of the free sway left in state x [rad]: sqrt(psi^2 + (psi'/k)^2), k of Eq. (16).
double sway_amplitude(const Pendulum& pendulum, const SwayState& x);

/// Trolley and load data of paper 2, Sec. 3 (defaults are the published values), SI units.
struct TrolleyData {
  double m1 = 12500.0;  ///< Mass of cargo and grab m1 [kg], > 0.
  double m2 = 15000.0;  ///< Mass of the trolley m2 [kg], > 0.
  double m_w = 253.5;   ///< Mass of one trolley wheel m_w [kg], >= 0.
  double r_w = 0.2;     ///< Trolley wheel radius r_w [m], > 0 (D_w = 2 r_w).
  double d = 0.1;       ///< Wheel axle diameter d [m], >= 0.
  double mu = 0.012;    ///< Bearing friction coefficient mu [-], >= 0.
  double f = 0.05e-2;   ///< Rolling friction coefficient f [m], >= 0.
  double beta = 2.3;    ///< Flange friction factor beta [-], >= 0.

  /// Throws std::invalid_argument("m1 must be finite and > 0, got 0") for a bad field.
  void validate() const;
};

/// Magnitude of the resistance to trolley motion F_w = g (m1 + m2)(2 f + mu d) beta / D_w [N],
/// paper 2 Eq. (1). About 3.41 kN with the defaults.
double motion_resistance(const TrolleyData& trolley, double g = kStandardGravity);

/// Speed below which the trolley counts as at rest [m/s]: the end velocity of a planned manoeuvre is
/// zero only up to rounding (about 1e-16 m/s), which must not flip the sign of F_w.
inline constexpr double kRestSpeed = 1e-9;

/// Signed resistance at trolley velocity v [m/s]: F_w sign(v) [N], opposing the motion. For
/// |v| <= kRestSpeed the trolley is at rest and the resistance is taken as 0 (static friction, any
/// value in [-F_w, F_w], is not modelled).
double resistance_force(const TrolleyData& trolley, double v, double g = kStandardGravity);

/// Drive force F_d [N] that realises the motion (psi, psi', v, u) with a rope of constant length:
/// the first equation of paper 2 Eq. (2) with L' = L'' = 0 and F_wr = 0,
/// F_d = (m1 + 2 m_w + m2) u + m1 L psi'' - m1 L psi psi'^2 + F_w sign(v), psi'' from Eq. (3).
double drive_force(const TrolleyData& trolley, const Pendulum& pendulum, const SwayState& x, double u);

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::Task (enum_names.hpp).
template <>
struct EnumNames<crane::Task> {
  static constexpr const char* kWhat = "task";
  static constexpr std::array kEntries{std::pair{crane::Task::kBrake, "brake"},
                                       std::pair{crane::Task::kAccelerate, "accelerate"}};
};

}  // namespace liftdyn
