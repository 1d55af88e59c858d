/// The `liftdyn` command-line program: parses, calls the library, emits (output.hpp). Errors go to
/// stderr as one line "liftdyn: error: ..."; exit codes as kExitCodeHelp (docs/cli.md).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"

int main(int argc, char** argv) {
  using namespace liftdyn::cli;
  CLI::App app{
      "liftdyn: dynamic stability of fully balanced hoist vertical ship lifts and anti-sway "
      "planning of crane trolleys"};
  app.require_subcommand(1);
  app.set_version_flag("--version", program_version());
  app.footer(kExitCodeHelp);
  register_commands(app);
  try {
    if (const auto problem = command_word_problem(app, argc, argv)) {
      std::fprintf(stderr, "liftdyn: error: %s\n", problem->c_str());
      return kExitUsage;
    }
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "liftdyn: error: %s\n", e.what());
    return kExitUsage;
  } catch (const NumericalFailure& e) {
    std::fprintf(stderr, "liftdyn: error: %s\n", e.what());
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liftdyn: error: %s\n", e.what());
    return kExitUsage;
  }
  return kExitOk;
}
