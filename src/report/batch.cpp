#include "liftdyn/report/batch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/energy_verdict.hpp"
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

/// Status of a printed formula's value: "ok", or "no-real-value" where it has none (or overflows).
std::string formula_status(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? "ok" : "no-real-value";
}

std::string time_status(bool computed, const std::optional<double>& v) {
  return !computed ? "not-computed" : (v ? "found" : "not-found");
}

/// A deviation from a published value below this is rounding (both numbers carry 17 digits; the paper's
/// own carry 3-4) [%].
constexpr double kDeviationResolution = 1e-9;

void note_failed_run(BatchRow& row, const CriticalDistance& c, const char* stage_name) {
  if (c.status != CriticalStatus::kFailed || row.status != BatchRowStatus::kOk) return;
  row.status = BatchRowStatus::kNumericalFailure;
  row.message = std::string(stage_name) + ": " + c.message;
}

}  // namespace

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
    row.stable_at_a0 = is_stable(model_verdict(p, p.a0, options.variant));
    if (row.stable_at_a0 == TriState::kUnresolved && row.status == BatchRowStatus::kOk)
      row.message = "verdict at a0: " + unresolved_verdict_cause(p);
  });
  row.pub_a_cr = record.published_value("a_cr");
  row.pub_a_prime = record.published_value("a_prime");
  row.pub_a_dprime = record.published_value("a_dprime");
  row.pub_n = record.published_value("n");
  row.dev_a_cr_eq18_pct = deviation_percent(row.a_cr_eq18, row.pub_a_cr);
  row.dev_a_prime_pct = deviation_percent(row.a_prime_eq23, row.pub_a_prime);
  row.dev_a_dprime_pct = deviation_percent(row.a_dprime_eq29, row.pub_a_dprime);
  row.time_domain = options.time_domain;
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

template <>
const FieldTable<BatchRow>& field_table<BatchRow>() {
  using R = const BatchRow&;
  static const FieldTable<BatchRow> table = {
      {"name", "", [](R r) -> FieldValue { return r.name; }},
      {"a0", "m", [](R r) { return field_number(r.a0); }},
      {"a_cr_eq18", "m", [](R r) { return field_number(r.a_cr_eq18); }},
      {"a_prime_eq23", "m", [](R r) { return field_number(r.a_prime_eq23); }},
      {"a_dprime_eq29", "m", [](R r) { return field_number(r.a_dprime_eq29); }},
      {"a_cr_static", "m", [](R r) { return field_number(r.a_cr_static.value()); }},
      {"a_cr_eigen", "m", [](R r) { return field_number(r.a_cr_eigen.value()); }},
      {"a_cr_time_damped", "m", [](R r) { return field_number(r.a_cr_time_damped); }},
      {"a_cr_time_undamped", "m", [](R r) { return field_number(r.a_cr_time_undamped); }},
      {"n_eq18", "-", [](R r) { return field_number(r.n_eq18); }},
      {"n_eigen", "-", [](R r) { return field_number(r.n_eigen); }},
      {"stable_at_a0", "", [](R r) -> FieldValue { return flag(r.stable_at_a0); }},
      {"a_cr_eq18_status", "", [](R r) -> FieldValue { return formula_status(r.a_cr_eq18); }},
      {"a_prime_eq23_status", "", [](R r) -> FieldValue { return formula_status(r.a_prime_eq23); }},
      {"a_dprime_eq29_status", "", [](R r) -> FieldValue { return formula_status(r.a_dprime_eq29); }},
      {"a_cr_static_status", "", [](R r) { return field_enum(r.a_cr_static.status); }},
      {"a_cr_eigen_status", "", [](R r) { return field_enum(r.a_cr_eigen.status); }},
      {"a_cr_time_damped_status", "",
       [](R r) -> FieldValue { return time_status(r.time_domain, r.a_cr_time_damped); }},
      {"a_cr_time_undamped_status", "",
       [](R r) -> FieldValue { return time_status(r.time_domain, r.a_cr_time_undamped); }},
      {"pub_a_cr", "m", [](R r) { return field_number(r.pub_a_cr); }},
      {"pub_a_prime", "m", [](R r) { return field_number(r.pub_a_prime); }},
      {"pub_a_dprime", "m", [](R r) { return field_number(r.pub_a_dprime); }},
      {"pub_n", "-", [](R r) { return field_number(r.pub_n); }},
      {"dev_a_cr_eq18_pct", "%", [](R r) { return field_number(r.dev_a_cr_eq18_pct); }, kDeviationResolution},
      {"dev_a_prime_pct", "%", [](R r) { return field_number(r.dev_a_prime_pct); }, kDeviationResolution},
      {"dev_a_dprime_pct", "%", [](R r) { return field_number(r.dev_a_dprime_pct); }, kDeviationResolution},
      {"status", "", [](R r) { return field_enum(r.status); }},
      {"message", "", [](R r) -> FieldValue { return r.message; }},
  };
  return table;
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
