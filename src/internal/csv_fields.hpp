#pragma once
// Internal: the CSV field rules shared by the file readers (the lifts file, the uncertainty spec):
// fields trimmed of blanks, optionally double-quoted ("" inside quotes is a quote), numbers finite.

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace liftdyn::detail {

inline std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

/// True for a line without content or a `#` comment line.
inline bool is_blank_or_comment(const std::string& line) {
  const std::string content = trim(line);
  return content.empty() || content[0] == '#';
}

/// Splits one CSV line; throws Error(where + ": unterminated quoted field").
template <class Error>
std::vector<std::string> split_csv(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw Error(where + ": unterminated quoted field");
  fields.push_back(trim(field));
  return fields;
}

/// Parses a finite number into `value`; returns what is wrong with `text` otherwise.
inline std::optional<std::string> parse_number(const std::string& text, double& value) {
  if (text.empty()) return std::string("empty cell, a number is required");
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return fmt::format("cannot parse '{}' as a number", text);
  if (!std::isfinite(value) || errno == ERANGE) return fmt::format("'{}' is not a finite number", text);
  return std::nullopt;
}

}  // namespace liftdyn::detail
