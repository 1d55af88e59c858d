#pragma once
/// \file sway_model.hpp
/// The pendulum beyond paper 2's linear, constant-length Eq. (3): the full Lagrange equations of the
/// trolley (mass m2 + 2 m_w, position z) and the load m1 on a rope of length L(t) at angle psi (load
/// at z + L sin psi, depth L cos psi), with the trolley acceleration u = z'' as the control (as in
/// paper 2):
///   load:    L psi'' + 2 L' psi' + g sin(psi) + u cos(psi) = 0                                (S1)
///   trolley: (m1 + 2 m_w + m2) u + m1 (L'' sin psi + 2 L' psi' cos psi + L psi'' cos psi
///            - L psi'^2 sin psi) = F_d - F_w                                                  (S2)
/// Linearised (sin psi = psi, cos psi = 1) these are the two equations of paper 2's Eq. (2) (the
/// printed second equation's first term "psi''" is z''), and for L' = L'' = 0 Eq. (3). With u as the
/// control the masses do not enter the sway (S1); they enter the drive force (S2). The linear model
/// keeps (S1) linear but allows L(t).

#include "liftdyn/crane/length_profile.hpp"
#include "liftdyn/crane/pendulum.hpp"

namespace liftdyn::crane {

/// The sway model: rope length L(t), gravity, and whether sin / cos psi are kept.
struct SwayModel {
  LengthProfile length = LengthProfile::constant(1.0);
  bool nonlinear = false;       ///< (S1) with sin psi, cos psi; else linearised.
  double g = kStandardGravity;  ///< [m/s^2].

  /// Paper 2's model: linear, constant length pendulum.L.
  static SwayModel linear(const Pendulum& pendulum);
  /// True for the linear constant-length model of Eq. (3).
  bool is_paper_model() const { return !nonlinear && length.is_constant(); }
  /// The constant-length pendulum of length L(t) [s].
  Pendulum pendulum_at(double t) const { return Pendulum{length.length(t), g}; }
};

/// psi'' [rad/s^2] from (S1) at time t [s] for sway psi [rad], psi' [rad/s], control u [m/s^2].
double sway_acceleration(const SwayModel& model, double t, double psi, double psi_dot, double u);

/// Free-sway amplitude [rad] left by (psi, psi') at time t: for the nonlinear model the angle of the
/// turning point of the same energy, arccos(cos psi - L psi'^2 / (2 g)) (pi if the load would go over
/// the top); for the linear model sqrt(psi^2 + (psi'/k)^2), k = sqrt(g / L(t)). Both agree to
/// second order in the amplitude.
double sway_amplitude(const SwayModel& model, double t, double psi, double psi_dot);

/// Drive force F_d [N] from (S2) with psi'' from (S1) and F_w sign(v) of pendulum.hpp.
double drive_force(const TrolleyData& trolley, const SwayModel& model, double t, const SwayState& x,
                   double u);

}  // namespace liftdyn::crane
