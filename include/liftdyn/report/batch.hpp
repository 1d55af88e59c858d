#pragma once
/// \file batch.hpp
/// One row of the `batch` check: every critical distance of one lift, from the printed formulas and
/// from the model matrices, beside the published values of paper 1, Table 1. It reads rows of a lifts
/// file (io/lift_data.hpp), so it sits in the report layer, above io (docs/design.md).

#include <optional>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

struct BatchOptions {
  ModelVariant variant = ModelVariant::kEq12;
  /// Fill a_cr_time_damped / a_cr_time_undamped (two time-domain bisections per lift).
  bool time_domain = false;
  /// Integrator of the time-domain bisections (exact by default: the fastest of the three, which agree).
  IntegratorOptions time_integrator = IntegratorOptions{}.with_kind(IntegratorKind::kExact);
};

/// Whether every column of a batch row could be evaluated.
enum class BatchRowStatus {
  kOk,                ///< Every stage ran (a column may still be empty: its own status says why).
  kInvalidInput,      ///< A stage refused the row's data (e.g. K = 1e308 overflows the model matrices).
  kNumericalFailure,  ///< A criterion failed numerically (static, eigen, or a time-domain run gave up).
};
/// Names of BatchRowStatus (enum_names.hpp): "ok", "invalid-input", "numerical-failure".
template <>
struct EnumNames<BatchRowStatus> {
  static constexpr const char* kWhat = "batch row status";
  static constexpr std::array kEntries{std::pair{BatchRowStatus::kOk, "ok"},
                                       std::pair{BatchRowStatus::kInvalidInput, "invalid-input"},
                                       std::pair{BatchRowStatus::kNumericalFailure, "numerical-failure"}};
};

struct BatchRow {
  std::string name;
  double a0 = 0.0;                           ///< [m]
  std::optional<double> a_cr_eq18;           ///< Eq. (18) as printed [m]
  std::optional<double> a_prime_eq23;        ///< Eq. (23) [m]
  double a_dprime_eq29 = 0.0;                ///< Eq. (29) [m]
  CriticalDistance a_cr_static;              ///< det S(a) = 0
  CriticalDistance a_cr_eigen;               ///< max Re(lambda) = 0, the row's damping
  std::optional<double> a_cr_time_damped;    ///< time-domain bisection, the row's damping [m]
  std::optional<double> a_cr_time_undamped;  ///< time-domain bisection, gamma = 0 [m]
  std::optional<double> n_eq18;              ///< a0 / a_cr_eq18
  std::optional<double> n_eigen;             ///< a0 / a_cr_eigen
  /// is_stable() of the spectral verdict at a = a0: true, false (an eigenvalue certainly in the right
  /// half-plane) or unresolved (marginal; also when the verdict stage refused the row's data).
  TriState stable_at_a0 = TriState::kUnresolved;
  /// Whether the time-domain columns were evaluated (BatchOptions::time_domain): their status is
  /// "not-computed" otherwise.
  bool time_domain = false;
  /// Paper 1, Table 1 (the record's pub_* columns; empty where the lifts file has none).
  std::optional<double> pub_a_cr;      ///< [m]
  std::optional<double> pub_a_prime;   ///< [m]
  std::optional<double> pub_a_dprime;  ///< [m]
  std::optional<double> pub_n;         ///< [-]
  /// deviation_percent() of the printed formulas from the published values [%].
  std::optional<double> dev_a_cr_eq18_pct;  ///< a_cr_eq18 from pub_a_cr
  std::optional<double> dev_a_prime_pct;    ///< a_prime_eq23 from pub_a_prime
  std::optional<double> dev_a_dprime_pct;   ///< a_dprime_eq29 from pub_a_dprime
  BatchRowStatus status = BatchRowStatus::kOk;
  /// "<stage>: <what went wrong>" of the first stage that failed, e.g. "eigen: a = 36.2 m makes the
  /// model matrices overflow (non-finite entries)"; the columns of a failed stage and of the stages
  /// after it that need it stay empty. With status ok: empty, or why stable_at_a0 is unresolved
  /// ("verdict at a0: " and unresolved_verdict_cause()).
  std::string message;
};

/// The columns of `liftdyn batch`, in output order: name, a0, each critical distance, the safety factors,
/// stable_at_a0, each value's status ("ok" / "no-real-value" for a formula, the CriticalStatus of a
/// criterion, "found" / "not-found" / "not-computed" for a time-domain bisection), the published values,
/// the deviations (resolution 1e-9 %), status and message.
template <>
const FieldTable<BatchRow>& field_table<BatchRow>();

/// Evaluates the formula and matrix columns for one lift, and the time-domain columns when
/// options.time_domain (they stay empty when a bisection finds no critical distance). Never throws
/// for the row's data: a stage that refuses it or fails sets `status` and `message`, and the other
/// stages still run, so one bad row of a lifts file does not lose the others.
BatchRow evaluate_batch_row(const LiftRecord& record, const BatchOptions& options = {});

/// Relative deviation 100 (engine / published - 1) [%] of an engine value from a published one; empty
/// when either is absent or not finite, the published value is 0, or the ratio overflows.
std::optional<double> deviation_percent(const std::optional<double>& engine,
                                        const std::optional<double>& published);

}  // namespace liftdyn
