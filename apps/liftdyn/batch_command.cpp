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

/// The table format's narrow summary (--wide for every column): the verdict, then every method's a_cr.
const std::vector<std::string> kSummary = {
    "name",       "stable_at_a0",     "a0",      "a_cr_eq18", "a_cr_static",
    "a_cr_eigen", "a_cr_time_damped", "n_eigen", "status"};

void run(const BatchCommand& command) {
  const LiftTable lifts = command.lifts.load();
  BatchOptions options;
  options.variant = command.lifts.variant();
  options.time_domain = !command.no_time;
  options.time_integrator = command.integrator.options();

  Document d = command.lifts.document(lifts);
  d.title = "every critical distance of every lift";
  Table& table = d.add_table("lifts");
  table.columns = field_columns<BatchRow>();
  table.summary = kSummary;
  d.wide = command.wide;
  Progress progress;
  progress.count("batch", 0, lifts.lifts.size());
  std::size_t refused = 0;
  for (const LiftRecord& record : lifts.lifts) {
    const BatchRow row = evaluate_batch_row(record, options);
    table.add_row(field_row(row));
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
