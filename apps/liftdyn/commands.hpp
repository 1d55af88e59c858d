#pragma once
/// \file commands.hpp
/// The subcommands of the `liftdyn` program (the fixed interface: docs/cli.md).
/// Each registers itself on the application; its callback parses, makes one library call and emits one
/// Document (output.hpp), so an error never leaves a partial result on stdout.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>

namespace liftdyn::cli {

/// Adds the subcommand `name` of `parent` that calls `run` on its options struct when chosen. Returns
/// the subcommand, to register the options on, and the struct they fill (owned by the callback).
template <class Command>
std::pair<CLI::App*, Command*> add_command(CLI::App& parent, const std::string& name,
                                           const std::string& description, void (*run)(const Command&)) {
  auto command = std::make_shared<Command>();
  CLI::App* sub = parent.add_subcommand(name, description);
  sub->callback([command, run] { run(*command); });
  return {sub, command.get()};
}

/// The whole program: parses argv, runs the command, returns the exit code (docs/cli.md).
int run(int argc, char** argv);

void register_batch_command(CLI::App& app);
void register_stability_command(CLI::App& app);
void register_critical_command(CLI::App& app);
void register_simulate_command(CLI::App& app);
void register_pendulum_command(CLI::App& app);
void register_coeff_min_command(CLI::App& app);
void register_coeff_curve_command(CLI::App& app);
void register_optimize_hd_command(CLI::App& app);
void register_sweep_command(CLI::App& app);
void register_root_locus_command(CLI::App& app);
void register_lifts_command(CLI::App& app);
void register_report_command(CLI::App& app);
void register_uncertainty_command(CLI::App& app);
void register_sobol_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app);
void register_reliability_command(CLI::App& app);
void register_reliability_design_command(CLI::App& app);
void register_state_space_command(CLI::App& app);
void register_frequency_response_command(CLI::App& app);
void register_forced_response_command(CLI::App& app);
void register_random_response_command(CLI::App& app);
/// `pendulum time-optimal` (registered by register_pendulum_command under `pendulum`).
void register_pendulum_time_optimal(CLI::App* pendulum);

/// Every command above, in the order of `liftdyn --help`.
inline void register_commands(CLI::App& app) {
  register_batch_command(app);
  register_stability_command(app);
  register_critical_command(app);
  register_simulate_command(app);
  register_pendulum_command(app);
  register_coeff_min_command(app);
  register_coeff_curve_command(app);
  register_optimize_hd_command(app);
  register_sweep_command(app);
  register_root_locus_command(app);
  register_lifts_command(app);
  register_report_command(app);
  register_uncertainty_command(app);
  register_sobol_command(app);
  register_sensitivity_command(app);
  register_reliability_command(app);
  register_reliability_design_command(app);
  register_state_space_command(app);
  register_frequency_response_command(app);
  register_forced_response_command(app);
  register_random_response_command(app);
}

}  // namespace liftdyn::cli
