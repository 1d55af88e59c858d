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
#include "liftdyn/crane/comparison.hpp"
#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "options.hpp"
#include "output.hpp"
#include "pendulum_model_options.hpp"

namespace liftdyn::cli {
namespace {

using namespace liftdyn::crane;

struct TimeOptimalCommand : TrolleyOptions {
  double u_max = 0.0;
  std::string task = "brake";
  double dt = kDefaultSampleStep;
  std::string format;
};

void run_time_optimal(const TimeOptimalCommand& c) {
  const Task task = parse_enum<Task>(c.task);
  const ManoeuvreRequest request = c.request(task, Method::kTimeOptimal, c.u_max);
  const Manoeuvre m = plan_manoeuvre(request);
  require_planned(m);
  const ManoeuvreSummary s = checked_summary(m, c.trolley, OptionSpelling::kFlag);
  const TimeOptimal fastest = time_optimal(request.pendulum, task, c.V, c.u_max);
  Document d =
      pendulum_document(fmt::format("pendulum time-optimal {}, L = {} m, V = {} m/s, u_max = {} m/s^2",
                                    enum_name(task), c.L, c.V, c.u_max));
  add_trajectory(d, sample_manoeuvre(m, c.trolley, c.dt));
  d.add("task", "", enum_name(task));
  d.add("L", "m", c.L);
  d.add("V", "m/s", c.V);
  d.add("u_max", "m/s^2", c.u_max);
  d.add("m1", "kg", c.trolley.m1);
  d.add("m2", "kg", c.trolley.m2);
  std::vector<Entry> bang_bang = field_entries(fastest);
  insert_after(bang_bang, "T_min",
               {"T_min_dual", "s", shortest_feasible_time(request.pendulum, c.V, c.u_max)});
  insert_after(bang_bang, "pulse_width", {"switching", "s", fastest.switching});
  d.add_entries(std::move(bang_bang));
  d.add_fields(s);
  d.add_field_table("stages", m.stages);
  Group fixed;
  for (const auto& [method, T] : fixed_method_durations(request))
    fixed.entries.push_back({enum_name(method), "s", number(T)});
  d.add("T_fixed_methods", "", fixed);
  emit(d, parse_format(c.format));
}

}  // namespace

void register_pendulum_time_optimal(CLI::App* pendulum) {
  auto [sub, command] = add_command<TimeOptimalCommand>(
      *pendulum, "time-optimal", "shortest zero-sway braking or acceleration under |u| <= u_max (bang-bang)",
      run_time_optimal);
  add_trolley_options(sub, *command);
  sub->add_option("--u-max", command->u_max, "limit on |u| [m/s^2], > 0")->required();
  sub->add_option("--task", command->task, "brake (default) or accelerate")
      ->check(CLI::IsMember(enum_name_list<crane::Task>()));
  sub->add_option("--dt", command->dt, "sampling step of the csv trajectory [s] (default 0.01)");
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
