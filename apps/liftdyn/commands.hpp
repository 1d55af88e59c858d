#pragma once
/// \file commands.hpp
/// The subcommands of the `liftdyn` program (the fixed interface: docs/cli.md).
/// Each registers itself on the application; its callback computes everything first and prints the
/// whole result at once, so an error never leaves a partial result on stdout.

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace liftdyn::cli {

/// The whole program: parses argv, runs the command, returns the exit code (docs/cli.md).
int run(int argc, char** argv);

/// Thrown by a command after it printed its complete output when some of its rows failed (each
/// with its status in the output): the program exits with exit_code (2 when a row's input was
/// refused, 3 when a row's computation failed) and what() on stderr.
struct RowsFailed : std::runtime_error {
  RowsFailed(const std::string& message, int code) : std::runtime_error(message), exit_code(code) {}
  int exit_code;
};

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
void register_report_command(CLI::App& app);
void register_uncertainty_command(CLI::App& app);
void register_sobol_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app);
/// `pendulum time-optimal` (registered by register_pendulum_command under `pendulum`).
void register_pendulum_time_optimal(CLI::App* pendulum);

}  // namespace liftdyn::cli
