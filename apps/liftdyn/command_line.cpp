#include "command_line.hpp"

#include <fmt/format.h>

#include <vector>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::cli {
namespace {

std::string command_list(CLI::App& app) {
  std::string list;
  for (const CLI::App* c : app.get_subcommands({})) list += (list.empty() ? "" : ", ") + c->get_name();
  return list;
}

std::string path_of(const std::vector<std::string>& words) {
  std::string path;
  for (const std::string& w : words) path += (path.empty() ? "" : " ") + escape_for_message(w);
  return path;
}

}  // namespace

const char* const kExitCodeHelp =
    "Exit codes: 0 success; 2 bad usage or input, or the output could not be written; 3 numerical failure "
    "(an integrator or root finder gave up; the message says which).";

std::optional<std::string> command_word_problem(CLI::App& app, int argc, const char* const* argv) {
  CLI::App* current = &app;
  std::vector<std::string> words;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help" || arg == "--help-all" || (current == &app && arg == "--version"))
      return std::nullopt;
    const auto subcommands = current->get_subcommands({});
    if (subcommands.empty()) {
      // The options of a command: CLI11 checks them, but names a missing required option before an
      // unknown one, so unknown long options are named here first.
      for (int k = i; k < argc; ++k) {
        const std::string word = argv[k];
        const std::string name = word.substr(0, word.find('='));
        if (name.size() > 2 && name.compare(0, 2, "--") == 0 && !current->get_option_no_throw(name))
          return fmt::format("unknown option '{}' for 'liftdyn {}' (--help lists its options)",
                             escape_for_message(name), path_of(words));
      }
      return std::nullopt;
    }
    if (!arg.empty() && arg[0] == '-') {
      return fmt::format("unknown option '{}' {}(usage: liftdyn {}{}COMMAND [OPTIONS]; commands: {})",
                         escape_for_message(arg), words.empty() ? "" : "for '" + path_of(words) + "' ",
                         path_of(words), words.empty() ? "" : " ", command_list(*current));
    }
    CLI::App* next = nullptr;
    for (CLI::App* c : subcommands) {
      if (c->get_name() == arg) next = c;
    }
    words.push_back(arg);
    if (!next) {
      return fmt::format("unknown command '{}' ({}commands: {})", path_of(words),
                         words.size() > 1 ? words.front() + " " : "", command_list(*current));
    }
    current = next;
  }
  if (!current->get_subcommands({}).empty()) {
    return fmt::format("a command is required after '{}' (commands: {}; --help for more)",
                       words.empty() ? "liftdyn" : "liftdyn " + path_of(words), command_list(*current));
  }
  return std::nullopt;
}

}  // namespace liftdyn::cli
