#include <fmt/format.h>

#include <cstdio>
#include <utility>

#include "commands.hpp"
#include "integrator_flags.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/simulation.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

struct SimulateCommand {
  LiftOptions lift;
  double a = 0.0;
  SimulationOptions simulation;
  IntegratorFlags integrator;
  bool undamped = false;
  std::string format;
  DofVector q0 = DofVector::Zero();  // initial positions [rad, m], paper 1 Sec. 4 by default
};

void run(const SimulateCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftRecord& record = lift.record;
  const LiftParameters p = command.undamped ? record.parameters.undamped() : record.parameters;
  SimulationOptions options = command.simulation;
  options.integrator = command.integrator.options();
  const Simulation s =
      simulate(state_matrix(p, command.a, command.lift.variant()), initial_state(command.q0), options);
  if (s.summary.status == numerics::IntegrationStatus::kOverflow) {
    throw CommandFailure(
        fmt::format(
            "simulate: the response diverges beyond the range of double ({}); use --stop-on-divergence "
            "or a shorter --t-end",
            s.summary.message),
        kExitNumerical);
  }
  if (s.summary.failed()) {
    throw CommandFailure(
        fmt::format("simulate: the {} integrator gave up ({}): {}", command.integrator.integrator,
                    enum_name(s.summary.status), s.summary.message),
        kExitNumerical);
  }
  if (s.stopped_on_divergence) std::fprintf(stderr, "liftdyn: simulate: %s\n", s.summary.message.c_str());
  Document d = std::move(lift.document);
  d.title = fmt::format("time response of {} at a = {} m", p.name, command.a);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("damped", "", !command.undamped);
  d.add("integrator", "", command.integrator.integrator);
  d.add("integration_status", "", enum_name(s.summary.status));
  d.add("steps", "", std::int64_t{s.summary.steps});
  d.add_field_table("trajectory", s.t.size(), [&](std::size_t k) {
    return SimulationSample{s.t[k], s.x[k]};
  });
  emit(d, parse_format(command.format));
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto [sub, command] = add_command<SimulateCommand>(
      app, "simulate",
      "time response X' = A X from the disturbance of paper 1, Sec. 4 (angles in rad, lengths in m)", run);
  add_lift_options(sub, command->lift);
  sub->add_option("--a", command->a, "distance of the lifting points a [m]")
      ->required()
      ->check(positive_finite());
  sub->add_option("--t-end", command->simulation.t_end, "simulated time [s]")
      ->check(positive_finite())
      ->capture_default_str();
  sub->add_option("--dt", command->simulation.dt, "output step [s]")
      ->check(positive_finite())
      ->capture_default_str();
  add_integrator_flags(sub, command->integrator, IntegratorKind::kRk45);
  sub->add_flag("--undamped", command->undamped, "set gamma1 = gamma2 = gamma3 = 0");
  sub->add_flag("--stop-on-divergence", command->simulation.stop_on_divergence,
                "stop once sqrt(alpha^2 + theta^2) reaches 2 times its initial value (the divergence rule "
                "of critical --method time); says where on stderr");
  command->q0(static_cast<int>(Dof::kAlpha)) = kPaperInitialAlpha;
  command->q0(static_cast<int>(Dof::kTheta)) = kPaperInitialTheta;
  for (int i = 0; i < kNumDof; ++i) {
    const std::string name = enum_name(static_cast<Dof>(i));
    sub->add_option("--" + name + "0", command->q0(i),
                    "initial " + name + (i < static_cast<int>(Dof::kY1) ? " [rad]" : " [m]") + ", at rest")
        ->check(finite_number())
        ->capture_default_str();
  }
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
