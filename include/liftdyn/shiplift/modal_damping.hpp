#pragma once
/// \file modal_damping.hpp
/// The damping rule of the bundled lifts file: each of the three gammas gives its motion the modal
/// damping ratio zeta, gamma = 2 zeta sqrt(k m), with the stiffness k and inertia m of that motion at
/// the as-built distance a0 (data/derive_ship_lifts.py writes data/ship_lifts.csv with zeta = 0.02).

#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {

/// Damping ratio of the bundled data [-].
inline constexpr double kBundledDampingRatio = 0.02;

/// A copy of `p` with
///   gamma1 = 2 zeta sqrt(k_phi (J1 + J2))            [N m s/rad], k_phi = hoist_stiffness() (Eq. 12.1),
///   gamma2 = 2 zeta sqrt(K a0^2 / 2 (J3 + 2 Js))      [N m s/rad], the pitch of the chamber (Eq. 12.3),
///   gamma3 = 2 zeta sqrt(2 K m1)                      [N s/m], the heave of the chamber (Eq. 12.5).
/// Throws std::invalid_argument naming zeta when it is not a finite number >= 0, and the field when
/// `p` is invalid (LiftParameters::validate()).
LiftParameters with_modal_damping(const LiftParameters& p, double zeta);

}  // namespace liftdyn
