#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "liftdyn/report/reproduction_report.hpp"
#include "output.hpp"

namespace liftdyn::cli {

void register_report_command(CLI::App& app) {
  auto output = std::make_shared<std::optional<std::string>>();
  CLI::App* sub = app.add_subcommand(
      "report", "the reproduction report docs/reproduction.md: every published number beside the engine's");
  add_output_option(sub, *output);
  // The path is checked when parsed (before the seconds of computing) and written whole or not at all.
  sub->callback([output] {
    const std::string report = liftdyn::report::reproduction_report();
    if (*output)
      write_file(**output, report);
    else
      write_stdout(report);
  });
}

}  // namespace liftdyn::cli
