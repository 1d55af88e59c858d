#include "liftdyn/shiplift/model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "internal/argument_checks.hpp"

namespace liftdyn {
namespace {

constexpr int idx(Dof d) { return static_cast<int>(d); }

}  // namespace

SecondOrderSystem assemble_second_order(const LiftParameters& p, double a, ModelVariant variant) {
  p.validate();
  detail::require_positive("assemble_second_order", "a", a);
  const double J = p.J1 + p.J2;                   // hoist + pulley inertia, Eqs. (12.1)-(12.2)
  const double Jc = p.J3 + 2.0 * p.Js;            // chamber pitch inertia with the sloshing water, Eq. (12.3)
  const double ws2 = p.sloshing_omega_squared();  // 10 g h / L^2, Eq. (5)
  const double K = p.K, R = p.R, C = p.C, t2 = p.t2, Cs = p.Cs;
  // Appendix A lets the counterweight ropes stretch with the pitch too: t2 K (R phi + y -/+ a alpha / 2).
  const double cw_pitch = variant == ModelVariant::kAppendixA ? 1.0 : 0.0;
  const double rope_pitch = 1.0 + cw_pitch * t2;  // the factor (1 + t2) of C4, C5, C7

  SecondOrderSystem s;
  s.M.setZero();
  s.D.setZero();
  s.S.setZero();
  const int f1 = idx(Dof::kPhi1), f2 = idx(Dof::kPhi2), al = idx(Dof::kAlpha), th = idx(Dof::kTheta);
  const int y1 = idx(Dof::kY1), y2 = idx(Dof::kY2), y3 = idx(Dof::kY3);

  s.M.diagonal() << J, J, Jc, Jc, p.m1, p.m2, p.m2;
  s.D(f1, f1) = s.D(f2, f2) = p.gamma1;
  s.D(al, al) = p.gamma2;
  s.D(th, al) = p.gamma2;  // Eq. (12.4): the sloshing row carries gamma2 alpha'
  s.D(y1, y1) = s.D(y2, y2) = s.D(y3, y3) = p.gamma3;

  // Eqs. (12.1), (12.2): hoists, chamber ropes K, counterweight ropes t2 K, shafts C and t1 C.
  const double k_phi = p.hoist_stiffness();
  s.S(f1, f1) = k_phi;
  s.S(f1, f2) = -C;
  s.S(f1, al) = -0.5 * a * K * R * rope_pitch;
  s.S(f1, y1) = -K * R;
  s.S(f1, y2) = t2 * K * R;
  s.S(f2, f2) = k_phi;
  s.S(f2, f1) = -C;
  s.S(f2, al) = 0.5 * a * K * R * rope_pitch;
  s.S(f2, y1) = -K * R;
  s.S(f2, y3) = t2 * K * R;

  // Eq. (12.3): chamber pitch; rope torque -(a/2) K (...) + (a/2) K (...), overturning -Cs (alpha - theta),
  // hydrodynamic term -Js (10 g h / L^2) theta from eliminating theta'' with Eq. (5).
  s.S(al, f1) = -0.5 * a * K * R * rope_pitch;
  s.S(al, f2) = 0.5 * a * K * R * rope_pitch;
  s.S(al, al) = 0.5 * a * a * K * rope_pitch - Cs;
  s.S(al, th) = Cs - p.Js * ws2;
  s.S(al, y2) = -0.5 * a * t2 * K * cw_pitch;
  s.S(al, y3) = 0.5 * a * t2 * K * cw_pitch;

  // Eq. (12.4) with (J3 + Js) in place of the printed (Js + Js): it is Eq. (12.3) rewritten with
  // theta'' = alpha'' - (10 g h / L^2) theta (Eq. 5), so row theta = row alpha + Jc ws2 e_theta.
  s.S.row(th) = s.S.row(al);
  s.S(th, th) = (p.J3 + p.Js) * ws2 + Cs;

  // Eqs. (12.5)-(12.7): chamber heave (F = 0 by Eq. 13) and the two counterweight groups.
  s.S(y1, f1) = -K * R;
  s.S(y1, f2) = -K * R;
  s.S(y1, y1) = 2.0 * K;
  s.S(y2, f1) = t2 * K * R;
  s.S(y2, al) = -0.5 * a * t2 * K * cw_pitch;
  s.S(y2, y2) = t2 * K;
  s.S(y3, f2) = t2 * K * R;
  s.S(y3, al) = 0.5 * a * t2 * K * cw_pitch;
  s.S(y3, y3) = t2 * K;
  if (!s.S.allFinite() || !s.D.allFinite() || !s.M.allFinite()) {
    throw std::invalid_argument(fmt::format(
        "assemble_second_order: a = {:g} m makes the model matrices overflow (non-finite entries)", a));
  }
  return s;
}

StateMatrix state_matrix(const SecondOrderSystem& system) {
  StateMatrix A = StateMatrix::Zero();
  const DofVector inv_m = system.M.diagonal().cwiseInverse();
  for (int i = 0; i < kNumDof; ++i) {
    const int vi = 2 * i, qi = 2 * i + 1;
    for (int j = 0; j < kNumDof; ++j) {
      A(vi, 2 * j) = -inv_m(i) * system.D(i, j);
      A(vi, 2 * j + 1) = -inv_m(i) * system.S(i, j);
    }
    A(qi, vi) = 1.0;  // q_i' = v_i
  }
  return A;
}

StateMatrix state_matrix(const LiftParameters& p, double a, ModelVariant variant) {
  return state_matrix(assemble_second_order(p, a, variant));
}

}  // namespace liftdyn
