#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <utility>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct SweepCommand {
  LiftOptions lift;
  SweepOptions sweep;  ///< Filled by the options, apart from `fixed`, `variant` and `progress`.
  std::vector<std::string> settings;
  std::string format;
  std::optional<std::string> output;
};

/// "NAME=VALUE" of --set.
std::pair<std::string, double> parse_setting(const std::string& text) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (eq == std::string::npos || value.empty() || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument("sweep: --set expects NAME=VALUE with a finite number, got '" + text + "'");
  }
  return {name, v};
}

/// Each rank computes its share of the rows; rank 0 gets the field values of all of them in order
/// (distributed.hpp).
std::vector<std::vector<FieldValue>> distributed_sweep(const LiftParameters& p, SweepOptions options) {
  if (process_count() > 1) {
    const auto [first, end] = rank_range(static_cast<std::uint64_t>(std::max(options.steps, 0)));
    options.first_row = static_cast<int>(first);
    options.end_row = static_cast<int>(end);
  }
  return gather_field_rows(run_sweep(p, options));
}

void run(const SweepCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  SweepOptions options = command.sweep;
  for (const std::string& s : command.settings) options.fixed.push_back(parse_setting(s));
  options.variant = command.lift.variant();
  Progress progress;
  options.progress = terminal_progress(progress, "sweep");
  const std::vector<std::vector<FieldValue>> rows = distributed_sweep(p, options);
  progress.clear();
  if (!is_root_process()) return;

  // The swept value first, named after the parameter; the K and R actually used after the criteria,
  // except the one swept (the first column already holds it).
  const FieldTable<SweepRow>& fields = field_table<SweepRow>();
  std::vector<Column> columns;
  std::vector<std::size_t> shown;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0 && fields[k].name == options.parameter) continue;
    shown.push_back(k);
    columns.push_back({fields[k].name, fields[k].unit});
  }
  columns.front() = {options.parameter,
                     is_parameter_name(options.parameter) ? parameter_unit(options.parameter) : "-"};

  Document d = std::move(lift.document);
  d.title = fmt::format("sweep of {} over {}", p.name, options.parameter);
  d.add("lift", "", p.name);
  d.add("parameter", "", options.parameter);
  Table& table = d.add_table("rows");
  table.columns = columns;
  for (const std::vector<FieldValue>& r : rows) {
    std::vector<Value> row;
    for (const std::size_t k : shown) row.push_back(field_value(r[k]));
    table.add_row(std::move(row));
  }
  emit(d, parse_format(command.format), command.output);
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto [sub, command] = add_command<SweepCommand>(
      app, "sweep", "every critical distance while one parameter runs over a range", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--param", command->sweep.parameter,
                  "swept parameter: any numeric column of the lifts file; H and d recompute K by Eq. (32), d "
                  "also R = 33 d")
      ->required();
  sub->add_option("--from", command->sweep.from, "first value")->required();
  sub->add_option("--to", command->sweep.to, "last value, > from")->required();
  sub->add_option("--steps", command->sweep.steps, "number of values, >= 2")
      ->required()
      ->check(integer_at_least(2));
  sub->add_option("--set", command->settings,
                  "NAME=VALUE set before the sweep (repeatable, applied in order)");
  add_threads_option(sub, command->sweep.threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  add_output_option(sub, command->output);
}

}  // namespace liftdyn::cli
