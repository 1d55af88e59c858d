#include "liftdyn/report/batch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {
namespace {

/// Runs one stage of a row; a refusal of the row's data becomes the row's status (the first one wins).
template <class Stage>
void attempt(BatchRow& row, const char* stage_name, Stage&& stage) {
  try {
    stage();
  } catch (const std::invalid_argument& e) {
    if (row.status != BatchRowStatus::kOk) return;
    row.status = BatchRowStatus::kInvalidInput;
    row.message = std::string(stage_name) + ": " + e.what();
  }
}

void note_failed_run(BatchRow& row, const CriticalDistance& c, const char* stage_name) {
  if (c.status != CriticalStatus::kFailed || row.status != BatchRowStatus::kOk) return;
  row.status = BatchRowStatus::kNumericalFailure;
  row.message = std::string(stage_name) + ": " + c.message;
}

}  // namespace

std::string unresolved_verdict_cause(const LiftParameters& p) {
  if (!p.damped())
    return "unresolved: undamped modes (gamma1 = gamma2 = gamma3 = 0), eigenvalues on the imaginary axis: "
           "give "
           "gamma1..gamma3 or --damping-ratio";
  if (p.gamma1 == 0.0 || p.gamma2 == 0.0 || p.gamma3 == 0.0)
    return "unresolved: a mode within its verified error bound of Re = 0 (some gamma is 0: a mode no damper "
           "reaches): give gamma1..gamma3 or --damping-ratio";
  return "unresolved: an eigenvalue's verified enclosure contains a point of Re = 0 (marginal)";
}

BatchRow evaluate_batch_row(const LiftRecord& record, const BatchOptions& options) {
  const LiftParameters& p = record.parameters;
  BatchRow row;
  row.name = p.name;
  row.a0 = p.a0;
  attempt(row, "formulas", [&] {
    row.a_cr_eq18 = a_cr_eq18(p);
    row.a_prime_eq23 = a_prime_eq23(p);
    row.a_dprime_eq29 = a_dprime_eq29(p);
    if (row.a_cr_eq18) row.n_eq18 = safety_factor(p.a0, *row.a_cr_eq18);
  });
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  attempt(row, "static", [&] {
    row.a_cr_static = a_cr_static(p, critical);
    note_failed_run(row, row.a_cr_static, "static");
  });
  attempt(row, "eigen", [&] {
    row.a_cr_eigen = a_cr_eigen(p, critical);
    if (const auto a = row.a_cr_eigen.value()) row.n_eigen = safety_factor(p.a0, *a);
    note_failed_run(row, row.a_cr_eigen, "eigen");
  });
  attempt(row, "verdict at a0", [&] {
    row.stable_at_a0 = is_stable(spectral_verdict(state_matrix(p, p.a0, options.variant)));
    if (row.stable_at_a0 == TriState::kUnresolved && row.status == BatchRowStatus::kOk)
      row.message = "verdict at a0: " + unresolved_verdict_cause(p);
  });
  if (options.time_domain) {
    TimeCriticalDistanceOptions time;
    time.variant = options.variant;
    time.bisection.integrator = options.time_integrator;
    attempt(row, "time damped", [&] {
      const CriticalDistance c = a_cr_time(p, time);
      row.a_cr_time_damped = c.value();
      note_failed_run(row, c, "time damped");
    });
    attempt(row, "time undamped", [&] {
      const CriticalDistance c = a_cr_time(p.undamped(), time);
      row.a_cr_time_undamped = c.value();
      note_failed_run(row, c, "time undamped");
    });
  }
  return row;
}

std::optional<double> deviation_percent(const std::optional<double>& engine,
                                        const std::optional<double>& published) {
  if (!engine || !published || !std::isfinite(*engine) || !std::isfinite(*published) || *published == 0.0)
    return std::nullopt;
  const double percent = 100.0 * (*engine / *published - 1.0);
  if (!std::isfinite(percent)) return std::nullopt;
  return percent;
}

}  // namespace liftdyn
