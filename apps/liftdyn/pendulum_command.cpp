/// `liftdyn pendulum ...`: the crane trolley with a constant-length pendulum (paper 2).
///   constants --T-factor F          integration constants C1..C6 of Tables 1-2 (Eqs. 25-28)
///   brake|accelerate --method M ...  one manoeuvre: trajectory (csv) or summary (table, json)
///   robustness ...                  residual sway against a rope-length error (csv, table)
///   compare ...                     every method side by side (table, csv, json)
///   time-optimal ...                shortest braking / acceleration under --u-max
///                                   (pendulum_time_optimal_command.cpp)

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/studies.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "options.hpp"
#include "output.hpp"
#include "pendulum_model_options.hpp"

namespace liftdyn::cli {
namespace {

using namespace liftdyn::crane;

/// Options shared by the manoeuvre commands.
struct ManoeuvreOptions : TrolleyOptions {
  std::optional<double> T;
  std::optional<double> u_max;
  SwayModelOptions model;
  std::string format;
};

void add_manoeuvre_options(CLI::App* sub, ManoeuvreOptions& o, const std::string& T_help) {
  add_trolley_options(sub, o);
  sub->add_option("--T", o.T, T_help);
  sub->add_option("--u-max", o.u_max,
                  "limit on |u| [m/s^2], > 0: optimal solves the bounded problem, the others respect it or "
                  "refuse");
  add_sway_model_options(sub, o.model);
}

/// The plant of --nonlinear, --hoist-speed or --length-profile, built (its file read) once per command;
/// empty without those flags.
std::optional<SwayModel> sway_model(const ManoeuvreOptions& o) {
  if (!o.model.any()) return std::nullopt;
  return make_sway_model(o.model, o.L);
}

/// The request for `method`; `model` is the plant of an optimal plan (plan_every_method() keeps it for
/// the optimal plans only).
ManoeuvreRequest make_request(const ManoeuvreOptions& o, const std::optional<SwayModel>& model, Task task,
                              Method method) {
  ManoeuvreRequest request = o.request(task, method, o.u_max);
  if (method == Method::kOptimal) request.T = o.T;
  request.model = model;
  return request;
}

/// The rope of a hoisting model must stay longer than 0 for T [s] (an error naming the flag).
void check_rope(const ManoeuvreOptions& o, const std::optional<SwayModel>& model, double T) {
  if (model) check_rope_length(o.model, *model, T);
}

/// Plans and checks the plan (require_planned(), the rope length; before an optimal plan too, which
/// would otherwise integrate a rope shorter than 0).
Manoeuvre plan_checked(const ManoeuvreOptions& o, const std::optional<SwayModel>& model, Task task,
                       Method method) {
  const bool optimal = method == Method::kOptimal;
  if (optimal && o.T) check_rope(o, model, *o.T);
  // The other methods are designed for the constant rope length L.
  Manoeuvre m = plan_manoeuvre(make_request(o, optimal ? model : std::nullopt, task, method));
  require_planned(m);
  check_rope(o, model, m.T);
  return m;
}

// ---- constants -------------------------------------------------------------------------------

struct ConstantsCommand {
  double T_factor = 1.0;
  std::string task = "brake";
  std::string format;
};

void run_constants(const ConstantsCommand& c) {
  const Task task = parse_enum<crane::Task>(c.task);
  const std::vector<ConstantsRow> rows = integration_constants_table(c.T_factor, task);
  Document d =
      pendulum_document(fmt::format("integration constants of Eqs. (25)-(28), T = {} periods", c.T_factor));
  d.add("task", "", enum_name(task));
  d.add("T_factor", "-", c.T_factor);
  d.add_field_table("rows", rows);
  emit(d, parse_format(c.format));
}

// ---- brake | accelerate ----------------------------------------------------------------------

struct ManoeuvreCommand {
  Task task = Task::kBrake;
  ManoeuvreOptions options;
  std::string method;
  double dt = 0.01;
};

Group optimal_group(const Manoeuvre& m) {
  const OptimalCrossCheck check = cross_check_optimal(m);
  const numerics::ShootingResult<6, 3>& report = check.shooting.report;
  return {{{"condition_number", "-", check.condition_number},
           {"constants", "SI", Numbers(check.constants.data(), check.constants.data() + 6)},
           {"closed_form_max_deviation", "SI", check.closed_form_max_deviation},
           {"shooting", "",
            Group{{{"status", "", enum_name(report.status)},
                   {"iterations", "", std::int64_t{report.iterations}},
                   {"flow_evaluations", "", std::int64_t{report.flow_evaluations}},
                   {"residual_norm", "SI", report.residual_norm},
                   {"costate_max_deviation", "SI", check.costate_max_deviation},
                   {"cost", "-", check.shooting_cost}}}}}};
}

void run_manoeuvre(const ManoeuvreCommand& c) {
  const Method method = parse_enum<crane::Method>(c.method);
  const std::optional<SwayModel> model = sway_model(c.options);
  const Manoeuvre m = plan_checked(c.options, model, c.task, method);
  const TrolleyData& trolley = c.options.trolley;
  const ManoeuvreSummary s = summarize(m, trolley);
  check_finite(s, m.request);
  Document d = pendulum_document(fmt::format("pendulum {} by {} damping, L = {} m, V = {} m/s",
                                             enum_name(c.task), enum_name(method), c.options.L, c.options.V));
  add_trajectory(d, model ? sample_response(m, *model, trolley, c.dt) : sample_manoeuvre(m, trolley, c.dt));
  d.add("task", "", enum_name(c.task));
  d.add("method", "", enum_name(method));
  d.add("L", "m", c.options.L);
  d.add("V", "m/s", c.options.V);
  d.add("u_max", "m/s^2", number(c.options.u_max));
  d.add("m1", "kg", trolley.m1);
  d.add("m2", "kg", trolley.m2);
  d.add_fields(s);
  d.add_field_table("stages", m.stages);
  if (method == Method::kOptimal) d.add("optimal", "", optimal_group(m));
  if (m.controlled) d.add("bounded", "", Group{field_entries(*m.controlled)});
  if (model) d.add("sway_model", "", model_response_group(c.options.model, *model, m));
  emit(d, parse_format(c.options.format));
}

// ---- robustness and compare ------------------------------------------------------------------

struct StudyCommand {
  ManoeuvreOptions options;
  std::string task = "brake";
  double error_max = 0.2;
  int steps = 41;
};

/// Every method (optimal at both paper times when `comparison`, and time-optimal under --u-max).
std::vector<Manoeuvre> plan_all(const StudyCommand& c, const std::optional<SwayModel>& model,
                                bool comparison) {
  const ManoeuvreOptions& o = c.options;
  if (o.T) check_rope(o, model, *o.T);
  std::vector<Manoeuvre> plans = plan_every_method(
      make_request(o, model, parse_enum<crane::Task>(c.task), Method::kOptimal), comparison, comparison);
  for (const Manoeuvre& m : plans) check_rope(o, model, m.T);
  return plans;
}

void run_robustness(const StudyCommand& c) {
  if (!(std::isfinite(c.error_max) && c.error_max > 0.0 && c.error_max < 1.0))
    throw std::invalid_argument(fmt::format("--error-max must be in (0, 1), got {}", c.error_max));
  numerics::require_grid_points("--steps", c.steps);
  const std::vector<Manoeuvre> plans = plan_all(c, sway_model(c.options), false);
  Document d = pendulum_document(
      fmt::format("residual sway amplitude [rad] against the rope-length error, L = {} m, V = {} m/s",
                  c.options.L, c.options.V));
  d.add("task", "", c.task);
  d.add("L", "m", c.options.L);
  d.add("V", "m/s", c.options.V);
  d.add("T_optimal", "s", plans[static_cast<std::size_t>(Method::kOptimal)].T);
  Table& table = d.add_table("rows");
  table.columns = {{"length_error", "-"}, {"L_true", "m"}};
  for (const Method method : kAllMethods) table.columns.push_back({enum_name(method), "rad"});
  for (int i = 0; i < c.steps; ++i) {
    const double e = numerics::grid_point(-c.error_max, c.error_max, i, c.steps);
    std::vector<Value> row{e, c.options.L * (1.0 + e)};
    for (const Manoeuvre& m : plans) row.push_back(number(residual_sway(m, e)));
    table.add_row(std::move(row));
  }
  emit(d, parse_format(c.options.format));
}

/// The relative rope-length error of compare's residual columns: -10 % (residual_minus10) and +10 %
/// (residual_plus10), as docs/cli.md states them.
constexpr double kCompareLengthError = 0.1;

/// A numerical failure (exit 3) rather than a refused request (PlanStatus).
bool is_numerical_failure(const MethodPlan& p) {
  return p.manoeuvre && (p.manoeuvre->status == PlanStatus::kIllConditioned ||
                         p.manoeuvre->status == PlanStatus::kNotConverged);
}

/// Every method's row with its status and message: a method that is refused or fails leaves the
/// others' rows (exit 3 after the table when one failed numerically; an error when none is usable).
void run_compare(const StudyCommand& c) {
  const ManoeuvreOptions& o = c.options;
  // What every row shares is checked first: a bad --T or --u-max is an error, not a refused row.
  for (const auto& [flag, value] : {std::pair{"--T", o.T}, std::pair{"--u-max", o.u_max}}) {
    if (value && !(std::isfinite(*value) && *value > 0.0))
      throw std::invalid_argument(fmt::format("{} must be finite and > 0, got {}", flag, *value));
  }
  const std::optional<SwayModel> model = sway_model(o);
  if (o.T) check_rope(o, model, *o.T);  // before the optimal plans integrate that rope
  std::vector<MethodPlan> plans =
      plan_each_method(make_request(o, model, parse_enum<crane::Task>(c.task), Method::kOptimal), true, true);
  for (MethodPlan& p : plans) {
    if (!p.usable()) continue;
    try {
      check_rope(o, model, p.manoeuvre->T);
    } catch (const std::invalid_argument& e) {
      p.problem = e.what();
    }
  }
  const auto usable =
      std::find_if(plans.begin(), plans.end(), [](const MethodPlan& p) { return p.usable(); });
  if (usable == plans.end())
    throw CommandFailure(plans.front().problem,
                         is_numerical_failure(plans.front()) ? kExitNumerical : kExitUsage);
  const TrolleyData& trolley = o.trolley;
  Document d = pendulum_document(fmt::format("every method side by side, L = {} m, V = {} m/s", o.L, o.V));
  d.add("task", "", c.task);
  d.add("L", "m", o.L);
  d.add("V", "m/s", o.V);
  Table& table = d.add_table("methods");
  table.columns = {{"method", ""}, {"T", "s"},     {"u_peak", "m/s^2"},         {"psi_max", "rad"},
                   {"cost", "-"},  {"F_max", "N"}, {"residual_minus10", "rad"}, {"residual_plus10", "rad"}};
  if (model) table.columns.push_back({"residual_model", "rad"});
  table.columns.push_back({"status", ""});
  table.columns.push_back({"message", ""});
  for (const MethodPlan& p : plans) {
    std::vector<Value> row{enum_name(p.request.method)};
    if (p.usable()) {
      const Manoeuvre& m = *p.manoeuvre;
      const ManoeuvreSummary s = summarize(m, trolley);
      check_finite(s, m.request);
      row.insert(row.end(),
                 {s.T, s.u_peak, s.psi_max, s.cost, s.F_max, number(residual_sway(m, -kCompareLengthError)),
                  number(residual_sway(m, kCompareLengthError))});
      if (model) row.push_back(number(model_response(m, *model).residual));
      row.insert(row.end(), {"ok", ""});
    } else {
      // The optimal rows keep their T (the two paper times tell them apart); the others choose theirs.
      row.push_back(p.request.method == Method::kOptimal ? number(p.request.T) : Value());
      row.insert(row.end(), table.columns.size() - 4, nullptr);
      const bool refused = !p.manoeuvre || p.manoeuvre->status == PlanStatus::kPlanned;  // or the rope check
      row.push_back(refused ? "refused" : enum_name(p.manoeuvre->status));
      row.push_back(p.problem);
      if (is_numerical_failure(p) && !d.numerical_failure)
        d.numerical_failure = fmt::format("{}: {}", enum_name(p.request.method), p.problem);
    }
    table.add_row(std::move(row));
  }
  emit(d, parse_format(o.format));
}

void add_study_options(CLI::App* sub, StudyCommand& c) {
  add_manoeuvre_options(sub, c.options, "time of the optimal manoeuvre [s] (default 2 pi sqrt(L/g))");
  sub->add_option("--task", c.task, "brake (default) or accelerate")
      ->check(CLI::IsMember(enum_name_list<Task>()));
}

}  // namespace

void register_pendulum_command(CLI::App& app) {
  CLI::App* pendulum =
      app.add_subcommand("pendulum", "crane trolley with a constant-length pendulum (paper 2)");
  pendulum->require_subcommand(1);

  auto [sub, constants] = add_command<ConstantsCommand>(
      *pendulum, "constants", "integration constants C1..C6 of Eqs. (25)-(28), Tables 1-2", run_constants);
  sub->add_option("--T-factor", constants->T_factor, "T = F * 2 pi sqrt(L/g) (1: Table 1, 0.75: Table 2)")
      ->required()
      ->check(positive_finite());
  sub->add_option("--task", constants->task, "brake (default, Tables 1-2) or accelerate")
      ->check(CLI::IsMember(enum_name_list<Task>()));
  add_format_option(sub, constants->format, {"table", "csv", "json"});

  for (const Task task : {Task::kBrake, Task::kAccelerate}) {
    auto [manoeuvre_sub, command] = add_command<ManoeuvreCommand>(
        *pendulum, enum_name(task),
        task == Task::kBrake ? "brake from V to rest (Eq. 7)" : "accelerate from rest to V (Eq. 6)",
        run_manoeuvre);
    command->task = task;
    manoeuvre_sub->add_option("--method", command->method, "adaptive, digital, optimal, zv, zvd or ei")
        ->required();
    add_manoeuvre_options(manoeuvre_sub, command->options,
                          "manoeuvre time [s], required by optimal, ignored by the others");
    manoeuvre_sub->add_option("--dt", command->dt, "sampling step of the csv trajectory [s] (default 0.01)");
    add_format_option(manoeuvre_sub, command->options.format, {"table", "csv", "json"});
  }

  auto [robustness_sub, robustness] = add_command<StudyCommand>(
      *pendulum, "robustness", "residual sway amplitude [rad] of every method vs rope-length error",
      run_robustness);
  add_study_options(robustness_sub, *robustness);
  robustness_sub->add_option("--error-max", robustness->error_max,
                             "largest relative length error (default 0.2)");
  robustness_sub
      ->add_option("--steps", robustness->steps,
                   "number of errors from -error-max to +error-max, >= 2 (default 41)")
      ->check(integer_at_least(2));
  add_format_option(robustness_sub, robustness->options.format, {"table", "csv", "json"});

  auto [compare_sub, compare] = add_command<StudyCommand>(
      *pendulum, "compare",
      "every method side by side (residuals at -10 % and +10 % length error); without --T, optimal at "
      "both paper times",
      run_compare);
  add_study_options(compare_sub, *compare);
  add_format_option(compare_sub, compare->options.format, {"table", "csv", "json"});

  register_pendulum_time_optimal(pendulum);
}

}  // namespace liftdyn::cli
