#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "commands.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

struct SweepCommand {
  LiftOptions lift;
  std::string parameter;
  double from = 0.0;
  double to = 0.0;
  int steps = 0;
  std::vector<std::string> settings;
  int threads = 0;
  std::string format;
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

void run(const SweepCommand& command) {
  const LiftTable lifts = command.lift.load();
  const LiftParameters p = lifts.find(command.lift.lift).parameters;
  SweepOptions options;
  options.parameter = command.parameter;
  options.from = command.from;
  options.to = command.to;
  options.steps = command.steps;
  for (const std::string& s : command.settings) options.fixed.push_back(parse_setting(s));
  options.variant = command.lift.variant();
  options.threads = command.threads;
  Progress progress;
  if (progress.enabled())
    options.progress = [&](std::size_t done, std::size_t total) { progress.count("sweep", done, total); };
  const std::vector<SweepRow> rows = run_sweep(p, options);
  progress.clear();

  // The swept value first; the K and R actually used after the criteria, except the one swept (the
  // first column already holds it).
  std::vector<Column> columns = {
      {command.parameter, is_parameter_name(command.parameter) ? parameter_unit(command.parameter) : "-"},
      {"a_cr_eq18", "m"},
      {"a_prime_eq23", "m"},
      {"a_dprime_eq29", "m"},
      {"a_cr_static", "m"},
      {"a_cr_eigen", "m"},
      {"eta_eq24", "-"},
      {"eta_static", "-"},
      {"xi_eq30", "-"},
      {"xi_static", "-"}};
  const bool K_column = command.parameter != "K", R_column = command.parameter != "R";
  if (K_column) columns.push_back({"K", "N/m"});
  if (R_column) columns.push_back({"R", "m"});
  columns.push_back({"status", ""});

  Document d = command.lift.document(lifts);
  d.title = fmt::format("sweep of {} over {}", p.name, command.parameter);
  d.add("lift", "", p.name);
  d.add("parameter", "", command.parameter);
  Table& table = d.add_table("rows");
  table.columns = columns;
  for (const SweepRow& r : rows) {
    std::vector<Value> row = {number(r.value),         number(r.a_cr_eq18),   number(r.a_prime_eq23),
                              number(r.a_dprime_eq29), number(r.a_cr_static), number(r.a_cr_eigen),
                              number(r.eta_eq24),      number(r.eta_static),  number(r.xi_eq30),
                              number(r.xi_static)};
    if (K_column) row.push_back(number(r.K));
    if (R_column) row.push_back(number(r.R));
    row.push_back(r.status);
    table.add_row(std::move(row));
  }
  emit(d, parse_format(command.format));
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto command = std::make_shared<SweepCommand>();
  CLI::App* sub =
      app.add_subcommand("sweep", "every critical distance while one parameter runs over a range");
  add_lift_options(sub, command->lift);
  sub->add_option("--param", command->parameter,
                  "swept parameter: any numeric column of the lifts file; H and d recompute K by Eq. (32), d "
                  "also R = 33 d")
      ->required();
  sub->add_option("--from", command->from, "first value")->required();
  sub->add_option("--to", command->to, "last value, > from")->required();
  sub->add_option("--steps", command->steps, "number of values, >= 2")
      ->required()
      ->check(integer_at_least(2));
  sub->add_option("--set", command->settings,
                  "NAME=VALUE set before the sweep (repeatable, applied in order)");
  add_threads_option(sub, command->threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
