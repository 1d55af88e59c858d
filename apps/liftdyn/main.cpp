/// The `liftdyn` command-line program: parses, calls the library, emits (output.hpp). Errors go to
/// stderr as one line "liftdyn: error: ..."; exit codes as kExitCodeHelp (docs/cli.md).
/// run() is the whole program; main() starts MPI where the program was started by mpirun and calls it,
/// so the fuzz harness (tests/fuzz/) calls run() too, compiling this file with LIFTDYN_CLI_NO_MAIN.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "distributed.hpp"
#include "output.hpp"

int liftdyn::cli::run(int argc, char** argv) {
  // Under mpirun every rank meets the same bad input; rank 0 alone says so. Control bytes of an echoed
  // value or path (ESC, CR, NUL, ...) are shown escaped, whichever message carries them.
  auto error = [](const std::string& text, int code) {
    if (is_root_process()) std::fprintf(stderr, "liftdyn: error: %s\n", escape_control_bytes(text).c_str());
    return code;
  };
  CLI::App app{
      "liftdyn: dynamic stability of fully balanced hoist vertical ship lifts and anti-sway "
      "planning of crane trolleys"};
  app.require_subcommand(1);
  app.set_version_flag("--version", program_version());
  app.footer(kExitCodeHelp);
  register_commands(app);
  try {
    if (const auto problem = command_word_problem(app, argc, argv)) return error(*problem, kExitUsage);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return error(e.what(), kExitUsage);
  } catch (const CommandFailure& e) {
    return error(e.what(), e.exit_code);
  } catch (const std::bad_alloc&) {
    return error("out of memory", kExitUsage);
  } catch (const std::exception& e) {
    return error(e.what(), kExitUsage);
  }
  return kExitOk;
}

#ifndef LIFTDYN_CLI_NO_MAIN
int main(int argc, char** argv) {
  const liftdyn::cli::DistributedSession session(argc, argv);  // MPI only when started by mpirun
  return liftdyn::cli::run(argc, argv);
}
#endif
