/// `liftdyn pendulum ...`: the crane trolley with a constant-length pendulum (paper 2).
///   constants --T-factor F          integration constants C1..C6 of Tables 1-2 (Eqs. 25-28)
///   brake|accelerate --method M ...  one manoeuvre: trajectory (csv) or summary (table, json)
///   robustness ...                  residual sway against a rope-length error (csv, table)
///   compare ...                     every method side by side (table, csv, json)
///   time-optimal ...                shortest braking / acceleration under --u-max
///                                   (pendulum_time_optimal_command.cpp)

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "options.hpp"
#include "output.hpp"
#include "pendulum_model_options.hpp"

namespace liftdyn::cli {
namespace {

using namespace liftdyn::crane;

/// Rope lengths and trolley speeds of paper 2, Tables 1-2 (the speeds 3, 3.78 and 4.8 km/h).
constexpr double kTableLengths[] = {6.0, 7.0, 8.0};
constexpr double kTableSpeeds[] = {5.0 / 6.0, 1.05, 4.0 / 3.0};

/// Options shared by the manoeuvre commands.
struct ManoeuvreOptions {
  double L = 0.0;
  double V = 0.0;
  std::optional<double> T;
  std::optional<double> u_max;
  TrolleyData trolley;  ///< Paper 2, Sec. 3 unless --m1 / --m2 override.
  SwayModelOptions model;
  std::string format;
};

void add_manoeuvre_options(CLI::App* sub, ManoeuvreOptions& o, const std::string& T_help) {
  sub->add_option("--L", o.L, "rope length L [m], > 0")->required();
  sub->add_option("--V", o.V, "stationary trolley speed V [m/s], >= 0")->required();
  sub->add_option("--T", o.T, T_help);
  sub->add_option("--u-max", o.u_max,
                  "limit on |u| [m/s^2], > 0: optimal solves the bounded problem, the others respect it or "
                  "refuse");
  sub->add_option("--m1", o.trolley.m1, "mass of grab and cargo m1 [kg] (default 12500, paper 2 Sec. 3)");
  sub->add_option("--m2", o.trolley.m2, "mass of the trolley m2 [kg] (default 15000, paper 2 Sec. 3)");
  add_sway_model_options(sub, o.model);
}

ManoeuvreRequest make_request(const ManoeuvreOptions& o, Task task, Method method) {
  o.trolley.validate();
  ManoeuvreRequest request;
  request.task = task;
  request.method = method;
  request.pendulum.L = o.L;
  request.V = o.V;
  request.u_max = o.u_max;
  if (method == Method::kOptimal) request.T = o.T;
  if (method == Method::kOptimal && o.model.any()) request.model = make_sway_model(o.model, o.L);
  return request;
}

/// Plans and checks the plan's status (an error naming the flags otherwise).
Manoeuvre plan_checked(const ManoeuvreOptions& o, Task task, Method method) {
  if (method == Method::kOptimal && o.model.any() && o.T)
    check_rope_length(o.model, make_sway_model(o.model, o.L), *o.T);
  Manoeuvre m = plan_manoeuvre(make_request(o, task, method));
  require_planned(m);
  if (o.model.any()) check_rope_length(o.model, make_sway_model(o.model, o.L), m.T);
  return m;
}

// ---- constants -------------------------------------------------------------------------------

struct ConstantsCommand {
  double T_factor = 1.0;
  std::string task = "brake";
  std::string format;
};

void run_constants(const ConstantsCommand& c) {
  if (!(std::isfinite(c.T_factor) && c.T_factor > 0.0))
    throw std::invalid_argument(
        fmt::format("pendulum constants: --T-factor must be > 0, got {}", c.T_factor));
  TextTable table{{"L", "V", "C1", "C2", "C3", "C4", "C5", "C6"}, {}};
  for (const double L : kTableLengths) {
    const Pendulum p{L};
    const double T = c.T_factor * p.period();
    // The conditioning of the boundary-value problem depends on L and T only, not on V.
    if (!solve_optimal_exact(p, Task::kBrake, 1.0, T).well_conditioned)
      throw std::invalid_argument(fmt::format(
          "pendulum constants: --T-factor {} gives T = {:.6g} s for L = {} m: the boundary-value problem is "
          "ill-conditioned (condition number above {:.0e})",
          c.T_factor, T, L, kMaxBoundaryConditionNumber));
    for (const double V : kTableSpeeds) {
      const IntegrationConstants C = integration_constants(p, parse_enum<crane::Task>(c.task), V, T);
      std::vector<std::string> row{format_number(L), format_number(V)};
      for (int i = 0; i < 6; ++i) row.push_back(format_number(C[i]));
      table.rows.push_back(row);
    }
  }
  emit(c.format == "csv" ? render_csv(table) : render_table(table));
}

// ---- brake | accelerate ----------------------------------------------------------------------

struct ManoeuvreCommand {
  Task task = Task::kBrake;
  ManoeuvreOptions options;
  std::string method;
  double dt = 0.01;
};

nlohmann::json optimal_details(const Manoeuvre& m) {
  const Pendulum& p = m.request.pendulum;
  const OptimalShooting shot = solve_optimal_shooting(p, m.request.task, m.request.V, m.T);
  const IntegrationConstants C = integration_constants(p, m.request.task, m.request.V, m.T);
  // Largest difference between the closed form (25)-(28) and the exact solution on the summary grid.
  const ClosedFormCoefficients cf = closed_form_coefficients(p);
  double closed_form_deviation = 0.0;
  for (int i = 0; i <= kSummaryPointsPerPeriod; ++i) {
    const double t = m.T * i / kSummaryPointsPerPeriod;
    const CostateVector X = optimal_state_at(m.optimal, t);
    Eigen::Vector4d exact;
    exact << X.head<3>(), control_row(p) * X;
    closed_form_deviation =
        std::max(closed_form_deviation, (closed_form_basis(p, cf, t) * C - exact).cwiseAbs().maxCoeff());
  }
  return {{"condition_number", m.optimal.condition_number},
          {"constants", std::vector<double>(C.data(), C.data() + 6)},
          {"closed_form_max_deviation", closed_form_deviation},
          {"shooting",
           {{"status", enum_name(shot.report.status)},
            {"iterations", shot.report.iterations},
            {"flow_evaluations", shot.report.flow_evaluations},
            {"residual_norm", shot.report.residual_norm},
            {"costate_max_deviation", (shot.solution.initial - m.optimal.initial).cwiseAbs().maxCoeff()},
            {"cost", optimal_cost(shot.solution)}}}};
}

void run_manoeuvre(const ManoeuvreCommand& c) {
  const Method method = parse_enum<crane::Method>(c.method);
  const Manoeuvre m = plan_checked(c.options, c.task, method);
  const TrolleyData& trolley = c.options.trolley;
  const ManoeuvreSummary s = summarize(m, trolley);
  check_finite(s, m.request);
  const bool model = c.options.model.any();
  if (c.options.format == "csv") {
    emit(trajectory_csv(model
                            ? sample_response(m, make_sway_model(c.options.model, c.options.L), trolley, c.dt)
                            : sample_manoeuvre(m, trolley, c.dt)));
    return;
  }
  if (c.options.format == "json") {
    nlohmann::json j{{"task", enum_name(c.task)},
                     {"method", enum_name(method)},
                     {"L", c.options.L},
                     {"V", c.options.V},
                     {"u_max", json_number(c.options.u_max)},
                     {"T", s.T},
                     {"cost", s.cost},
                     {"psi_max", s.psi_max},
                     {"u_peak", s.u_peak},
                     {"residual_psi", s.residual_psi},
                     {"residual_psi_dot", s.residual_psi_dot},
                     {"F_max", s.F_max},
                     {"stages", nlohmann::json::array()}};
    for (const ControlStage& stage : m.stages)
      j["stages"].push_back({{"duration", stage.duration}, {"u", stage.u}});
    if (method == Method::kOptimal) j["optimal"] = optimal_details(m);
    if (m.controlled)
      j["bounded"] = {{"status", enum_name(m.controlled->status)},
                      {"continuation_steps", m.controlled->continuation_steps},
                      {"iterations", m.controlled->report.iterations},
                      {"flow_evaluations", m.controlled->report.flow_evaluations},
                      {"residual_norm", m.controlled->report.residual_norm}};
    if (model)
      j["model"] = model_response_json(c.options.model, make_sway_model(c.options.model, c.options.L), m);
    emit(j.dump(2) + "\n");
    return;
  }
  TextTable table{{"quantity", "value", "unit"},
                  {{"T", format_number(s.T), "s"},
                   {"cost", format_number(s.cost), "-"},
                   {"psi_max", format_number(s.psi_max), "rad"},
                   {"u_peak", format_number(s.u_peak), "m/s^2"},
                   {"residual_psi", format_number(s.residual_psi), "rad"},
                   {"residual_psi_dot", format_number(s.residual_psi_dot), "rad/s"},
                   {"F_max", format_number(s.F_max), "N"}}};
  if (model) {
    const ModelResponse r = model_response(m, make_sway_model(c.options.model, c.options.L));
    table.rows.push_back({"residual_model", format_number(r.residual), "rad"});
    table.rows.push_back({"psi_max_model", format_number(r.psi_max), "rad"});
  }
  emit(fmt::format("pendulum {} by {} damping, L = {} m, V = {} m/s\n", enum_name(c.task), enum_name(method),
                   format_number(c.options.L), format_number(c.options.V)) +
       render_table(table));
}

// ---- robustness and compare ------------------------------------------------------------------

struct StudyCommand {
  ManoeuvreOptions options;
  std::string task = "brake";
  double error_max = 0.2;
  int steps = 41;
};

/// One plan per method; optimal at --T or, by default, at T = 2 pi sqrt(L/g) (Table 1's T) and, when
/// `also_digital_time`, a second optimal plan at T = (3 pi/2) sqrt(L/g) (Table 2's T), so each
/// paper method has an optimal plan of its own duration beside it.
std::vector<Manoeuvre> plan_all(const StudyCommand& c, bool also_digital_time) {
  const Task task = parse_enum<crane::Task>(c.task);
  ManoeuvreOptions o = c.options;
  const bool default_time = !o.T;
  if (default_time) o.T = Pendulum{o.L}.period();
  std::vector<Manoeuvre> plans;
  for (const Method method : kAllMethods) plans.push_back(plan_checked(o, task, method));
  if (default_time && also_digital_time) {
    o.T = 0.75 * *o.T;
    plans.push_back(plan_checked(o, task, Method::kOptimal));
  }
  if (also_digital_time && o.u_max) plans.push_back(plan_checked(o, task, Method::kTimeOptimal));
  return plans;
}

void run_robustness(const StudyCommand& c) {
  if (!(std::isfinite(c.error_max) && c.error_max > 0.0 && c.error_max < 1.0))
    throw std::invalid_argument(
        fmt::format("pendulum robustness: --error-max must be in (0, 1), got {}", c.error_max));
  numerics::require_grid_points("--steps", c.steps);
  const std::vector<Manoeuvre> plans = plan_all(c, false);
  TextTable table{{"length_error", "L_true"}, {}};
  for (const Method method : kAllMethods) table.columns.push_back(enum_name(method));
  for (int i = 0; i < c.steps; ++i) {
    const double e = numerics::grid_point(-c.error_max, c.error_max, i, c.steps);
    std::vector<std::string> row{format_number(e), format_number(c.options.L * (1.0 + e))};
    for (const Manoeuvre& m : plans) row.push_back(format_number(residual_sway(m, e)));
    table.rows.push_back(row);
  }
  emit(c.options.format == "csv" ? render_csv(table) : render_table(table));
}

void run_compare(const StudyCommand& c) {
  const std::vector<Manoeuvre> plans = plan_all(c, true);
  const TrolleyData& trolley = c.options.trolley;
  TextTable table{
      {"method", "T", "u_peak", "psi_max", "cost", "F_max", "residual_minus10", "residual_plus10"}, {}};
  const bool model = c.options.model.any();
  if (model) table.columns.push_back("residual_model");
  nlohmann::json j = nlohmann::json::array();
  for (const Manoeuvre& m : plans) {
    const ManoeuvreSummary s = summarize(m, trolley);
    check_finite(s, m.request);
    const double minus = residual_sway(m, -0.1);
    const double plus = residual_sway(m, 0.1);
    table.rows.push_back({enum_name(m.request.method), format_number(s.T), format_number(s.u_peak),
                          format_number(s.psi_max), format_number(s.cost), format_number(s.F_max),
                          format_number(minus), format_number(plus)});
    j.push_back({{"method", enum_name(m.request.method)},
                 {"T", s.T},
                 {"u_peak", s.u_peak},
                 {"psi_max", s.psi_max},
                 {"cost", s.cost},
                 {"F_max", s.F_max},
                 {"residual_minus10", minus},
                 {"residual_plus10", plus}});
    if (model) {
      const double r = model_response(m, make_sway_model(c.options.model, c.options.L)).residual;
      table.rows.back().push_back(format_number(r));
      j.back()["residual_model"] = r;
    }
  }
  if (c.options.format == "json")
    emit(j.dump(2) + "\n");
  else
    emit(c.options.format == "csv" ? render_csv(table) : render_table(table));
}

void add_study_options(CLI::App* sub, StudyCommand& c) {
  add_manoeuvre_options(sub, c.options, "time of the optimal manoeuvre [s] (default 2 pi sqrt(L/g))");
  sub->add_option("--task", c.task, "brake (default) or accelerate")
      ->check(CLI::IsMember({"brake", "accelerate"}));
}

}  // namespace

void register_pendulum_command(CLI::App& app) {
  CLI::App* pendulum =
      app.add_subcommand("pendulum", "crane trolley with a constant-length pendulum (paper 2)");
  pendulum->require_subcommand(1);

  auto constants = std::make_shared<ConstantsCommand>();
  CLI::App* sub =
      pendulum->add_subcommand("constants", "integration constants C1..C6 of Eqs. (25)-(28), Tables 1-2");
  sub->add_option("--T-factor", constants->T_factor, "T = F * 2 pi sqrt(L/g) (1: Table 1, 0.75: Table 2)")
      ->required();
  sub->add_option("--task", constants->task, "brake (default, Tables 1-2) or accelerate")
      ->check(CLI::IsMember({"brake", "accelerate"}));
  add_format_option(sub, constants->format, {"table", "csv"});
  sub->callback([constants] { run_constants(*constants); });

  for (const Task task : {Task::kBrake, Task::kAccelerate}) {
    auto command = std::make_shared<ManoeuvreCommand>();
    command->task = task;
    sub =
        pendulum->add_subcommand(enum_name(task), task == Task::kBrake ? "brake from V to rest (Eq. 7)"
                                                                       : "accelerate from rest to V (Eq. 6)");
    sub->add_option("--method", command->method, "adaptive, digital, optimal, zv, zvd or ei")->required();
    add_manoeuvre_options(sub, command->options,
                          "manoeuvre time [s], required by optimal, ignored by the others");
    sub->add_option("--dt", command->dt, "sampling step of the csv trajectory [s] (default 0.01)");
    add_format_option(sub, command->options.format, {"table", "csv", "json"});
    sub->callback([command] { run_manoeuvre(*command); });
  }

  auto robustness = std::make_shared<StudyCommand>();
  sub = pendulum->add_subcommand("robustness",
                                 "residual sway amplitude [rad] of every method vs rope-length error");
  add_study_options(sub, *robustness);
  sub->add_option("--error-max", robustness->error_max, "largest relative length error (default 0.2)");
  sub->add_option("--steps", robustness->steps,
                  "number of errors from -error-max to +error-max (default 41)");
  add_format_option(sub, robustness->options.format, {"table", "csv"});
  sub->callback([robustness] { run_robustness(*robustness); });

  auto compare = std::make_shared<StudyCommand>();
  sub = pendulum->add_subcommand("compare",
                                 "every method side by side (residuals at -10 % and +10 % length error); "
                                 "without --T, optimal at both paper times");
  add_study_options(sub, *compare);
  add_format_option(sub, compare->options.format, {"table", "csv", "json"});
  sub->callback([compare] { run_compare(*compare); });

  register_pendulum_time_optimal(pendulum);
}

}  // namespace liftdyn::cli
