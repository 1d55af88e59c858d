#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "commands.hpp"
#include "liftdyn/report/reproduction_report.hpp"
#include "output.hpp"

namespace liftdyn::cli {

void register_report_command(CLI::App& app) {
  auto output = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report", "the reproduction report docs/reproduction.md: every published number beside the engine's");
  sub->add_option("--output", *output, "write the report to FILE instead of stdout");
  sub->callback([output] {
    const auto fail = [&] {
      return std::invalid_argument(fmt::format("--output: cannot write '{}'", *output));
    };
    // Fail before the few seconds of computing when the file cannot be opened (append: nothing is lost).
    if (!output->empty() && !std::ofstream(*output, std::ios::app)) throw fail();
    const std::string report = liftdyn::report::reproduction_report();
    if (output->empty()) {
      write_stdout(report);
      return;
    }
    std::ofstream file(*output, std::ios::binary);
    if (!(file << report) || !file.flush()) throw fail();
  });
}

}  // namespace liftdyn::cli
