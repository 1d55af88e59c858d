#pragma once
/// \file commands.hpp
/// The subcommands of the `liftdyn` program (the fixed interface: docs/cli.md).
/// Each registers itself on the application; its callback computes everything first and prints the
/// whole result at once, so an error never leaves a partial result on stdout.

#include <CLI/CLI.hpp>

namespace liftdyn::cli {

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
void register_uncertainty_command(CLI::App& app);
void register_sobol_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app);
void register_report_command(CLI::App& app);

}  // namespace liftdyn::cli
