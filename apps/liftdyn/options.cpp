#include "options.hpp"

#include <cmath>
#include <iostream>

namespace liftdyn::cli {

LiftTable LiftsFileOptions::load() const {
  if (!lifts_file) return bundled_lift_table();
  if (*lifts_file == "-") return parse_lift_table(std::cin, "standard input");
  return read_lift_table(*lifts_file);
}

LiftRecord LiftOptions::load_lift() const { return load().find(lift); }

void add_lifts_file_options(CLI::App* command, LiftsFileOptions& options) {
  command->add_option("--lifts", options.lifts_file,
                      "lifts file, - for standard input (default: the bundled data/ship_lifts.csv)");
  command->add_option("--model", options.model, "model variant: eq12 (Eqs. 12, default) or appendix-a")
      ->check(CLI::IsMember({"eq12", "appendix-a"}));
}

void add_lift_options(CLI::App* command, LiftOptions& options) {
  command->add_option("--lift", options.lift, "lift name (case-insensitive)")->required();
  add_lifts_file_options(command, options);
}

void add_format_option(CLI::App* command, std::string& format, const std::vector<std::string>& allowed) {
  format = allowed.front();
  command->add_option("--format", format, "output format")->check(CLI::IsMember(allowed));
}

namespace {

/// A CLI11 validator: the text must be a number that `accept` takes, else "must be <requirement>".
CLI::Validator number_validator(bool (*accept)(double), const std::string& requirement,
                                const std::string& name) {
  return CLI::Validator(
      [accept, requirement](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!accept(v)) return "must be " + requirement + ", got " + text;
        return "";
      },
      name);
}

}  // namespace

CLI::Validator finite_number() {
  return number_validator([](double v) { return std::isfinite(v); }, "a finite number", "FINITE");
}

CLI::Validator positive_finite() {
  return number_validator([](double v) { return std::isfinite(v) && v > 0.0; }, "a finite number > 0",
                          "POSITIVE");
}

}  // namespace liftdyn::cli
