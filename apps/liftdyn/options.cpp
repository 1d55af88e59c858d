#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "liftdyn/io/lifts_check.hpp"

namespace liftdyn::cli {

LiftTable LiftsFileOptions::load() const {
  LiftTable table = !lifts_file          ? bundled_lift_table()
                    : *lifts_file == "-" ? parse_lift_table(std::cin, "standard input")
                                         : read_lift_table(*lifts_file);
  return with_damping_ratio(std::move(table), damping_ratio);
}

Document LiftsFileOptions::document(const LiftTable& table) const {
  Document d;
  d.model = model;
  d.add("lifts_file", "", table.file);
  if (damping_ratio) d.add("damping_ratio", "-", *damping_ratio);
  return d;
}

ChosenLift LiftOptions::load_lift() const {
  const LiftTable table = load();
  return {table.find(lift), document(table)};
}

void add_lifts_file_options(CLI::App* command, LiftsFileOptions& options) {
  command->add_option("--lifts", options.lifts_file,
                      "lifts file, - for standard input (default: the bundled data/ship_lifts.csv)");
  command->add_option("--model", options.model, "model variant: eq12 (Eqs. 12, default) or appendix-a")
      ->check(CLI::IsMember(enum_name_list<ModelVariant>()));
  command
      ->add_option(
          "--damping-ratio", options.damping_ratio,
          "replace the gammas by modal damping of this ratio [-], >= 0 (the rule of the bundled data, "
          "which uses 0.02)")
      ->check(non_negative_finite());
}

void add_lift_options(CLI::App* command, LiftOptions& options) {
  command->add_option("--lift", options.lift, "lift name (case-insensitive)")->required();
  add_lifts_file_options(command, options);
}

void add_distance_option(CLI::App* command, double& a) {
  command->add_option("--a", a, "distance of the lifting points a [m], > 0")
      ->required()
      ->check(positive_finite());
}

void add_format_option(CLI::App* command, std::string& format, const std::vector<std::string>& allowed) {
  format = allowed.front();
  std::string list;
  for (const std::string& f : allowed) list += (list.empty() ? "" : ", ") + f;
  command->add_option("--format", format, "output format: " + list + " (default " + allowed.front() + ")")
      ->check(CLI::IsMember(allowed));
}

namespace {

/// A CLI11 validator accepting a finite number for which `accept` holds; `requirement` names it.
CLI::Validator finite_number_where(bool (*accept)(double), const std::string& requirement,
                                   const std::string& name) {
  return CLI::Validator(
      [accept, requirement](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v) || !accept(v))
          return "must be a finite number" + (requirement.empty() ? "" : " " + requirement) + ", got " + text;
        return "";
      },
      name);
}

}  // namespace

CLI::Validator finite_number() {
  return finite_number_where([](double) { return true; }, "", "FINITE");
}

CLI::Validator positive_finite() {
  return finite_number_where([](double v) { return v > 0.0; }, "> 0", "POSITIVE");
}

CLI::Validator non_negative_finite() {
  return finite_number_where([](double v) { return v >= 0.0; }, ">= 0", "NON-NEGATIVE");
}

CLI::Validator integer_at_least(long minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end == text.c_str() || *end != '\0') return "'" + text + "' is not an integer";
        if (errno == ERANGE || v < minimum || v > 2147483647LL)
          return "must be an integer from " + std::to_string(minimum) + " to 2147483647, got " + text;
        return "";
      },
      "INTEGER");
}

CLI::Validator unsigned_64_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
          return std::isdigit(c) != 0;
        });
        if (!digits || std::from_chars(text.data(), end, v).ec != std::errc())
          return "must be an integer from 0 to 18446744073709551615, got " + escape_for_message(text);
        return "";
      },
      "UINT64");
}

}  // namespace liftdyn::cli
