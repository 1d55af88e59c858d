/// The `liftdyn` command-line program: parses, calls the library, formats. Errors go to stderr as
/// one line "liftdyn: error: ..." with exit code 2 (bad usage or input) and nothing on stdout; a
/// command that printed every row but failed on some (RowsFailed) exits with its own code.
/// run() is the whole program; main() starts MPI where the program was started by mpirun and calls it,
/// so the fuzz harness (tests/fuzz/) calls run() too, compiling this file with LIFTDYN_CLI_NO_MAIN.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/io/lift_data.hpp"

int liftdyn::cli::run(int argc, char** argv) {
  // Under mpirun every rank meets the same bad input; rank 0 alone says so.
  auto error = [](const std::string& text, int code = 2) {
    if (liftdyn::cli::is_root_process()) std::fprintf(stderr, "liftdyn: error: %s\n", text.c_str());
    return code;
  };
  CLI::App app{
      "liftdyn: dynamic stability of fully balanced hoist vertical ship lifts and anti-sway "
      "planning of crane trolleys"};
  app.require_subcommand(1);
  liftdyn::cli::register_batch_command(app);
  liftdyn::cli::register_stability_command(app);
  liftdyn::cli::register_critical_command(app);
  liftdyn::cli::register_simulate_command(app);
  liftdyn::cli::register_pendulum_command(app);
  liftdyn::cli::register_coeff_min_command(app);
  liftdyn::cli::register_coeff_curve_command(app);
  liftdyn::cli::register_optimize_hd_command(app);
  liftdyn::cli::register_sweep_command(app);
  liftdyn::cli::register_root_locus_command(app);
  liftdyn::cli::register_report_command(app);
  liftdyn::cli::register_uncertainty_command(app);
  liftdyn::cli::register_sobol_command(app);
  liftdyn::cli::register_sensitivity_command(app);
  try {
    const auto commands = app.get_subcommands({});
    const bool known_command =
        argc > 1 && std::any_of(commands.begin(), commands.end(),
                                [&](const CLI::App* c) { return c->get_name() == argv[1]; });
    if (argc > 1 && argv[1][0] != '-' && !known_command) {
      std::string known;
      for (const CLI::App* command : commands) known += (known.empty() ? "" : ", ") + command->get_name();
      return error("unknown command '" + liftdyn::escape_for_message(argv[1]) + "' (commands: " + known +
                   ")");
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const liftdyn::cli::RowsFailed& e) {
    return error(e.what(), e.exit_code);
  } catch (const CLI::ParseError& e) {
    return error(e.what());
  } catch (const std::bad_alloc&) {
    return error("out of memory");
  } catch (const std::exception& e) {
    return error(e.what());
  }
  return 0;
}

#ifndef LIFTDYN_CLI_NO_MAIN
int main(int argc, char** argv) {
  const liftdyn::cli::DistributedSession session(argc, argv);  // MPI only when started by mpirun
  return liftdyn::cli::run(argc, argv);
}
#endif
