#pragma once
/// \file time_optimal.hpp
/// Time-optimal braking and acceleration of the constant-length pendulum under |u| <= u_max (beyond
/// paper 2, whose T is given in advance), and its dual: the smallest peak |u| with which a manoeuvre of
/// given T can end without sway.
///
/// From rest in the sway (psi = psi' = 0), Eq. (3) gives psi(T) = psi'(T) = 0 exactly when
///   int_0^T u cos(k t) dt = int_0^T u sin(k t) dt = 0,  and Eq. (5) gives int_0^T u dt = dv,
/// so every zero-sway manoeuvre is a control with these three moments.
///  - Dual (minimum-norm moment problem, L-infinity): the smallest max|u| over [0, T] is
///    |dv| / D(T), D(T) = min over q in R^2 of int_0^T |1 - q1 cos(k t) - q2 sin(k t)| dt [s], a
///    smooth convex minimisation solved by Newton's method with the exact gradient and Hessian.
///    D is non-decreasing in T (a manoeuvre can be padded with rest), so the shortest feasible T for
///    a bound is the root of D(T) = |dv| / u_max.
///  - Primal (Pontryagin, time-optimal): u = -sign(dv) u_max except on N pulses of the opposite sign,
///    all of equal width w, spaced T_n apart and placed symmetrically about T/2 (the switching function
///    is a constant plus a sinusoid of frequency k). With c = k |dv| / (2 u_max) and y = k w / 2 the
///    three moment conditions reduce to one equation, T = (2 c + 4 N y) / k and
///      sin(c + 2 N y) = 2 N sin(y)     (N odd, a pulse centred at T/2),
///      sin(c + 2 N y) = -2 N sin(y)    (N even, pulses centred at T/2 +- T_n/2, ...),
///    solved in closed form up to one scalar root per N (bracketed, Brent); T_min is the smallest T over
///    N = 0, 1, 2, ... (N = 0 when |dv| / u_max is a whole number of periods: adaptive damping).

#include "liftdyn/crane/damping.hpp"
#include "liftdyn/crane/pendulum.hpp"
#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"

namespace liftdyn::crane {

/// Outcome of the dual minimisation of minimum_peak_acceleration().
enum class DualStatus {
  kConverged,      ///< Gradient below tolerance.
  kMaxIterations,  ///< Newton did not converge; the value is the best found (an upper bound of D).
};

/// The smallest peak |u| of a zero-sway manoeuvre of duration T.
struct PeakBound {
  double u_min = 0.0;  ///< |dv| / D(T) [m/s^2].
  double D = 0.0;      ///< D(T) [s], 0 < D <= T.
  int iterations = 0;  ///< Newton iterations.
  DualStatus status = DualStatus::kConverged;
};

/// Largest phase k T [rad] the dual handles (about 640 natural periods).
inline constexpr double kMaxDualPhase = 4000.0;

/// |dv| / D(T) for the pendulum, |dv| = V [m/s] >= 0 (braking and acceleration alike) and T [s] > 0.
/// Throws std::invalid_argument naming the value for a bad pendulum, V or T, or k T >= kMaxDualPhase.
PeakBound minimum_peak_acceleration(const Pendulum& pendulum, double V, double T);

/// Shortest T [s] at which a zero-sway manoeuvre with |dv| = V fits |u| <= u_max: the root of
/// D(T) = V / u_max by bisection on the dual (relative tolerance 1e-12). Independent of
/// time_optimal(), which finds the same time from the primal side. NaN when that time would exceed
/// kMaxDualPhase / k. Throws for a bad pendulum, V or u_max, and (std::invalid_argument naming V, u_max
/// and L) when that time is below 1e-9 of the natural period (V = 1e-300 m/s, or L = 1e300 m).
double shortest_feasible_time(const Pendulum& pendulum, double V, double u_max);

/// Whether time_optimal() found a bang-bang command.
enum class TimeOptimalStatus {
  kFound,     ///< T_min, the pulses and the stages are filled.
  kNotFound,  ///< No pulse count N up to |dv| / (u_max T_n) + 2 solved (a numerical failure).
};

/// The time-optimal manoeuvre.
struct TimeOptimal {
  TimeOptimalStatus status = TimeOptimalStatus::kNotFound;
  std::string message;            ///< Empty when found, else why not (the largest N tried).
  double T_min = 0.0;             ///< Minimum manoeuvre time [s] (0 for V = 0).
  int pulses = 0;                 ///< N, the number of pulses of the opposite sign.
  double pulse_width = 0.0;       ///< w [s].
  std::vector<double> switching;  ///< Switching times in (0, T_min) [s], ascending (2 N of them).
  PiecewiseControl stages;        ///< The bang-bang command, +-u_max stage by stage.
  bool found() const { return status == TimeOptimalStatus::kFound; }
};

/// Time-optimal braking (Task::kBrake) or acceleration under |u| <= u_max [m/s^2] > 0 for the trolley
/// speed V [m/s] >= 0 (closed form per N, see the file comment). V = 0 gives T_min = 0 and no stages.
/// A numerical failure is status kNotFound with its message. Throws std::invalid_argument naming the value
/// for a bad pendulum, V or u_max, or when V / u_max spans more than 100000 natural periods.
TimeOptimal time_optimal(const Pendulum& pendulum, Task task, double V, double u_max);

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::DualStatus (enum_names.hpp).
template <>
struct EnumNames<crane::DualStatus> {
  static constexpr const char* kWhat = "dual status";
  static constexpr std::array kEntries{std::pair{crane::DualStatus::kConverged, "converged"},
                                       std::pair{crane::DualStatus::kMaxIterations, "max-iterations"}};
};

/// Names of crane::TimeOptimalStatus (enum_names.hpp).
template <>
struct EnumNames<crane::TimeOptimalStatus> {
  static constexpr const char* kWhat = "time-optimal status";
  static constexpr std::array kEntries{std::pair{crane::TimeOptimalStatus::kFound, "found"},
                                       std::pair{crane::TimeOptimalStatus::kNotFound, "not-found"}};
};

/// The entries of `pendulum time-optimal`: T_min [s], pulses, pulse_width [s] (the switching times are
/// a list, no field).
template <>
const FieldTable<crane::TimeOptimal>& field_table<crane::TimeOptimal>();

}  // namespace liftdyn
