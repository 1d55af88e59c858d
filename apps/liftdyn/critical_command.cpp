#include <fmt/format.h>

#include <stdexcept>

#include "commands.hpp"
#include "integrator_flags.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"

namespace liftdyn::cli {
namespace {

struct CriticalCommand {
  LiftOptions lift;
  std::string method;
  bool undamped = false;
  std::string format;
  IntegratorFlags integrator;  // --method time
  double tolerance = 1e-3;     // --method time: bisection tolerance [m]
};

CriticalDistance compute(const CriticalCommand& command, const LiftParameters& p) {
  CriticalDistanceOptions options;
  options.variant = command.lift.variant();
  if (command.method == "static") return a_cr_static(p, options);
  if (command.method == "eigen") return a_cr_eigen(p, options);
  if (command.method == "time") {
    TimeCriticalDistanceOptions time;
    time.variant = options.variant;
    time.bisection.integrator = command.integrator.options();
    time.bisection.tolerance = command.tolerance;
    Progress progress;
    if (progress.enabled()) {
      time.bisection.progress = [&](int runs, double a_diverging, double a_stable) {
        progress.update(fmt::format("critical --method time: run {}, bracket [{:.4f}, {:.4f}] m", runs,
                                    a_diverging, a_stable));
      };
    }
    return a_cr_time(p, time);
  }
  if (command.method == "eq18") return a_cr_eq18_result(p);
  throw std::invalid_argument("critical: --method " + command.method + " is not available in this build");
}

void run(const CriticalCommand& command) {
  const LiftRecord record = command.lift.load_lift();
  const LiftParameters p = command.undamped ? record.parameters.undamped() : record.parameters;
  const CriticalDistance c = compute(command, p);
  const std::optional<double> a_cr = c.value();
  if (command.format == "json") {
    emit(
        nlohmann::json{{"lift", p.name},
                       {"method", command.method},
                       {"model", command.lift.model},
                       {"damped", !command.undamped},
                       {"a_cr", json_number(a_cr)},
                       {"status", enum_name(c.status)},
                       {"evaluations", c.evaluations},
                       {"integrator", command.method == "time" ? nlohmann::json(command.integrator.integrator)
                                                               : nlohmann::json(nullptr)},
                       {"message", c.message}}
            .dump(2) +
        "\n");
    return;
  }
  emit(fmt::format("lift {}, method {}, model {}, {}: a_cr = {} m\n{}\n", p.name, command.method,
                   command.lift.model, command.undamped ? "undamped" : "damped",
                   a_cr ? format_number(*a_cr) : "none", c.message));
}

}  // namespace

void register_critical_command(CLI::App& app) {
  auto command = std::make_shared<CriticalCommand>();
  CLI::App* sub = app.add_subcommand("critical", "critical distance of the lifting points a_cr");
  add_lift_options(sub, command->lift);
  sub->add_option("--method", command->method,
                  "eq18 (as printed), static (det S = 0), eigen (max Re = 0), time")
      ->required()
      ->check(CLI::IsMember({"eq18", "static", "eigen", "time"}));
  sub->add_flag("--undamped", command->undamped, "set gamma1 = gamma2 = gamma3 = 0");
  add_integrator_flags(sub, command->integrator, IntegratorKind::kRk45);
  sub->add_option("--tolerance", command->tolerance, "--method time: bisection tolerance on a [m]")
      ->check(positive_finite())
      ->capture_default_str();
  add_format_option(sub, command->format, {"table", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
