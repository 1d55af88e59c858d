/// `liftdyn pendulum time-optimal --L L --V V --u-max U`: the shortest braking (or acceleration) that
/// ends without sway under |u| <= U (crane/time_optimal.hpp), its bang-bang command and switching times,
/// the same time found independently from the dual bound, and the durations the fixed-T methods need
/// under the same bound.

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "options.hpp"
#include "output.hpp"
#include "pendulum_model_options.hpp"

namespace liftdyn::cli {
namespace {

using namespace liftdyn::crane;

struct TimeOptimalCommand {
  double L = 0.0;
  double V = 0.0;
  double u_max = 0.0;
  std::string task = "brake";
  double dt = 0.01;
  TrolleyData trolley;
  std::string format;
};

/// T of `method` under the bound, or nothing when the method refuses it.
std::optional<double> duration_under_bound(const TimeOptimalCommand& c, Task task, Method method) {
  ManoeuvreRequest request;
  request.task = task;
  request.method = method;
  request.pendulum.L = c.L;
  request.V = c.V;
  request.u_max = c.u_max;
  try {
    return plan_manoeuvre(request).T;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // digital damping: the bound needs a first stage beyond T_n / 2
  }
}

void run_time_optimal(const TimeOptimalCommand& c) {
  c.trolley.validate();
  const Task task = parse_enum<Task>(c.task);
  ManoeuvreRequest request;
  request.task = task;
  request.method = Method::kTimeOptimal;
  request.pendulum.L = c.L;
  request.V = c.V;
  request.u_max = c.u_max;
  const Manoeuvre m = plan_manoeuvre(request);
  require_planned(m);
  const ManoeuvreSummary s = summarize(m, c.trolley);
  check_finite(s, request);
  if (c.format == "csv") {
    emit(trajectory_csv(sample_manoeuvre(m, c.trolley, c.dt)));
    return;
  }
  const TimeOptimal fastest = time_optimal(request.pendulum, task, c.V, c.u_max);
  const double dual_T = shortest_feasible_time(request.pendulum, c.V, c.u_max);
  const Method others[] = {Method::kAdaptive, Method::kDigital, Method::kZv, Method::kZvd, Method::kEi};
  if (c.format == "json") {
    nlohmann::json j{{"task", enum_name(task)},
                     {"L", c.L},
                     {"V", c.V},
                     {"u_max", c.u_max},
                     {"T_min", fastest.T_min},
                     {"T_min_dual", dual_T},
                     {"pulses", fastest.pulses},
                     {"pulse_width", fastest.pulse_width},
                     {"switching", fastest.switching},
                     {"cost", s.cost},
                     {"psi_max", s.psi_max},
                     {"u_peak", s.u_peak},
                     {"F_max", s.F_max},
                     {"residual_psi", s.residual_psi},
                     {"residual_psi_dot", s.residual_psi_dot},
                     {"stages", nlohmann::json::array()},
                     {"T_fixed_methods", nlohmann::json::object()}};
    for (const ControlStage& stage : m.stages)
      j["stages"].push_back({{"duration", stage.duration}, {"u", stage.u}});
    for (const Method method : others)
      j["T_fixed_methods"][enum_name(method)] = json_number(duration_under_bound(c, task, method));
    emit(j.dump(2) + "\n");
    return;
  }
  TextTable table{{"quantity", "value", "unit"},
                  {{"T_min", format_number(fastest.T_min), "s"},
                   {"T_min_dual", format_number(dual_T), "s"},
                   {"pulses", std::to_string(fastest.pulses), "-"},
                   {"pulse_width", format_number(fastest.pulse_width), "s"},
                   {"cost", format_number(s.cost), "-"},
                   {"psi_max", format_number(s.psi_max), "rad"},
                   {"F_max", format_number(s.F_max), "N"},
                   {"residual_psi", format_number(s.residual_psi), "rad"}}};
  for (const Method method : others)
    table.rows.push_back(
        {std::string("T_") + enum_name(method), format_number(duration_under_bound(c, task, method)), "s"});
  emit(fmt::format("pendulum time-optimal {}, L = {} m, V = {} m/s, u_max = {} m/s^2\n", enum_name(task),
                   format_number(c.L), format_number(c.V), format_number(c.u_max)) +
       render_table(table));
}

}  // namespace

void register_pendulum_time_optimal(CLI::App* pendulum) {
  auto command = std::make_shared<TimeOptimalCommand>();
  CLI::App* sub = pendulum->add_subcommand(
      "time-optimal", "shortest zero-sway braking or acceleration under |u| <= u_max (bang-bang)");
  sub->add_option("--L", command->L, "rope length L [m], > 0")->required();
  sub->add_option("--V", command->V, "stationary trolley speed V [m/s], >= 0")->required();
  sub->add_option("--u-max", command->u_max, "limit on |u| [m/s^2], > 0")->required();
  sub->add_option("--task", command->task, "brake (default) or accelerate")
      ->check(CLI::IsMember({"brake", "accelerate"}));
  sub->add_option("--dt", command->dt, "sampling step of the csv trajectory [s] (default 0.01)");
  sub->add_option("--m1", command->trolley.m1, "mass of grab and cargo m1 [kg] (default 12500)");
  sub->add_option("--m2", command->trolley.m2, "mass of the trolley m2 [kg] (default 15000)");
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run_time_optimal(*command); });
}

}  // namespace liftdyn::cli
