#pragma once
/// \file types.hpp
/// Fixed sizes and Eigen types of the ship-lift model, named once (paper 1, Eqs. 11-15).

#include <Eigen/Core>
#include <complex>

#include "liftdyn/constants.hpp"
#include "liftdyn/enum_names.hpp"

namespace liftdyn {

/// Degrees of freedom of paper 1's model: phi1, phi2, alpha, theta, y1, y2, y3 (Eqs. 11-12).
inline constexpr int kNumDof = 7;
/// States of the first-order form, Eq. (15): a velocity and a position per degree of freedom.
inline constexpr int kNumStates = 2 * kNumDof;
/// Degree of the characteristic polynomial of the state matrix, Eq. (16).
inline constexpr int kPolynomialDegree = kNumStates;

/// The degrees of freedom in the order of Eq. (15).
/// Eqs. (11.1) and (12) are the model: y1 is the chamber's vertical displacement, y2 and y3 the two
/// counterweight groups (the paper's nomenclature list names them otherwise; see docs/model.md).
enum class Dof : int { kPhi1 = 0, kPhi2, kAlpha, kTheta, kY1, kY2, kY3 };

/// Index of the velocity of `dof` in the state vector of Eq. (15): X = [phi1', phi1, phi2', phi2, ...].
constexpr int velocity_index(Dof dof) { return 2 * static_cast<int>(dof); }
/// Index of the position of `dof` in the state vector of Eq. (15).
constexpr int position_index(Dof dof) { return 2 * static_cast<int>(dof) + 1; }

using DofMatrix = Eigen::Matrix<double, kNumDof, kNumDof>;
using DofVector = Eigen::Matrix<double, kNumDof, 1>;
using StateMatrix = Eigen::Matrix<double, kNumStates, kNumStates>;
using StateVector = Eigen::Matrix<double, kNumStates, 1>;
using ComplexStateVector = Eigen::Matrix<std::complex<double>, kNumStates, 1>;
/// Coefficients b0..b14 of the monic characteristic polynomial sum_i b_i r^(14-i), Eq. (16).
using PolynomialCoefficients = Eigen::Matrix<double, kPolynomialDegree + 1, 1>;

}  // namespace liftdyn

namespace liftdyn {

/// Names of Dof (enum_names.hpp).
template <>
struct EnumNames<Dof> {
  static constexpr const char* kWhat = "degree of freedom";
  static constexpr std::array kEntries{std::pair{Dof::kPhi1, "phi1"},   std::pair{Dof::kPhi2, "phi2"},
                                       std::pair{Dof::kAlpha, "alpha"}, std::pair{Dof::kTheta, "theta"},
                                       std::pair{Dof::kY1, "y1"},       std::pair{Dof::kY2, "y2"},
                                       std::pair{Dof::kY3, "y3"}};
};

}  // namespace liftdyn
