#include "liftdyn/shiplift/modal_damping.hpp"

#include <cmath>

#include "internal/argument_checks.hpp"

namespace liftdyn {

LiftParameters with_modal_damping(const LiftParameters& p, double zeta) {
  detail::require_non_negative("the damping ratio zeta", zeta);
  p.validate();
  LiftParameters out = p;
  out.gamma1 = 2.0 * zeta * std::sqrt(p.hoist_stiffness() * (p.J1 + p.J2));
  out.gamma2 = 2.0 * zeta * std::sqrt(0.5 * p.K * (p.a0 * p.a0) * (p.J3 + 2.0 * p.Js));
  out.gamma3 = 2.0 * zeta * std::sqrt(2.0 * p.K * p.m1);
  return out;
}

}  // namespace liftdyn
