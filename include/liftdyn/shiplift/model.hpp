#pragma once
/// \file model.hpp
/// Mass, damping and stiffness matrices (7x7) of paper 1, Eqs. (11)-(12), and the 14x14 state
/// matrix A of Eq. (14) in the state order of Eq. (15). See docs/model.md for every departure from
/// the printed paper.
///
/// The assembly is a template on the scalar type (assemble_model()): the double API below, forward-mode
/// AD with numerics::Dual<N> (shiplift/sensitivity.hpp), the complex step and a long double check all run
/// the same code.

#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/determinant.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// Which coupling of the counterweight ropes to the chamber pitch the model uses.
enum class ModelVariant {
  /// Eqs. (12) with the corrections of docs/model.md (default): the counterweight ropes do not see
  /// the pitch angle, as the energies of Eq. (11.1) state.
  kEq12,
  /// Appendix A's matrix: the counterweight ropes also stretch by -/+ a alpha / 2 (the factors
  /// 1 + t2 in C4, C5, C7 and a t2 K / 2 in C11, C15).
  kAppendixA,
};

/// The second-order form M q'' + D q' + S q = 0, q = [phi1, phi2, alpha, theta, y1, y2, y3].
struct SecondOrderSystem {
  DofMatrix M;  ///< Mass matrix, diagonal [kg or kg m^2].
  DofMatrix D;  ///< Damping matrix [N s/m, N m s/rad].
  DofMatrix S;  ///< Stiffness matrix [N/m, N m/rad]; not symmetric (the sloshing row, Eq. 5).
};

/// Assembles M, D and S of Eqs. (12.1)-(12.7) for the distance of the lifting points `a` [m].
/// Throws std::invalid_argument when the parameters are invalid, a is not finite and > 0, or a is so
/// large that an entry overflows.
SecondOrderSystem assemble_second_order(const LiftParameters& p, double a,
                                        ModelVariant variant = ModelVariant::kEq12);

/// The state matrix A of Eq. (14): X' = A X with X ordered as Eq. (15).
StateMatrix state_matrix(const SecondOrderSystem& system);
/// Shorthand for state_matrix(assemble_second_order(p, a, variant)).
StateMatrix state_matrix(const LiftParameters& p, double a, ModelVariant variant = ModelVariant::kEq12);

/// A 7x7 matrix of the second-order form over any scalar.
template <class T>
using DofArray = numerics::SquareArray<T, static_cast<std::size_t>(kNumDof)>;

/// M, D and S of Eqs. (12.1)-(12.7) over any scalar.
template <class T>
struct SecondOrderArrays {
  DofArray<T> M, D, S;
};

/// Assembles M, D and S for inputs x and distance a [m] over any scalar T with + - * / and construction
/// from double. No validation (assemble_second_order() validates); a = 0 is allowed (det S(0) = c0 of
/// static_criterion.hpp).
template <class T>
SecondOrderArrays<T> assemble_model(const ModelInputs<T>& x, const T& a, ModelVariant variant) {
  constexpr auto f1 = static_cast<std::size_t>(Dof::kPhi1), f2 = static_cast<std::size_t>(Dof::kPhi2);
  constexpr auto al = static_cast<std::size_t>(Dof::kAlpha), th = static_cast<std::size_t>(Dof::kTheta);
  constexpr auto y1 = static_cast<std::size_t>(Dof::kY1), y2 = static_cast<std::size_t>(Dof::kY2);
  constexpr auto y3 = static_cast<std::size_t>(Dof::kY3);
  const T J = x.J1 + x.J2;                                    // hoist + pulley inertia, Eqs. (12.1)-(12.2)
  const T Jc = x.J3 + 2.0 * x.Js;                             // chamber pitch inertia with the sloshing water
  const T ws2 = 10.0 * kStandardGravity * x.h / (x.L * x.L);  // 10 g h / L^2, Eq. (5)
  const T &K = x.K, &R = x.R, &C = x.C, &t2 = x.t2, &Cs = x.Cs;
  // Appendix A lets the counterweight ropes stretch with the pitch too: t2 K (R phi + y -/+ a alpha / 2).
  const double cw_pitch = variant == ModelVariant::kAppendixA ? 1.0 : 0.0;
  const T rope_pitch = 1.0 + cw_pitch * t2;  // the factor (1 + t2) of C4, C5, C7
  const T zero(0.0);

  SecondOrderArrays<T> s;
  for (auto* m : {&s.M, &s.D, &s.S}) {
    for (auto& row : *m) row.fill(zero);
  }
  s.M[f1][f1] = s.M[f2][f2] = J;
  s.M[al][al] = s.M[th][th] = Jc;
  s.M[y1][y1] = x.m1;
  s.M[y2][y2] = s.M[y3][y3] = x.m2;
  s.D[f1][f1] = s.D[f2][f2] = x.gamma1;
  s.D[al][al] = x.gamma2;
  s.D[th][al] = x.gamma2;  // Eq. (12.4): the sloshing row carries gamma2 alpha'
  s.D[y1][y1] = s.D[y2][y2] = s.D[y3][y3] = x.gamma3;

  // Eqs. (12.1), (12.2): hoists, chamber ropes K, counterweight ropes t2 K, shafts C and t1 C.
  const T k_phi = K * R * R * (1.0 + t2) + (1.0 + x.t1) * C;  // LiftParameters::hoist_stiffness()
  const T rope_arm = 0.5 * a * K * R * rope_pitch;
  s.S[f1][f1] = s.S[f2][f2] = k_phi;
  s.S[f1][f2] = s.S[f2][f1] = -1.0 * C;
  s.S[f1][al] = s.S[al][f1] = -1.0 * rope_arm;
  s.S[f2][al] = s.S[al][f2] = rope_arm;
  s.S[f1][y1] = s.S[f2][y1] = s.S[y1][f1] = s.S[y1][f2] = -1.0 * K * R;
  s.S[f1][y2] = s.S[f2][y3] = s.S[y2][f1] = s.S[y3][f2] = t2 * K * R;

  // Eq. (12.3): chamber pitch; rope torque -(a/2) K (...) + (a/2) K (...), overturning -Cs (alpha - theta),
  // hydrodynamic term -Js (10 g h / L^2) theta from eliminating theta'' with Eq. (5).
  s.S[al][al] = 0.5 * a * a * K * rope_pitch - Cs;
  s.S[al][th] = Cs - x.Js * ws2;
  const T cw_arm = 0.5 * a * t2 * K * cw_pitch;
  s.S[al][y2] = s.S[y2][al] = -1.0 * cw_arm;
  s.S[al][y3] = s.S[y3][al] = cw_arm;

  // Eq. (12.4) with (J3 + Js) in place of the printed (Js + Js): it is Eq. (12.3) rewritten with
  // theta'' = alpha'' - (10 g h / L^2) theta (Eq. 5), so row theta = row alpha + Jc ws2 e_theta.
  s.S[th] = s.S[al];
  s.S[th][th] = (x.J3 + x.Js) * ws2 + Cs;

  // Eqs. (12.5)-(12.7): chamber heave (F = 0 by Eq. 13) and the two counterweight groups.
  s.S[y1][y1] = 2.0 * K;
  s.S[y2][y2] = s.S[y3][y3] = t2 * K;
  return s;
}

/// The state matrix of Eq. (14) over any scalar, X ordered as Eq. (15).
template <class T>
numerics::SquareArray<T, static_cast<std::size_t>(kNumStates)> state_matrix_of(
    const SecondOrderArrays<T>& s) {
  numerics::SquareArray<T, static_cast<std::size_t>(kNumStates)> A;
  for (auto& row : A) row.fill(T(0.0));
  for (std::size_t i = 0; i < static_cast<std::size_t>(kNumDof); ++i) {
    const T inv_m = 1.0 / s.M[i][i];
    for (std::size_t j = 0; j < static_cast<std::size_t>(kNumDof); ++j) {
      A[2 * i][2 * j] = -1.0 * inv_m * s.D[i][j];
      A[2 * i][2 * j + 1] = -1.0 * inv_m * s.S[i][j];
    }
    A[2 * i + 1][2 * i] = T(1.0);  // q_i' = v_i
  }
  return A;
}

}  // namespace liftdyn

namespace liftdyn {

/// Names of ModelVariant (enum_names.hpp).
template <>
struct EnumNames<ModelVariant> {
  static constexpr const char* kWhat = "model";
  static constexpr std::array kEntries{std::pair{ModelVariant::kEq12, "eq12"},
                                       std::pair{ModelVariant::kAppendixA, "appendix-a"}};
};

}  // namespace liftdyn
