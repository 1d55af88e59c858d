#include "liftdyn/io/load_record_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/csv_lines.hpp"
#include "liftdyn/io/lift_data.hpp"

namespace liftdyn {
namespace {

void throw_record_error(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

LoadRecord parse_load_record(std::istream& in, const std::string& source) {
  LoadRecord record;
  std::vector<int> lines;  // the line of each sample, for record_problem()'s index
  detail::LineReader reader(in, source, {kMaxRecordLineBytes, kMaxRecordFileBytes}, throw_record_error);
  std::string line;
  std::vector<std::string> fields;
  int number = 0;
  bool header = false;
  const auto fail = [&](int at, const std::string& what) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source, at, what));
  };
  while (reader.next(line)) {
    ++number;
    if (detail::is_blank_or_comment(line)) continue;
    detail::split_csv(line, source, number, fields, throw_record_error);
    if (fields.size() != 2) {
      fail(number, fmt::format("expected two comma-separated fields t,value, got {} in '{}'", fields.size(),
                               escape_for_message(std::string(detail::trim(line)))));
    }
    if (!header) {
      if (fields[0] != "t" || fields[1] != "value")
        fail(number, fmt::format("expected the header 't,value', got '{}'",
                                 escape_for_message(std::string(detail::trim(line)))));
      header = true;
      continue;
    }
    const auto number_of = [&](const std::string& field, const char* name) {
      double v = 0.0;
      if (const auto problem = detail::decimal_number_problem(field, v))
        fail(number, fmt::format("{}: {}", name, *problem));
      return v;
    };
    if (record.t.size() == kMaxRecordRows) fail(number, fmt::format("more than {} rows", kMaxRecordRows));
    record.t.push_back(number_of(fields[0], "t"));
    record.value.push_back(number_of(fields[1], "value"));
    lines.push_back(number);
  }
  if (!header) throw std::invalid_argument(fmt::format("{}: no header row 't,value'", source));
  if (const auto problem = record_problem(record)) {
    if (problem->index >= lines.size())
      throw std::invalid_argument(fmt::format("{}: {}", source, problem->message));
    fail(lines[problem->index], problem->message);
  }
  return record;
}

LoadRecord read_load_record(const std::string& path) {
  if (path.empty()) throw std::invalid_argument("the record file name is empty");
  const std::string shown = escape_for_message(path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument(fmt::format("{}: cannot open the record (it is a directory)", shown));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: cannot open the record ({})", shown, std::strerror(errno)));
  return parse_load_record(in, shown);
}

}  // namespace liftdyn
