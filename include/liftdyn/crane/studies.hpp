#pragma once
/// \file studies.hpp
/// The studies of paper 2 built on single manoeuvres: the integration constants of Tables 1-2, every
/// method planned side by side (with the optimal plan at both of the paper's times), and the
/// independent cross-checks of an optimal plan (closed form (25)-(28) and shooting against the exact
/// solution through the matrix exponential).

#include <optional>
#include <string>
#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/field_table.hpp"

namespace liftdyn::crane {

/// Rope lengths [m] and trolley speeds [m/s] of paper 2, Tables 1-2 (the speeds 3, 3.78, 4.8 km/h).
inline constexpr double kTableLengths[] = {6.0, 7.0, 8.0};
inline constexpr double kTableSpeeds[] = {5.0 / 6.0, 1.05, 4.0 / 3.0};

/// One row of Tables 1-2.
struct ConstantsRow {
  double L = 0.0;  ///< Rope length [m].
  double V = 0.0;  ///< Trolley speed [m/s].
  double T = 0.0;  ///< Manoeuvre time T = T_factor 2 pi sqrt(L/g) [s].
  IntegrationConstants C;
};

/// The integration constants C1..C6 for every L of kTableLengths and V of kTableSpeeds (rows L-major),
/// T = T_factor times the period (1: Table 1, 0.75: Table 2). Throws std::invalid_argument naming
/// T_factor when it is not finite and > 0, or when the boundary-value problem is ill-conditioned for
/// some L (condition number above kMaxBoundaryConditionNumber).
std::vector<ConstantsRow> integration_constants_table(double T_factor, Task task);

/// Paper 2's times of the optimal plan in units of the period 2 pi sqrt(L/g): Table 1 and Table 2
/// (the digital method's manoeuvre time).
inline constexpr double kTable1TimeFactor = 1.0;
inline constexpr double kTable2TimeFactor = 0.75;

/// One plan per method of kAllMethods, in that order, from `request` (its method is ignored; its
/// model, if any, is the plant of the optimal plans only, the others being designed for the
/// pendulum). The optimal plan uses request.T or, when it is empty, T = kTable1TimeFactor periods; in
/// that case and when `with_table2_time`, a next plan is optimal at kTable2TimeFactor periods, so each
/// paper method has an optimal plan of its own duration beside it. With `with_time_optimal` and
/// request.u_max, the last plan is the time-optimal one under that bound. Throws like
/// plan_manoeuvre(), and like require_planned() for a plan that is not usable.
std::vector<Manoeuvre> plan_every_method(const ManoeuvreRequest& request, bool with_table2_time,
                                         bool with_time_optimal = false);

/// One plan of plan_each_method(): the manoeuvre, or why it cannot be used.
struct MethodPlan {
  ManoeuvreRequest request;            ///< The request as planned (its method and T).
  std::optional<Manoeuvre> manoeuvre;  ///< Empty when plan_manoeuvre() refused the request.
  std::string problem;  ///< Empty when the plan is usable; else the refusal or require_planned()'s sentence.
  bool usable() const { return problem.empty(); }
};

/// The plans of plan_every_method(), in the same order, each with its own outcome: a method that is
/// refused (a bound a piecewise method cannot meet) or fails numerically leaves the others planned.
std::vector<MethodPlan> plan_each_method(const ManoeuvreRequest& request, bool with_table2_time,
                                         bool with_time_optimal = false);

/// An optimal plan checked two independent ways.
struct OptimalCrossCheck {
  double condition_number = 0.0;   ///< Of the boundary-value problem [-].
  IntegrationConstants constants;  ///< C1..C6 of Eqs. (25)-(28) for the plan's task, V, T.
  double closed_form_max_deviation =
      0.0;                   ///< Largest |closed form - exact| of psi, psi', v, u on the summary grid.
  OptimalShooting shooting;  ///< The same problem solved by shooting.
  double costate_max_deviation = 0.0;  ///< Largest |lambda(0) shooting - lambda(0) exact|.
  double shooting_cost = 0.0;          ///< Eq. (8) of the shooting solution.
};

/// The cross-checks of a kOptimal manoeuvre; throws std::invalid_argument for another method.
OptimalCrossCheck cross_check_optimal(const Manoeuvre& manoeuvre);

}  // namespace liftdyn::crane

namespace liftdyn {

/// The columns of `pendulum constants`: L [m], V [m/s], C1..C6 [SI] (T follows from L and the table's
/// T_factor and is no column).
template <>
const FieldTable<crane::ConstantsRow>& field_table<crane::ConstantsRow>();

}  // namespace liftdyn
