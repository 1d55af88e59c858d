#include "liftdyn/io/length_profile_file.hpp"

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

void throw_profile_error(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

crane::LengthProfile parse_length_profile(std::istream& in, const std::string& source) {
  std::vector<double> t, L;
  detail::LineReader reader(in, source, {kMaxProfileLineBytes, kMaxProfileFileBytes}, throw_profile_error);
  std::string line;
  std::vector<std::string> fields;
  int number = 0;
  bool header = false;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source, number, what));
  };
  while (reader.next(line)) {
    ++number;
    if (detail::is_blank_or_comment(line)) continue;
    detail::split_csv(line, source, number, fields, throw_profile_error);
    if (fields.size() != 2) {
      fail(fmt::format("expected two comma-separated fields t,L, got {} in '{}'", fields.size(),
                       escape_for_message(std::string(detail::trim(line)))));
    }
    if (!header) {
      if (fields[0] != "t" || fields[1] != "L")
        fail(fmt::format("expected the header 't,L', got '{}'",
                         escape_for_message(std::string(detail::trim(line)))));
      header = true;
      continue;
    }
    const auto number_of = [&](const std::string& field, const char* name) {
      double v = 0.0;
      if (const auto problem = detail::decimal_number_problem(field, v))
        fail(fmt::format("{}: {}", name, *problem));
      return v;
    };
    const double time = number_of(fields[0], "t");
    const double length = number_of(fields[1], "L");
    if (!(length > 0.0)) fail(fmt::format("L must be > 0, got {}", length));
    if (!t.empty() && !(time > t.back()))
      fail(fmt::format("t must increase, got {} after {}", time, t.back()));
    if (t.size() == kMaxProfileRows) fail(fmt::format("more than {} rows", kMaxProfileRows));
    t.push_back(time);
    L.push_back(length);
  }
  if (!header) throw std::invalid_argument(fmt::format("{}: no header row 't,L'", source));
  if (t.size() < 2)
    throw std::invalid_argument(fmt::format("{}: need at least 2 rows (t, L), got {}", source, t.size()));
  return crane::LengthProfile::table(std::move(t), std::move(L));
}

crane::LengthProfile read_length_profile(const std::string& path) {
  if (path.empty()) throw std::invalid_argument("the length profile file name is empty");
  const std::string shown = escape_for_message(path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument(fmt::format("{}: cannot open the length profile (it is a directory)", shown));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(
        fmt::format("{}: cannot open the length profile ({})", shown, std::strerror(errno)));
  return parse_length_profile(in, shown);
}

}  // namespace liftdyn
