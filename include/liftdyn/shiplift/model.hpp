#pragma once
/// \file model.hpp
/// Mass, damping and stiffness matrices (7x7) of paper 1, Eqs. (11)-(12), and the 14x14 state
/// matrix A of Eq. (14) in the state order of Eq. (15). See docs/model.md for every departure from
/// the printed paper.

#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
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
