#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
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

/// A row as 12 doubles (NaN: no value; no value is ever NaN) and its status, for the gather.
void pack(const SweepRow& r, std::vector<char>& out) {
  const std::optional<double> v[] = {
      r.value,    r.a_cr_eq18,  r.a_prime_eq23, r.a_dprime_eq29, r.a_cr_static, r.a_cr_eigen,
      r.eta_eq24, r.eta_static, r.xi_eq30,      r.xi_static,     r.K,           r.R};
  for (const auto& x : v) {
    const double d = x.value_or(std::numeric_limits<double>::quiet_NaN());
    out.insert(out.end(), reinterpret_cast<const char*>(&d), reinterpret_cast<const char*>(&d) + sizeof d);
  }
  const std::uint64_t length = r.status.size();
  out.insert(out.end(), reinterpret_cast<const char*>(&length),
             reinterpret_cast<const char*>(&length) + sizeof length);
  out.insert(out.end(), r.status.begin(), r.status.end());
}

std::vector<SweepRow> unpack(const std::vector<char>& bytes) {
  std::vector<SweepRow> rows;
  std::size_t at = 0;
  auto read = [&](auto& value) {
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
  };
  while (at < bytes.size()) {
    SweepRow r;
    std::optional<double>* v[] = {
        nullptr,     &r.a_cr_eq18,  &r.a_prime_eq23, &r.a_dprime_eq29, &r.a_cr_static, &r.a_cr_eigen,
        &r.eta_eq24, &r.eta_static, &r.xi_eq30,      &r.xi_static,     &r.K,           &r.R};
    for (auto* x : v) {
      double d = 0.0;
      read(d);
      if (x == nullptr) {
        r.value = d;
      } else if (!std::isnan(d)) {
        *x = d;
      }
    }
    std::uint64_t length = 0;
    read(length);
    r.status.assign(bytes.data() + at, length);
    at += length;
    rows.push_back(r);
  }
  return rows;
}

/// Each rank computes its share of the rows; rank 0 gets all of them in order (distributed.hpp).
std::vector<SweepRow> distributed_sweep(const LiftParameters& p, SweepOptions options) {
  if (process_count() == 1) return run_sweep(p, options);
  const auto [first, end] = rank_range(static_cast<std::uint64_t>(std::max(options.steps, 0)));
  options.first_row = static_cast<int>(first);
  options.end_row = static_cast<int>(end);
  std::vector<char> bytes;
  for (const SweepRow& r : run_sweep(p, options)) pack(r, bytes);
  return unpack(gather_bytes(bytes));
}

void run(const SweepCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  SweepOptions options = command.sweep;
  for (const std::string& s : command.settings) options.fixed.push_back(parse_setting(s));
  options.variant = command.lift.variant();
  Progress progress;
  options.progress = terminal_progress(progress, "sweep");
  const std::vector<SweepRow> rows = distributed_sweep(p, options);
  progress.clear();
  if (!is_root_process()) return;

  // The swept value first; the K and R actually used after the criteria, except the one swept (the
  // first column already holds it).
  std::vector<Column> columns = {
      {options.parameter, is_parameter_name(options.parameter) ? parameter_unit(options.parameter) : "-"},
      {"a_cr_eq18", "m"},
      {"a_prime_eq23", "m"},
      {"a_dprime_eq29", "m"},
      {"a_cr_static", "m"},
      {"a_cr_eigen", "m"},
      {"eta_eq24", "-"},
      {"eta_static", "-"},
      {"xi_eq30", "-"},
      {"xi_static", "-"}};
  const bool K_column = options.parameter != "K", R_column = options.parameter != "R";
  if (K_column) columns.push_back({"K", "N/m"});
  if (R_column) columns.push_back({"R", "m"});
  columns.push_back({"status", ""});

  Document d = std::move(lift.document);
  d.title = fmt::format("sweep of {} over {}", p.name, options.parameter);
  d.add("lift", "", p.name);
  d.add("parameter", "", options.parameter);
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
