#pragma once
/// \file sweep.hpp
/// Parameter studies of paper 1, Figs. 4-7: every critical distance of one lift while one parameter
/// runs over a range, the printed formulas (Eqs. 18, 23, 24, 29, 30) beside the engine's criteria
/// (det S(a) = 0 and max Re(lambda) = 0, critical_distance.hpp).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/progress.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace liftdyn {

/// The lift with one named parameter set (is_parameter_name()). Two names carry paper 1's rope
/// relations: `H` also recomputes K by Eq. (32) from the lift's d (N and E from the lift, else
/// kPaperRopeCount and kPaperRopeModulus), and `d` recomputes K the same way from the lift's H and
/// sets R = kPaperHoistDiameterRatio * d / 2 (hd_lift()). Throws std::invalid_argument for an unknown name,
/// for H or d when the lift lacks the other one, and (Eq. 32) for H or d not > 0. Does not validate.
LiftParameters with_parameter(const LiftParameters& p, const std::string& name, double value);

/// t2 at which the limit t2 -> 0+ of the static criterion is evaluated (the a' of Eqs. 23, 24, 30 by
/// the engine). At t2 = 0 exactly the counterweights are free and det S(a) = 0 for every a; for t2 > 0
/// det S = (t2 K)^2 det S_11 (1 + O(t2)) with S_11 the chamber-and-hoist block (Schur complement), so
/// the root at t2 = 1e-9 differs from the limit by about 1e-9 relatively.
inline constexpr double kVanishingStiffnessRatio = 1e-9;

struct SweepOptions {
  std::string parameter;  ///< The swept parameter (with_parameter()).
  double from = 0.0;      ///< First value, finite.
  double to = 0.0;        ///< Last value, finite, > from.
  int steps = 0;          ///< Number of values, >= 2, equally spaced from `from` to `to` inclusive.
  /// Parameters set before the sweep, in order, by with_parameter() (e.g. {"t1", 3} for one curve of
  /// Fig. 5); the swept parameter is applied last.
  std::vector<std::pair<std::string, double>> fixed;
  ModelVariant variant = ModelVariant::kEq12;
  int threads = 0;  ///< 0 = all cores. The rows do not depend on it (bit for bit).
  /// Only rows [first_row, end_row) of the grid (end_row < 0: to the last), e.g. one MPI rank's share;
  /// each row is the same as in the whole sweep.
  int first_row = 0;
  int end_row = -1;
  /// Reports (points done, points of [first_row, end_row)) on the calling thread (numerics/progress.hpp);
  /// a callback that throws stops the sweep. It changes no row.
  numerics::Progress progress;
};

/// One value of the swept parameter. Every value is empty where it does not exist, and `status`
/// says why; no value is ever NaN.
struct SweepRow {
  double value = 0.0;                   ///< The swept parameter [its SI unit].
  std::optional<double> a_cr_eq18;      ///< Eq. (18) [m]
  std::optional<double> a_prime_eq23;   ///< Eq. (23) [m]
  std::optional<double> a_dprime_eq29;  ///< Eq. (29) [m]
  std::optional<double> a_cr_static;    ///< det S(a) = 0 [m]
  std::optional<double> a_cr_eigen;     ///< max Re(lambda) = 0, the lift's damping [m]
  std::optional<double> eta_eq24;       ///< Eq. (24), a / a' [-] (Fig. 4)
  std::optional<double> eta_static;     ///< a_cr_static / a_cr_static(t2 = 0) [-]: eta by the engine
  std::optional<double> xi_eq30;        ///< Eq. (30), a' / a'' [-] (Fig. 5)
  std::optional<double> xi_static;      ///< a_cr_static(t2 = 0) / a'' [-]: xi by the engine
  std::optional<double> K;              ///< Chamber rope stiffness used [N/m]
  std::optional<double> R;              ///< Hoist radius used [m]
  /// "ok", or "; "-separated reasons: "invalid: <message>" (the parameters fail validation: no value
  /// at all), "eq18: no real value", "eq23: no real value (K R^2 >= (1 + t1) C)", "static: <status>",
  /// "t2 = 0: ..." or "t1 = 0: ..." (S(a) is singular for every a: the static and eigen criteria need
  /// t1 > 0, which anchors the lift's vertical rigid-body motion, and t2 > 0, which holds the
  /// counterweights).
  std::string status;
};

/// The columns of a sweep row, in output order: `value` (the swept parameter; outputs name it after the
/// parameter, in its unit), each critical distance [m], eta and xi [-], K [N/m], R [m], status.
template <>
const FieldTable<SweepRow>& field_table<SweepRow>();

/// The rows of a sweep (all, or [first_row, end_row)), in increasing order of the parameter. Throws
/// std::invalid_argument for an unknown parameter, an empty or inverted range, steps < 2, a fixed setting
/// that fails, or invalid base parameters; a swept value that makes the model invalid gives a row with status
/// "invalid: ...".
std::vector<SweepRow> run_sweep(const LiftParameters& base, const SweepOptions& options);

}  // namespace liftdyn
