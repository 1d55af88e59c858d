#include "liftdyn/io/lift_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "io/csv_lines.hpp"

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
    double value = 0.0;
    if (const auto problem = detail::decimal_number_problem(fields_[column], value)) fail(column, *problem);
    return value;
  }

  const std::string& text(std::size_t column) const { return fields_[column]; }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& header_;
  const std::vector<std::string>& fields_;
};

/// The problem with a lift name, or empty when it is valid.
std::string name_problem(const std::string& name) {
  if (name.empty()) return "empty lift name";
  if (name.size() > kMaxLiftNameLength)
    return fmt::format("lift name '{}...' is longer than {} characters",
                       escape_for_message(name.substr(0, 16)), kMaxLiftNameLength);
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '+' && c != '-') {
      return fmt::format("lift name '{}' contains '{}' (allowed: letters, digits, _ . + -)",
                         escape_for_message(name), escape_for_message(std::string(1, c)));
    }
  }
  return "";
}

/// What each column of the header feeds.
struct ColumnPlan {
  enum class Kind { kName, kRequired, kOptional, kPublished, kSource, kIgnored } kind = Kind::kIgnored;
  std::string key;  ///< Parameter name, or the `pub_` key without its prefix.
};

std::vector<ColumnPlan> plan_columns(const std::vector<std::string>& header, const std::string& where) {
  std::unordered_map<std::string, std::size_t> column_of;
  std::vector<ColumnPlan> plan(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    if (h.empty()) throw LiftDataError(fmt::format("{}: header field {} is empty", where, i + 1));
    if (!column_of.emplace(h, i).second) {
      throw LiftDataError(
          fmt::format("{}: column '{}' appears twice in the header", where, escape_for_message(h)));
    }
    const auto& required = required_lift_columns();
    if (h == "name") {
      plan[i] = {ColumnPlan::Kind::kName, h};
    } else if (std::find(required.begin(), required.end(), h) != required.end()) {
      plan[i] = {ColumnPlan::Kind::kRequired, h};
    } else if (std::find(kOptionalColumns.begin(), kOptionalColumns.end(), h) != kOptionalColumns.end()) {
      plan[i] = {ColumnPlan::Kind::kOptional, h};
    } else if (h.rfind("pub_", 0) == 0) {
      plan[i] = {ColumnPlan::Kind::kPublished, h.substr(4)};
    } else if (h == "source") {
      plan[i] = {ColumnPlan::Kind::kSource, h};
    }
  }
  for (const auto& required : required_lift_columns()) {
    if (!column_of.count(required)) {
      throw LiftDataError(fmt::format("{}: missing required column '{}'", where, required));
    }
  }
  return plan;
}

}  // namespace

std::string escape_for_message(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f && c != '\\') {
      out += c;
    } else {
      out += fmt::format("\\x{:02X}", u);
    }
  }
  return out;
}

const std::vector<std::string>& required_lift_columns() {
  static const std::vector<std::string> columns = {"name", "a0", "L",      "h",      "m1",    "m2", "J1",
                                                   "J2",   "J3", "Js",     "Cs",     "K",     "C",  "R",
                                                   "t1",   "t2", "gamma1", "gamma2", "gamma3"};
  return columns;
}

std::optional<double> LiftRecord::published_value(const std::string& key) const {
  const auto it = published.find(key);
  if (it == published.end()) return std::nullopt;
  return it->second;
}

double LiftRecord::required_published_value(const std::string& key) const {
  if (const std::optional<double> value = published_value(key)) return *value;
  throw std::invalid_argument("lift " + parameters.name + ": no pub_" + key + " column");
}

const LiftRecord& LiftTable::find(const std::string& name) const {
  const std::string key = lower(name);
  for (const auto& record : lifts) {
    if (lower(record.parameters.name) == key) return record;
  }
  std::string names;
  for (const auto& record : lifts) names += (names.empty() ? "" : ", ") + record.parameters.name;
  throw std::invalid_argument(
      fmt::format("unknown lift '{}' in {} (it has: {})", escape_for_message(name), file, names));
}

LiftTable parse_lift_table(std::istream& in, const std::string& file_label, const LiftReadLimits& limits) {
  LiftTable table;
  table.file = file_label;
  detail::LineReader reader(in, file_label, limits);
  std::vector<std::string> header, fields;
  std::vector<ColumnPlan> plan;
  std::unordered_map<std::string, int> line_of_name;  // lower-cased name -> line
  std::string line;
  int line_number = 0;
  while (reader.next(line)) {
    ++line_number;
    if (detail::is_blank_or_comment(line)) continue;
    detail::split_csv(line, file_label, line_number, fields);
    if (header.empty()) {
      header = fields;
      plan = plan_columns(header, fmt::format("{}:{}", file_label, line_number));
      continue;
    }
    if (fields.size() != header.size()) {
      throw LiftDataError(fmt::format("{}:{}: {} fields, the header has {}", file_label, line_number,
                                      fields.size(), header.size()));
    }
    const RowParser row(file_label, line_number, header, fields);
    LiftRecord record;
    record.line = line_number;
    LiftParameters& p = record.parameters;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      switch (plan[i].kind) {
        case ColumnPlan::Kind::kName: {
          p.name = fields[i];
          if (const std::string problem = name_problem(p.name); !problem.empty()) row.fail(i, problem);
          const auto [it, inserted] = line_of_name.emplace(lower(p.name), line_number);
          if (!inserted) {
            row.fail(i, fmt::format("duplicate lift name '{}' (first on line {})", p.name, it->second));
          }
          break;
        }
        case ColumnPlan::Kind::kRequired:
          set_parameter_value(p, plan[i].key, row.number(i));
          break;
        case ColumnPlan::Kind::kOptional:
          if (!fields[i].empty()) set_parameter_value(p, plan[i].key, row.number(i));
          break;
        case ColumnPlan::Kind::kPublished:
          if (!fields[i].empty()) record.published[plan[i].key] = row.number(i);
          break;
        case ColumnPlan::Kind::kSource:
          record.source = fields[i];
          break;
        case ColumnPlan::Kind::kIgnored:
          break;
      }
    }
    if (const auto problem = p.first_problem()) {
      const auto column = std::find(header.begin(), header.end(), problem->field) - header.begin();
      row.fail(static_cast<std::size_t>(column), problem->describe());
    }
    table.lifts.push_back(std::move(record));
  }
  if (header.empty()) throw LiftDataError(fmt::format("{}: no header row", file_label));
  if (table.lifts.empty()) throw LiftDataError(fmt::format("{}: no lift rows", file_label));
  return table;
}

LiftTable read_lift_table(const std::string& path) {
  std::ifstream in = detail::open_input_file(path, "the lifts file name is empty", "lifts file",
                                             detail::throw_lift_data_error);
  return parse_lift_table(in, escape_for_message(path));
}

LiftTable bundled_lift_table() {
  std::istringstream in(detail::kBundledLiftsCsv);
  return parse_lift_table(in, kBundledLiftsLabel);
}

}  // namespace liftdyn
