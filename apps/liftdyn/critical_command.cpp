#include <fmt/format.h>

#include <utility>

#include "commands.hpp"
#include "integrator_flags.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace liftdyn::cli {
namespace {

struct CriticalCommand {
  LiftOptions lift;
  std::string method;
  bool undamped = false;
  std::string format;
  IntegratorFlags integrator;                                 // --method time
  double tolerance = DivergenceBisectionOptions{}.tolerance;  // --method time: the library's 1 mm [m]
};

void run(const CriticalCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftRecord& record = lift.record;
  const LiftParameters p = command.undamped ? record.parameters.undamped() : record.parameters;
  const CriticalMethod method = parse_enum<CriticalMethod>(command.method);
  CriticalDistanceOptions matrix;
  matrix.variant = command.lift.variant();
  TimeCriticalDistanceOptions time;
  time.variant = matrix.variant;
  time.bisection.integrator = command.integrator.options();
  time.bisection.tolerance = command.tolerance;
  Progress progress;
  if (progress.enabled()) {
    time.bisection.progress = [&](int runs, double a_diverging, double a_stable) {
      progress.update(fmt::format("critical --method time: run {}, bracket [{:.4f}, {:.4f}] m", runs,
                                  a_diverging, a_stable));
    };
  }
  const CriticalDistance c = critical_distance(p, method, matrix, time);
  progress.clear();

  Document d = std::move(lift.document);
  d.title = fmt::format("critical distance of {} by {}", p.name, enum_name(method));
  d.add("lift", "", p.name);
  d.add("method", "", enum_name(method));
  d.add("damped", "", p.damped());
  std::vector<Entry> result = field_entries(c);
  insert_after(result, "evaluations",
               {"integrator", "",
                method == CriticalMethod::kTime ? Value(command.integrator.integrator) : Value(nullptr)});
  d.add_entries(std::move(result));
  if (c.status == CriticalStatus::kFailed) d.numerical_failure = "critical distance: " + c.message;
  emit(d, parse_format(command.format));
}

}  // namespace

void register_critical_command(CLI::App& app) {
  auto [sub, command] =
      add_command<CriticalCommand>(app, "critical", "critical distance of the lifting points a_cr", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--method", command->method,
                  "eq18 (as printed), static (det S = 0), eigen (max Re = 0), time")
      ->required()
      ->check(CLI::IsMember(enum_name_list<CriticalMethod>()));
  sub->add_flag("--undamped", command->undamped, "set gamma1 = gamma2 = gamma3 = 0");
  add_integrator_flags(sub, command->integrator, IntegratorKind::kRk45);
  sub->add_option("--tolerance", command->tolerance, "--method time: bisection tolerance on a [m]")
      ->check(positive_finite())
      ->capture_default_str();
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
