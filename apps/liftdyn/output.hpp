#pragma once
/// \file output.hpp
/// Formatting of results: aligned tables for people, CSV and JSON for tools.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace liftdyn::cli {

/// A table of already formatted cells.
struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// Header row then one row per line, comma separated, no comment lines (contract).
std::string render_csv(const TextTable& table);
/// Columns padded to their widest cell, numbers right-aligned.
std::string render_table(const TextTable& table);

/// Shortest round-trip-ish text of a number ("%.10g"); empty for an absent value.
std::string format_number(double value);
std::string format_number(const std::optional<double>& value);
/// A number or null for JSON.
nlohmann::json json_number(const std::optional<double>& value);

/// Writes the whole text to stdout at once.
void emit(const std::string& text);

}  // namespace liftdyn::cli
