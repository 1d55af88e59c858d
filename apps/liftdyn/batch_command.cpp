#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "commands.hpp"
#include "integrator_flags.hpp"
#include "liftdyn/shiplift/batch.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"

namespace liftdyn::cli {
namespace {

struct BatchCommand {
  LiftsFileOptions lifts;
  std::string format;
  bool no_time = false;
  IntegratorFlags integrator;
};

std::optional<double> published(const LiftRecord& r, const std::string& key) {
  const auto it = r.published.find(key);
  if (it == r.published.end()) return std::nullopt;
  return it->second;
}

/// Relative deviation of the engine's value from the published one [%].
std::optional<double> deviation_percent(const std::optional<double>& engine,
                                        const std::optional<double>& paper) {
  if (!engine || !paper || *paper == 0.0) return std::nullopt;
  return 100.0 * (*engine - *paper) / *paper;
}

struct Evaluated {
  const LiftRecord* record;
  BatchRow row;
};

/// After the whole output: exit 2 when a row's input was refused, else 3 when a row's run failed.
void report_failed_rows(const std::vector<Evaluated>& rows) {
  int invalid = 0, failed = 0;
  for (const auto& [record, row] : rows) {
    invalid += row.status == BatchRowStatus::kInvalidInput;
    failed += row.status == BatchRowStatus::kNumericalFailure;
  }
  if (invalid + failed == 0) return;
  throw RowsFailed(
      fmt::format("{} of {} lifts failed (see their status and message)", invalid + failed, rows.size()),
      invalid > 0 ? 2 : 3);
}

void run(const BatchCommand& command) {
  const LiftTable table = command.lifts.load();
  BatchOptions options;
  options.variant = command.lifts.variant();
  options.time_domain = !command.no_time;
  options.time_integrator = command.integrator.options();
  std::vector<Evaluated> evaluated;
  {
    Progress progress;
    for (const auto& record : table.lifts) {
      progress.update(fmt::format("batch: {} ({} of {})", record.parameters.name, evaluated.size() + 1,
                                  table.lifts.size()));
      evaluated.push_back({&record, evaluate_batch_row(record, options)});
    }
  }

  if (command.format == "json") {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [record, row] : evaluated) {
      nlohmann::json published_values = nlohmann::json::object();
      for (const auto& [key, value] : record->published) published_values[key] = value;
      rows.push_back({{"name", row.name},
                      {"a0", row.a0},
                      {"a_cr_eq18", json_number(row.a_cr_eq18)},
                      {"a_prime_eq23", json_number(row.a_prime_eq23)},
                      {"a_dprime_eq29", row.a_dprime_eq29},
                      {"a_cr_static", json_number(row.a_cr_static.value())},
                      {"a_cr_static_status", enum_name(row.a_cr_static.status)},
                      {"a_cr_eigen", json_number(row.a_cr_eigen.value())},
                      {"a_cr_eigen_status", enum_name(row.a_cr_eigen.status)},
                      {"a_cr_time_damped", json_number(row.a_cr_time_damped)},
                      {"a_cr_time_undamped", json_number(row.a_cr_time_undamped)},
                      {"n_eq18", json_number(row.n_eq18)},
                      {"n_eigen", json_number(row.n_eigen)},
                      {"stable_at_a0", row.stable_at_a0},
                      {"status", enum_name(row.status)},
                      {"message", row.message},
                      {"published", published_values}});
    }
    emit(nlohmann::json{{"lifts_file", table.file}, {"model", command.lifts.model}, {"lifts", rows}}.dump(2) +
         "\n");
    report_failed_rows(evaluated);
    return;
  }
  TextTable out;
  out.columns = {"name",
                 "a0",
                 "a_cr_eq18",
                 "a_prime_eq23",
                 "a_dprime_eq29",
                 "a_cr_static",
                 "a_cr_eigen",
                 "a_cr_time_damped",
                 "a_cr_time_undamped",
                 "n_eq18",
                 "n_eigen",
                 "stable_at_a0",
                 "pub_a_cr",
                 "pub_a_prime",
                 "pub_a_dprime",
                 "pub_n",
                 "dev_a_cr_eq18_pct",
                 "dev_a_prime_pct",
                 "dev_a_dprime_pct",
                 "status",
                 "message"};
  for (const auto& [record, row] : evaluated) {
    const auto pub_a_cr = published(*record, "a_cr");
    const auto pub_a_prime = published(*record, "a_prime");
    const auto pub_a_dprime = published(*record, "a_dprime");
    auto percent = [](const std::optional<double>& v) {
      return v ? fmt::format("{:.2f}", *v) : std::string();
    };
    out.rows.push_back({row.name,
                        format_number(row.a0),
                        format_number(row.a_cr_eq18),
                        format_number(row.a_prime_eq23),
                        format_number(row.a_dprime_eq29),
                        format_number(row.a_cr_static.value()),
                        format_number(row.a_cr_eigen.value()),
                        format_number(row.a_cr_time_damped),
                        format_number(row.a_cr_time_undamped),
                        format_number(row.n_eq18),
                        format_number(row.n_eigen),
                        row.stable_at_a0 ? "true" : "false",
                        format_number(pub_a_cr),
                        format_number(pub_a_prime),
                        format_number(pub_a_dprime),
                        format_number(published(*record, "n")),
                        percent(deviation_percent(row.a_cr_eq18, pub_a_cr)),
                        percent(deviation_percent(row.a_prime_eq23, pub_a_prime)),
                        percent(deviation_percent(row.a_dprime_eq29, pub_a_dprime)),
                        enum_name(row.status),
                        row.message});
  }
  if (command.format == "csv") {
    emit(render_csv(out));
  } else {
    std::string text = render_table(out);
    text +=
        fmt::format("\nlifts file: {}; model: {}; a_cr_* in m; dev_* = (engine - published) / published\n",
                    table.file, command.lifts.model);
    emit(text);
  }
  report_failed_rows(evaluated);
}

}  // namespace

void register_batch_command(CLI::App& app) {
  auto command = std::make_shared<BatchCommand>();
  CLI::App* sub = app.add_subcommand("batch", "every critical distance of every lift in the lifts file");
  add_lifts_file_options(sub, command->lifts);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->add_flag("--no-time", command->no_time, "leave the time-domain columns empty");
  // exact by default: 14 bisections of ~17 runs of 500 s each fit the 2 s budget with room to spare.
  add_integrator_flags(sub, command->integrator, IntegratorKind::kExact);
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
