#pragma once
/// \file options.hpp
/// Options shared by the subcommands: lift selection (--lift, --lifts, --model) and --format.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace liftdyn::cli {

/// --lifts FILE and --model eq12|appendix-a.
struct LiftsFileOptions {
  /// Not given: the bundled data/ship_lifts.csv; "-": standard input; "" is refused.
  std::optional<std::string> lifts_file;
  std::string model = "eq12";
  LiftTable load() const;
  ModelVariant variant() const { return parse_enum<ModelVariant>(model); }
};

/// --lift NAME plus the LiftsFileOptions.
struct LiftOptions : LiftsFileOptions {
  std::string lift;
  LiftRecord load_lift() const;
};

void add_lifts_file_options(CLI::App* command, LiftsFileOptions& options);
void add_lift_options(CLI::App* command, LiftOptions& options);
/// --format with the allowed values, the first being the default.
void add_format_option(CLI::App* command, std::string& format, const std::vector<std::string>& allowed);
/// A required finite number > 0 (e.g. --a): CLI11 validator with the option's name in the message.
CLI::Validator positive_finite();
/// Any finite number (e.g. an initial displacement): refuses nan, inf and text.
CLI::Validator finite_number();

}  // namespace liftdyn::cli
