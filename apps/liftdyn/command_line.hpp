#pragma once
/// \file command_line.hpp
/// Checks of the command words before CLI11 parses them, so a user meets a message naming what was
/// wrong ("unknown command 'pendulum swing'", "unknown option '--frob'") instead of CLI11's generic
/// "A subcommand is required".

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace liftdyn::cli {

/// The one-line problem with the command words of argv, or nothing when CLI11 can take over: an
/// unknown command at any level, an option before the first command (other than --help and
/// --version), or a missing command.
std::optional<std::string> command_word_problem(CLI::App& app, int argc, const char* const* argv);

/// "Exit codes: ..." for --help and docs/cli.md.
extern const char* const kExitCodeHelp;

}  // namespace liftdyn::cli
