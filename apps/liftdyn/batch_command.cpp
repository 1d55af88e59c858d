#include <fmt/format.h>

#include "commands.hpp"
#include "integrator_flags.hpp"
#include "liftdyn/report/batch.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace liftdyn::cli {
namespace {

struct BatchCommand {
  LiftsFileOptions lifts;
  std::string format;
  bool no_time = false;
  bool wide = false;
  IntegratorFlags integrator;
};

std::optional<double> published(const LiftRecord& r, const std::string& key) {
  const auto it = r.published.find(key);
  if (it == r.published.end()) return std::nullopt;
  return it->second;
}

/// Status of a printed formula's value: "ok", or "no-real-value" where it has none (or overflows).
std::string formula_status(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? "ok" : "no-real-value";
}

std::string time_status(bool computed, const std::optional<double>& v) {
  return !computed ? "not-computed" : (v ? "found" : "not-found");
}

/// A deviation from a published value below this is rounding (both numbers carry 17 digits; the paper's
/// own carry 3-4), shown as 0 in the table format [%].
constexpr double kDeviationResolution = 1e-9;

/// The table format's narrow summary (--wide for every column): the verdict, then every method's a_cr.
const std::vector<std::string> kSummary = {
    "name",       "stable_at_a0",     "a0",      "a_cr_eq18", "a_cr_static",
    "a_cr_eigen", "a_cr_time_damped", "n_eigen", "status"};

const std::vector<Column> kColumns = {
    {"name", ""},
    {"a0", "m"},
    {"a_cr_eq18", "m"},
    {"a_prime_eq23", "m"},
    {"a_dprime_eq29", "m"},
    {"a_cr_static", "m"},
    {"a_cr_eigen", "m"},
    {"a_cr_time_damped", "m"},
    {"a_cr_time_undamped", "m"},
    {"n_eq18", "-"},
    {"n_eigen", "-"},
    {"stable_at_a0", ""},
    {"a_cr_eq18_status", ""},
    {"a_prime_eq23_status", ""},
    {"a_dprime_eq29_status", ""},
    {"a_cr_static_status", ""},
    {"a_cr_eigen_status", ""},
    {"a_cr_time_damped_status", ""},
    {"a_cr_time_undamped_status", ""},
    {"pub_a_cr", "m"},
    {"pub_a_prime", "m"},
    {"pub_a_dprime", "m"},
    {"pub_n", "-"},
    {"dev_a_cr_eq18_pct", "%", kDeviationResolution},
    {"dev_a_prime_pct", "%", kDeviationResolution},
    {"dev_a_dprime_pct", "%", kDeviationResolution},
    {"status", ""},
    {"message", ""},
};

void run(const BatchCommand& command) {
  const LiftTable lifts = command.lifts.load();
  BatchOptions options;
  options.variant = command.lifts.variant();
  options.time_domain = !command.no_time;
  options.time_integrator = command.integrator.options();

  Document d = command.lifts.document(lifts);
  d.title = "every critical distance of every lift";
  Table& table = d.add_table("lifts");
  table.columns = kColumns;
  table.summary = kSummary;
  d.wide = command.wide;
  Progress progress;
  progress.count("batch", 0, lifts.lifts.size());
  std::size_t refused = 0;
  for (const LiftRecord& record : lifts.lifts) {
    const BatchRow row = evaluate_batch_row(record, options);
    const std::optional<double> a_dprime = row.a_dprime_eq29;
    const auto pub_a_cr = published(record, "a_cr");
    const auto pub_a_prime = published(record, "a_prime");
    const auto pub_a_dprime = published(record, "a_dprime");
    table.add_row({row.name,
                   number(row.a0),
                   number(row.a_cr_eq18),
                   number(row.a_prime_eq23),
                   number(a_dprime),
                   number(row.a_cr_static.value()),
                   number(row.a_cr_eigen.value()),
                   number(row.a_cr_time_damped),
                   number(row.a_cr_time_undamped),
                   number(row.n_eq18),
                   number(row.n_eigen),
                   tri_state(row.stable_at_a0),
                   formula_status(row.a_cr_eq18),
                   formula_status(row.a_prime_eq23),
                   formula_status(a_dprime),
                   enum_name(row.a_cr_static.status),
                   enum_name(row.a_cr_eigen.status),
                   time_status(options.time_domain, row.a_cr_time_damped),
                   time_status(options.time_domain, row.a_cr_time_undamped),
                   number(pub_a_cr),
                   number(pub_a_prime),
                   number(pub_a_dprime),
                   number(published(record, "n")),
                   number(deviation_percent(row.a_cr_eq18, pub_a_cr)),
                   number(deviation_percent(row.a_prime_eq23, pub_a_prime)),
                   number(deviation_percent(a_dprime, pub_a_dprime)),
                   enum_name(row.status),
                   row.message});
    refused += row.status == BatchRowStatus::kInvalidInput;
    if (row.status == BatchRowStatus::kNumericalFailure && !d.numerical_failure)
      d.numerical_failure = fmt::format("batch: {}: {}", row.name, row.message);
    progress.count("batch", table.rows.size(), lifts.lifts.size());
  }
  progress.clear();
  if (refused > 0)
    d.refused_rows =
        fmt::format("batch: the input of {} of {} lifts was refused (see their status and message)", refused,
                    lifts.lifts.size());
  if (command.wide) d.notes = {"dev_* = 100 (engine / published - 1) [%]; pub_*: paper 1, Table 1"};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_batch_command(CLI::App& app) {
  auto [sub, command] =
      add_command<BatchCommand>(app, "batch", "every critical distance of every lift in the lifts file", run);
  add_lifts_file_options(sub, command->lifts);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->add_flag("--no-time", command->no_time, "leave the time-domain columns empty");
  sub->add_flag("--wide", command->wide, "table format: every column (default: the verdict and each a_cr)");
  // exact by default: 14 bisections of ~17 runs of 500 s each fit the 2 s budget with room to spare.
  add_integrator_flags(sub, command->integrator, IntegratorKind::kExact);
}

}  // namespace liftdyn::cli
