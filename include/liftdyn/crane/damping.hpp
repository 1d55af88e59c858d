#pragma once
/// \file damping.hpp
/// Piecewise-constant anti-sway commands for the constant-length pendulum: adaptive damping
/// (paper 2, Eqs. 17-19), digital damping (Eqs. 20-24) with a solver of the stage equations (20), and
/// the input shapers ZV, ZVD and EI (Singer & Seering 1990, paper 2 refs. [24]-[26]).
///
/// Every one of them is a constant-acceleration ramp convolved with a short sequence of impulses:
/// adaptive damping is a single ramp lasting one natural period T_n, digital damping is the ZV shaper
/// (two halves, T_n/2 apart) applied to a ramp of T_n/4 (so the middle stage is the coasting gap
/// t_II), ZVD and EI use three impulses. That single construction, shape_ramp(), builds all of them.

#include <optional>
#include <string>
#include <vector>

#include "liftdyn/crane/pendulum.hpp"
#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"

namespace liftdyn::crane {

/// One stage of constant trolley acceleration.
struct ControlStage {
  double duration = 0.0;  ///< Stage length [s], >= 0.
  double u = 0.0;         ///< Trolley acceleration during the stage [m/s^2].
};

/// A command made of consecutive constant-acceleration stages starting at t = 0.
using PiecewiseControl = std::vector<ControlStage>;

/// Total duration of the command [s].
double total_duration(const PiecewiseControl& control);
/// Largest |u| of the command [m/s^2].
double peak_acceleration(const PiecewiseControl& control);
/// State at the end of the command, from x0, for a pendulum of length pendulum.L (exact, Eqs. 15-16).
SwayState terminal_state(const Pendulum& pendulum, const PiecewiseControl& control, const SwayState& x0);
/// Cost of Eq. (8) of the command from x0 (exact, stage by stage).
double control_cost(const Pendulum& pendulum, const PiecewiseControl& control, const SwayState& x0);

/// An impulse of a shaper: amplitude A_i [-] at time t_i [s]; amplitudes of a shaper sum to 1.
struct ShaperImpulse {
  double amplitude = 0.0;
  double time = 0.0;
};

/// The ramp of duration t_ramp [s] > 0 that changes the velocity by dv [m/s], convolved with the
/// impulses (sorted by time, t_0 = 0). The result has peak |u| <= |dv| / t_ramp because the
/// amplitudes are positive and sum to 1. Throws std::invalid_argument for t_ramp <= 0.
PiecewiseControl shape_ramp(const std::vector<ShaperImpulse>& impulses, double dv, double t_ramp);

/// Input shapers for an undamped pendulum (Singer & Seering 1990).
enum class Shaper {
  kZv,   ///< Zero vibration: 1/2, 1/2 at 0, T_n/2.
  kZvd,  ///< Zero vibration and derivative: 1/4, 1/2, 1/4 at 0, T_n/2, T_n.
  kEi,   ///< Extra insensitive, vibration tolerance V_tol: (1+V)/4, (1-V)/2, (1+V)/4 at 0, T_n/2, T_n.
};

/// Tolerated residual vibration of the EI shaper at the design frequency, 5 % (Singer & Seering).
inline constexpr double kEiVibrationTolerance = 0.05;

/// Impulses of `shaper` for the natural period of `pendulum`.
std::vector<ShaperImpulse> shaper_impulses(Shaper shaper, const Pendulum& pendulum);

/// Adaptive damping, paper 2 Eqs. (17)-(19): constant acceleration dv / T over T = n T_n,
/// n = 1 (the paper's T = 2 pi sqrt(L/g)) unless u_max [m/s^2] requires the smallest integer n with
/// |dv| / (n T_n) <= u_max (cos(kT) = 1 holds for every kT = 2 pi n, paper 2 after Eq. 18).
/// Throws std::invalid_argument for u_max <= 0.
PiecewiseControl adaptive_damping(const Pendulum& pendulum, double dv, std::optional<double> u_max = {});

/// Digital damping, paper 2 Eqs. (20)-(24): three stages t_I, t_II, t_III with accelerations
/// dv / (2 t_I), 0, dv / (2 t_III). Without u_max the paper's equal stages t = (pi/2) sqrt(L/g),
/// T = (3 pi/2) sqrt(L/g), Eq. (24). With u_max the first and third stages lengthen to
/// t_I = t_III = |dv| / (2 u_max) and t_II = T_n/2 - t_I, which stays on the solution family
/// k (t_I + t_II) = pi of Eq. (20) for K = 1; a limit that needs t_I > T_n/2 cannot be met by three
/// stages and throws std::invalid_argument naming the values.
PiecewiseControl digital_damping(const Pendulum& pendulum, double dv, std::optional<double> u_max = {});

/// Input-shaped ramp: `shaper` applied to a ramp of t_r = max(T_n/4, |dv| / u_max), so that without a
/// limit ZV reproduces the paper's digital damping. Throws std::invalid_argument for u_max <= 0.
PiecewiseControl shaped_command(Shaper shaper, const Pendulum& pendulum, double dv,
                                std::optional<double> u_max = {});

/// Outcome of solve_digital_stages().
enum class StageSolveStatus {
  kConverged,         ///< |residual of (20)| <= residual_tolerance.
  kMaxIterations,     ///< Not converged within max_iterations.
  kSingularJacobian,  ///< Newton matrix (numerically) rank deficient.
  kNonPositiveStage,  ///< Converged to a root with t_I <= 0 or t_II < 0.
};

/// Options of the stage-equation solver (Gauss-Newton on Eq. 20 in the phases k t).
struct StageSolveOptions {
  int max_iterations = 50;
  /// Stop when the Euclidean norm of the two residuals of (20) is <= this. The terms of (20) are of
  /// order K + 1, so 1e-14 is a few units of double rounding (2.2e-16) per term.
  double residual_tolerance = 1e-14;
};

/// Durations of the three stages of digital damping and the solver's report.
struct DigitalStages {
  double t1 = 0.0;             ///< t_I [s].
  double t2 = 0.0;             ///< t_II [s] (coasting, u = 0).
  double t3 = 0.0;             ///< t_III = K t_I [s].
  double residual_norm = 0.0;  ///< Norm of the residuals of Eq. (20) at the solution [-].
  int iterations = 0;
  StageSolveStatus status = StageSolveStatus::kMaxIterations;
};

/// Residuals of paper 2 Eq. (20) for phases x = k t_I, y = k t_II and K = t_III / t_I:
/// [K cos(x+y+Kx) - K cos(y+Kx) + cos(Kx) - 1, K sin(x+y+Kx) - K sin(y+Kx) + sin(Kx)].
Eigen::Vector2d stage_equation_residual(double x, double y, double K);

/// Solves Eq. (20) for t_I and t_II given K = t_III / t_I > 0, by Gauss-Newton from the guesses
/// [s]. For K = 1 the roots of (20) form the whole line k (t_I + t_II) = pi (the Jacobian is singular
/// there), so, as the paper does for Eq. (21), the solver then imposes t_II = t_I and solves for one
/// phase alpha = k t (pi/2 from guesses near it). For K != 1 the magnitudes of the two ramps must
/// satisfy |sin(K x / 2)| = K |sin(x / 2)|, which has no root with 0 < x < 2 pi: every stage
/// solution with K != 1 has a first stage longer than one natural period (e.g. K = 2/3 gives
/// x = 6 arccos(1/4)). Throws std::invalid_argument for K <= 0 or guesses <= 0.
DigitalStages solve_digital_stages(const Pendulum& pendulum, double K, double t1_guess, double t2_guess,
                                   const StageSolveOptions& options = {});

}  // namespace liftdyn::crane

namespace liftdyn {

/// Names of crane::Shaper (enum_names.hpp).
template <>
struct EnumNames<crane::Shaper> {
  static constexpr const char* kWhat = "shaper";
  static constexpr std::array kEntries{std::pair{crane::Shaper::kZv, "zv"},
                                       std::pair{crane::Shaper::kZvd, "zvd"},
                                       std::pair{crane::Shaper::kEi, "ei"}};
};

/// Names of crane::StageSolveStatus (enum_names.hpp).
template <>
struct EnumNames<crane::StageSolveStatus> {
  static constexpr const char* kWhat = "stage-solve status";
  static constexpr std::array kEntries{
      std::pair{crane::StageSolveStatus::kConverged, "converged"},
      std::pair{crane::StageSolveStatus::kMaxIterations, "max-iterations"},
      std::pair{crane::StageSolveStatus::kSingularJacobian, "singular-jacobian"},
      std::pair{crane::StageSolveStatus::kNonPositiveStage, "non-positive-stage"}};
};

/// The columns of a stages table (`pendulum brake|accelerate|time-optimal`): duration [s], u [m/s^2].
template <>
const FieldTable<crane::ControlStage>& field_table<crane::ControlStage>();

}  // namespace liftdyn
