#pragma once
/// \file manoeuvre.hpp
/// One braking or acceleration manoeuvre of the trolley planned by any of the anti-sway methods
/// (paper 2's adaptive, digital and optimal damping, and the ZV, ZVD and EI input shapers), its
/// trajectory (psi, psi', v, u, F_d), its summary (T, cost of Eq. 8, peak sway, residual sway, peak
/// drive force) and its robustness to an error in the rope length.

#include <optional>
#include <string>
#include <vector>

#include "liftdyn/crane/damping.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/optimal_control.hpp"
#include "liftdyn/crane/pendulum.hpp"
#include "liftdyn/crane/sway_model.hpp"
#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"

namespace liftdyn::crane {

/// Anti-sway methods.
enum class Method {
  kAdaptive,     ///< Paper 2 Eqs. (17)-(19).
  kDigital,      ///< Paper 2 Eqs. (20)-(24).
  kOptimal,      ///< Paper 2 Eqs. (8)-(13), (25)-(28).
  kZv,           ///< ZV-shaped ramp (damping.hpp).
  kZvd,          ///< ZVD-shaped ramp.
  kEi,           ///< EI-shaped ramp.
  kTimeOptimal,  ///< Bang-bang, shortest T under u_max (time_optimal.hpp); needs u_max.
};

/// The six fixed-T-free methods compared by default, in the order above (kTimeOptimal needs u_max).
inline constexpr Method kAllMethods[] = {Method::kAdaptive, Method::kDigital, Method::kOptimal,
                                         Method::kZv,       Method::kZvd,     Method::kEi};

/// What to plan.
struct ManoeuvreRequest {
  Task task = Task::kBrake;
  Method method = Method::kAdaptive;
  Pendulum pendulum;  ///< The rope length the plan assumes.
  double V = 0.0;     ///< Stationary trolley speed V_t [m/s], >= 0, Eqs. (6)-(7).
  /// Manoeuvre time [s] > 0: required by kOptimal, ignored by the others (their T follows from L).
  std::optional<double> T;
  /// Limit on |u| [m/s^2] > 0 that the plan must respect (see damping.hpp for how each method does;
  /// kOptimal solves the bounded problem of optimal_control.hpp when the bound is active).
  std::optional<double> u_max;
  /// The plant for kOptimal when it is not paper 2's linear constant-length pendulum (nonlinear,
  /// varying length, sway_model.hpp): the optimal control is then found by shooting on it. The other
  /// methods are always designed for `pendulum`.
  std::optional<SwayModel> model;
};

/// Outcome of plan_manoeuvre(): numerical outcomes of a valid request.
enum class PlanStatus {
  kPlanned,         ///< The plan is usable.
  kIllConditioned,  ///< kOptimal: the boundary-value problem's condition number exceeds
                    ///< kMaxBoundaryConditionNumber or overflows (T too short or too long for L).
  kInfeasible,      ///< kOptimal with u_max: no zero-sway control fits the bound in T (see
                    ///< Manoeuvre::shortest_feasible_T); kTimeOptimal: no solution found.
  kNotConverged,    ///< kOptimal on a bounded or non-paper model: shooting did not converge.
};

/// A planned manoeuvre: the command on [0, T] and what is needed to evaluate it.
struct Manoeuvre {
  ManoeuvreRequest request;
  double T = 0.0;           ///< Duration [s].
  SwayState start;          ///< [0, 0, v_start].
  PiecewiseControl stages;  ///< The command of every method except kOptimal.
  OptimalSolution optimal;  ///< kOptimal only: the exact solution of the BVP (13) (unbounded).
  /// kOptimal with an active bound or a non-paper model: the shooting solution, used instead of
  /// `optimal` for the trajectory, cost and residuals.
  std::optional<OptimalControl> controlled;
  PlanStatus status = PlanStatus::kPlanned;
  /// kInfeasible: the shortest T [s] at which the bound is feasible (NaN if unknown).
  double shortest_feasible_T = std::numeric_limits<double>::quiet_NaN();
};

/// Plans the manoeuvre. Numerical outcomes are in Manoeuvre::status. Throws std::invalid_argument
/// naming the value for L <= 0, V < 0, T <= 0 or a missing T (optimal), u_max <= 0 or missing
/// (time-optimal), or a limit on |u| a piecewise method cannot meet (damping.hpp).
Manoeuvre plan_manoeuvre(const ManoeuvreRequest& request);

/// Throws std::invalid_argument unless manoeuvre.status is kPlanned, with one sentence naming the
/// request's L, V, T and u_max and the reason (the condition number, the shortest feasible T, the
/// shooting report): the CLI's error message and the Python binding's ValueError.
void require_planned(const Manoeuvre& manoeuvre);

/// One point of the trajectory of the planned pendulum.
struct MotionPoint {
  double t = 0.0;        ///< Time [s].
  double psi = 0.0;      ///< Sway angle [rad].
  double psi_dot = 0.0;  ///< Sway rate [rad/s].
  double v = 0.0;        ///< Trolley velocity [m/s].
  double u = 0.0;        ///< Trolley acceleration [m/s^2] (right-continuous; at t = T the last stage's).
  double F_d = 0.0;      ///< Drive force [N], pendulum.hpp drive_force().
};

/// The point at time t in [0, T].
MotionPoint motion_at(const Manoeuvre& manoeuvre, const TrolleyData& trolley, double t);

/// Points at t = 0, dt, 2 dt, ... below T, and t = T. Throws std::invalid_argument for dt <= 0 or
/// more than kMaxSamples points.
std::vector<MotionPoint> sample_manoeuvre(const Manoeuvre& manoeuvre, const TrolleyData& trolley, double dt);

/// The sampling step [s] of a trajectory unless the caller chooses one (`pendulum brake --dt`, Python's
/// Manoeuvre.sample(dt)): 0.01 s, some 500 points per period of a 7 m rope.
inline constexpr double kDefaultSampleStep = 0.01;

/// Largest number of points sample_manoeuvre() returns.
inline constexpr long kMaxSamples = 10'000'000;

/// State [psi, psi', v] at t = T of a pendulum of length actual.L (possibly not the planned one)
/// driven by the planned command; exact (Eqs. 15-16 stage by stage, or the matrix exponential of the
/// state-costate system coupled to the actual pendulum for kOptimal).
SwayState terminal_state(const Manoeuvre& manoeuvre, const Pendulum& actual);

/// Residual sway amplitude sqrt(psi^2 + (psi'/k)^2) [rad] at T when the actual rope length is
/// L (1 + length_error); length_error > -1.
double residual_sway(const Manoeuvre& manoeuvre, double length_error);

/// Summary of a manoeuvre.
struct ManoeuvreSummary {
  double T = 0.0;                 ///< Duration [s].
  double cost = 0.0;              ///< Integral of (psi^2 + psi'^2 + u^2)/2 over [0, T], Eq. (8), exact.
  double psi_max = 0.0;           ///< Peak |psi| [rad] (sampled, see kSummaryPointsPerPeriod).
  double u_peak = 0.0;            ///< Peak |u| [m/s^2].
  double F_max = 0.0;             ///< Peak |F_d| [N] (sampled).
  double residual_psi = 0.0;      ///< psi(T) [rad], exact.
  double residual_psi_dot = 0.0;  ///< psi'(T) [rad/s], exact.

  /// False when any value overflowed (extreme V or L).
  bool finite() const;
};

/// Sampling density of the peaks psi_max and F_max: points per natural period, within every stage
/// (both ends included, with the stage's u) or over [0, T] for kOptimal. The sampled peak of a
/// sinusoid is then low by at most (2 pi / 512)^2 / 8, about 2e-5 relative.
inline constexpr int kSummaryPointsPerPeriod = 512;

ManoeuvreSummary summarize(const Manoeuvre& manoeuvre, const TrolleyData& trolley);

/// summarize(), throwing std::invalid_argument("L 1e+300 m with V 1 m/s is out of range: the manoeuvre's
/// cost or peaks overflow") when a value is not finite (extreme L or V; the names in `spelling`).
ManoeuvreSummary checked_summary(const Manoeuvre& manoeuvre, const TrolleyData& trolley,
                                 OptionSpelling spelling);

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::Method (enum_names.hpp).
template <>
struct EnumNames<crane::Method> {
  static constexpr const char* kWhat = "method";
  static constexpr std::array kEntries{std::pair{crane::Method::kAdaptive, "adaptive"},
                                       std::pair{crane::Method::kDigital, "digital"},
                                       std::pair{crane::Method::kOptimal, "optimal"},
                                       std::pair{crane::Method::kZv, "zv"},
                                       std::pair{crane::Method::kZvd, "zvd"},
                                       std::pair{crane::Method::kEi, "ei"},
                                       std::pair{crane::Method::kTimeOptimal, "time-optimal"}};
};

/// Names of crane::PlanStatus.
template <>
struct EnumNames<crane::PlanStatus> {
  static constexpr const char* kWhat = "plan status";
  static constexpr std::array kEntries{std::pair{crane::PlanStatus::kPlanned, "planned"},
                                       std::pair{crane::PlanStatus::kIllConditioned, "ill-conditioned"},
                                       std::pair{crane::PlanStatus::kInfeasible, "infeasible"},
                                       std::pair{crane::PlanStatus::kNotConverged, "not-converged"}};
};

/// The columns of a trajectory (`pendulum brake|accelerate|time-optimal`): t [s], psi [rad], psi_dot
/// [rad/s], v [m/s], u [m/s^2], F_d [N].
template <>
const FieldTable<crane::MotionPoint>& field_table<crane::MotionPoint>();
/// The summary entries of a manoeuvre: T [s], cost [-], psi_max [rad], u_peak [m/s^2], residual_psi
/// [rad], residual_psi_dot [rad/s], F_max [N].
template <>
const FieldTable<crane::ManoeuvreSummary>& field_table<crane::ManoeuvreSummary>();

}  // namespace liftdyn
