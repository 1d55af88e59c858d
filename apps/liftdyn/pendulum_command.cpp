/// `liftdyn pendulum ...`: the crane trolley with a constant-length pendulum (paper 2).
///   constants --T-factor F          integration constants C1..C6 of Tables 1-2 (Eqs. 25-28)
///   brake|accelerate --method M ...  one manoeuvre: trajectory (csv) or summary (table, json)
///   robustness ...                  residual sway against a rope-length error (csv, table)
///   compare ...                     every method side by side (table, csv, json)
///   time-optimal ...                shortest braking / acceleration under --u-max
///                                   (pendulum_time_optimal_command.cpp)

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "liftdyn/crane/comparison.hpp"
#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/studies.hpp"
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
std::optional<SwayModel> sway_model(const ManoeuvreOptions& o) { return o.model.model(o.L); }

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
  o.model.check_rope(model, T);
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
  double dt = kDefaultSampleStep;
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
  const ManoeuvreSummary s = checked_summary(m, trolley, OptionSpelling::kFlag);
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
  RobustnessOptions robustness;  ///< --error-max, --steps (spelled as flags in messages).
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
  c.robustness.validate();
  const std::vector<Manoeuvre> plans = plan_all(c, sway_model(c.options), false);
  const RobustnessTable t = robustness_table(plans, c.robustness);
  Document d = pendulum_document(
      fmt::format("residual sway amplitude [rad] against the rope-length error, L = {} m, V = {} m/s",
                  c.options.L, c.options.V));
  d.add("task", "", c.task);
  d.add("L", "m", c.options.L);
  d.add("V", "m/s", c.options.V);
  d.add("T_optimal", "s", plans[static_cast<std::size_t>(Method::kOptimal)].T);
  Table& table = d.add_table("rows");
  table.columns = {{"length_error", "-"}, {"L_true", "m"}};
  for (const Manoeuvre& m : plans) table.columns.push_back({enum_name(m.request.method), "rad"});
  for (std::size_t k = 0; k < t.length_error.size(); ++k) {
    std::vector<Value> row{t.length_error[k], t.L_true[k]};
    for (const std::vector<double>& residual : t.residual) row.push_back(number(residual[k]));
    table.add_row(std::move(row));
  }
  emit(d, parse_format(c.options.format));
}

/// Every method's row with its status and message: a method that is refused or fails leaves the
/// others' rows (exit 3 after the table when one failed numerically; an error when none is usable).
void run_compare(const StudyCommand& c) {
  const ManoeuvreOptions& o = c.options;
  const ManoeuvreRequest request =
      make_request(o, std::nullopt, parse_enum<crane::Task>(c.task), Method::kOptimal);
  require_shared_bounds(request, OptionSpelling::kFlag);
  const std::optional<SwayModel> model = sway_model(o);
  if (o.T) check_rope(o, model, *o.T);  // before the optimal plans integrate that rope
  ManoeuvreRequest planned = request;
  planned.model = model;
  const std::vector<MethodComparison> rows = compare_methods(
      plan_each_method(planned, true, true), o.trolley, model, [&](double T) { check_rope(o, model, T); },
      OptionSpelling::kFlag);
  if (std::none_of(rows.begin(), rows.end(), [](const MethodComparison& r) { return r.ok(); }))
    throw CommandFailure(rows.front().message, rows.front().numerical_failure ? kExitNumerical : kExitUsage);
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
  for (const MethodComparison& r : rows) {
    std::vector<Value> row{enum_name(r.method), number(r.T)};
    if (r.ok()) {
      const ManoeuvreSummary& s = *r.summary;
      row.insert(row.end(), {s.u_peak, s.psi_max, s.cost, s.F_max, number(r.residual_minus10),
                             number(r.residual_plus10)});
      if (model) row.push_back(number(r.residual_model));
    } else {
      row.insert(row.end(), table.columns.size() - 4, nullptr);
      if (r.numerical_failure && !d.numerical_failure)
        d.numerical_failure = fmt::format("{}: {}", enum_name(r.method), r.message);
    }
    row.insert(row.end(), {r.status, r.message});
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
  robustness->robustness.spelling = OptionSpelling::kFlag;
  robustness_sub->add_option(
      "--error-max", robustness->robustness.error_max,
      fmt::format("largest relative length error (default {})", RobustnessOptions{}.error_max));
  robustness_sub
      ->add_option("--steps", robustness->robustness.steps,
                   fmt::format("number of errors from -error-max to +error-max, >= 2 (default {})",
                               RobustnessOptions{}.steps))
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
