#pragma once
/// \file options.hpp
/// Options shared by the subcommands: lift selection (--lift, --lifts, --model, --damping-ratio),
/// --format, and the first entries of every lift command's output.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "output.hpp"

namespace liftdyn::cli {

/// Every name of E (enum_names.hpp) in table order: the allowed values of an option,
/// `->check(CLI::IsMember(enum_name_list<E>()))`, so a new enumerator is accepted at once.
template <class E>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<E>::kEntries) names.emplace_back(entry.second);
  return names;
}

/// --lifts FILE, --model eq12|appendix-a and --damping-ratio Z.
struct LiftsFileOptions {
  /// Not given: the bundled data/ship_lifts.csv; "-": standard input; "" is refused.
  std::optional<std::string> lifts_file;
  std::string model = "eq12";
  /// Replaces every lift's gammas by the modal-damping rule with this ratio (with_modal_damping()).
  std::optional<double> damping_ratio;
  LiftTable load() const;
  ModelVariant variant() const { return parse_enum<ModelVariant>(model); }
  /// A document for this model, with `lifts_file` and (when given) `damping_ratio` entries.
  Document document(const LiftTable& table) const;
};

/// The lift a command works on and the document its output starts from.
struct ChosenLift {
  LiftRecord record;
  Document document;  ///< LiftsFileOptions::document() of the table the lift came from.
};

/// --lift NAME plus the LiftsFileOptions.
struct LiftOptions : LiftsFileOptions {
  std::string lift;
  /// Loads the table and finds --lift in it (LiftTable::find's error names the known lifts).
  ChosenLift load_lift() const;
};

void add_lifts_file_options(CLI::App* command, LiftsFileOptions& options);
void add_lift_options(CLI::App* command, LiftOptions& options);
/// --a, the distance of the lifting points [m]: required, finite and > 0 (stability, state-space and
/// the load commands).
void add_distance_option(CLI::App* command, double& a);
/// --format with the allowed values, the first being the default.
void add_format_option(CLI::App* command, std::string& format, const std::vector<std::string>& allowed);
/// A finite number > 0 (e.g. --a): CLI11 validator with the option's name in the message.
CLI::Validator positive_finite();
/// Any finite number (e.g. an initial displacement): refuses nan, inf and text.
CLI::Validator finite_number();
/// A finite number >= 0 (e.g. --a-min).
CLI::Validator non_negative_finite();
/// An integer >= minimum (e.g. --threads, --steps).
CLI::Validator integer_at_least(long minimum);
/// A decimal integer from 0 to 2^64 - 1 (e.g. --seed): digits only, so -1 or 2^64 are refused, not
/// wrapped or clamped to 2^64 - 1.
CLI::Validator unsigned_64_integer();

}  // namespace liftdyn::cli
