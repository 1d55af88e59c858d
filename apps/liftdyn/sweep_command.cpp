#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>

#include "commands.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "options.hpp"
#include "output.hpp"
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
  const LiftParameters p = command.lift.load_lift().parameters;
  SweepOptions options;
  options.parameter = command.parameter;
  options.from = command.from;
  options.to = command.to;
  options.steps = command.steps;
  for (const std::string& s : command.settings) options.fixed.push_back(parse_setting(s));
  options.variant = command.lift.variant();
  options.threads = command.threads;
  const std::vector<SweepRow> rows = run_sweep(p, options);

  const std::vector<std::string> columns = {
      command.parameter, "a_cr_eq18",  "a_prime_eq23", "a_dprime_eq29", "a_cr_static", "a_cr_eigen",
      "eta_eq24",        "eta_static", "xi_eq30",      "xi_static",     "K",           "R",
      "status"};
  auto values = [](const SweepRow& r) {
    return std::vector<std::optional<double>>{
        r.value,    r.a_cr_eq18,  r.a_prime_eq23, r.a_dprime_eq29, r.a_cr_static, r.a_cr_eigen,
        r.eta_eq24, r.eta_static, r.xi_eq30,      r.xi_static,     r.K,           r.R};
  };
  if (command.format == "json") {
    nlohmann::json out_rows = nlohmann::json::array();
    for (const SweepRow& r : rows) {
      nlohmann::json row = nlohmann::json::object();
      const auto v = values(r);
      for (std::size_t c = 0; c < v.size(); ++c) row[columns[c]] = json_number(v[c]);
      row["status"] = r.status;
      out_rows.push_back(row);
    }
    emit(nlohmann::json{{"lift", p.name},
                        {"model", command.lift.model},
                        {"parameter", command.parameter},
                        {"rows", out_rows}}
             .dump(2) +
         "\n");
    return;
  }
  TextTable table;
  table.columns = columns;
  for (const SweepRow& r : rows) {
    std::vector<std::string> cells;
    for (const auto& v : values(r)) cells.push_back(format_number(v));
    cells.push_back(r.status);
    table.rows.push_back(cells);
  }
  emit(command.format == "csv" ? render_csv(table) : render_table(table));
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
  sub->add_option("--steps", command->steps, "number of values, >= 2")->required();
  sub->add_option("--set", command->settings,
                  "NAME=VALUE set before the sweep (repeatable, applied in order)");
  add_threads_option(sub, command->threads);
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
