/// The `liftdyn` command-line program: parses, calls the library, formats. Errors go to stderr as
/// one line "liftdyn: error: ..." with exit code 2 (bad usage or input) and nothing on stdout.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"liftdyn: dynamic stability of fully balanced hoist vertical ship lifts and anti-sway "
               "planning of crane trolleys"};
  app.require_subcommand(1);
  liftdyn::cli::register_batch_command(app);
  liftdyn::cli::register_stability_command(app);
  liftdyn::cli::register_critical_command(app);
  liftdyn::cli::register_pendulum_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "liftdyn: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liftdyn: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
