#include "liftdyn/io/lift_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace liftdyn {
namespace detail {
extern const char* const kBundledLiftsCsv;
}  // namespace detail

namespace {

const std::vector<std::string> kOptionalColumns = {"H", "B", "d", "N", "E"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

/// Splits one CSV line; fields may be double-quoted ("" inside quotes is a quote).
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
  if (quoted) throw LiftDataError(where + ": unterminated quoted field");
  fields.push_back(trim(field));
  return fields;
}

class RowParser {
 public:
  RowParser(const std::string& file, int line, const std::vector<std::string>& header,
            const std::vector<std::string>& fields)
      : file_(file), line_(line), header_(header), fields_(fields) {}

  [[noreturn]] void fail(std::size_t column, const std::string& problem) const {
    throw LiftDataError(
        fmt::format("{}:{}: column '{}' (field {}): {}", file_, line_, header_[column], column + 1, problem));
  }

  double number(std::size_t column) const {
    const std::string& text = fields_[column];
    if (text.empty()) fail(column, "empty cell, a number is required");
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) fail(column, fmt::format("cannot parse '{}' as a number", text));
    if (!std::isfinite(value) || errno == ERANGE)
      fail(column, fmt::format("'{}' is not a finite number", text));
    return value;
  }

  const std::string& text(std::size_t column) const { return fields_[column]; }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& header_;
  const std::vector<std::string>& fields_;
};

}  // namespace

const std::vector<std::string>& required_lift_columns() {
  static const std::vector<std::string> columns = {"name", "a0", "L",      "h",      "m1",    "m2", "J1",
                                                   "J2",   "J3", "Js",     "Cs",     "K",     "C",  "R",
                                                   "t1",   "t2", "gamma1", "gamma2", "gamma3"};
  return columns;
}

const LiftRecord& LiftTable::find(const std::string& name) const {
  const std::string key = lower(name);
  for (const auto& record : lifts) {
    if (lower(record.parameters.name) == key) return record;
  }
  std::string names;
  for (const auto& record : lifts) names += (names.empty() ? "" : ", ") + record.parameters.name;
  throw std::invalid_argument(fmt::format("unknown lift '{}' in {} (it has: {})", name, file, names));
}

LiftTable parse_lift_table(std::istream& in, const std::string& file_label) {
  LiftTable table;
  table.file = file_label;
  std::vector<std::string> header;
  std::map<std::string, std::size_t> column_of;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::string where = fmt::format("{}:{}", file_label, line_number);
    std::vector<std::string> fields = split_csv(line, where);
    if (header.empty()) {
      header = fields;
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i].empty()) throw LiftDataError(fmt::format("{}: header field {} is empty", where, i + 1));
        if (!column_of.emplace(header[i], i).second) {
          throw LiftDataError(fmt::format("{}: column '{}' appears twice in the header", where, header[i]));
        }
      }
      for (const auto& required : required_lift_columns()) {
        if (!column_of.count(required)) {
          throw LiftDataError(fmt::format("{}: missing required column '{}'", where, required));
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw LiftDataError(
          fmt::format("{}: {} fields, the header has {}", where, fields.size(), header.size()));
    }
    const RowParser row(file_label, line_number, header, fields);
    LiftRecord record;
    record.line = line_number;
    LiftParameters& p = record.parameters;
    const std::size_t name_column = column_of.at("name");
    p.name = row.text(name_column);
    if (p.name.empty()) row.fail(name_column, "empty lift name");
    if (p.name.find_first_of(" \t") != std::string::npos) {
      row.fail(name_column, fmt::format("lift name '{}' contains a space", p.name));
    }
    for (const auto& other : table.lifts) {
      if (lower(other.parameters.name) == lower(p.name)) {
        row.fail(name_column, fmt::format("duplicate lift name '{}' (first on line {})", p.name, other.line));
      }
    }
    for (const auto& column : required_lift_columns()) {
      if (column != "name") set_parameter_value(p, column, row.number(column_of.at(column)));
    }
    for (const auto& column : kOptionalColumns) {
      const auto it = column_of.find(column);
      if (it != column_of.end() && !row.text(it->second).empty()) {
        set_parameter_value(p, column, row.number(it->second));
      }
    }
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i].rfind("pub_", 0) == 0 && !fields[i].empty()) {
        record.published[header[i].substr(4)] = row.number(i);
      }
    }
    if (const auto it = column_of.find("source"); it != column_of.end()) record.source = row.text(it->second);
    if (const auto problem = p.first_problem()) row.fail(column_of.at(problem->field), problem->describe());
    table.lifts.push_back(std::move(record));
  }
  if (header.empty()) throw LiftDataError(fmt::format("{}: no header row", file_label));
  if (table.lifts.empty()) throw LiftDataError(fmt::format("{}: no lift rows", file_label));
  return table;
}

LiftTable read_lift_table(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw LiftDataError(fmt::format("{}: cannot open lifts file (it is a directory)", path));
  }
  std::ifstream in(path);
  if (!in) throw LiftDataError(fmt::format("{}: cannot open lifts file ({})", path, std::strerror(errno)));
  LiftTable table = parse_lift_table(in, path);
  if (in.bad()) throw LiftDataError(fmt::format("{}: read error", path));
  return table;
}

LiftTable bundled_lift_table() {
  std::istringstream in(detail::kBundledLiftsCsv);
  return parse_lift_table(in, kBundledLiftsLabel);
}

}  // namespace liftdyn
