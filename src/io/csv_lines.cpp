#include "io/csv_lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace liftdyn::detail {

namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

/// [+-]digits[.digits][(e|E)[+-]digits], at least one mantissa digit.
bool is_decimal_number(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

void throw_lift_data_error(const std::string& message) { throw LiftDataError(message); }

std::string_view trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

bool is_blank_or_comment(std::string_view line) {
  const std::string_view content = trim(line);
  return content.empty() || content[0] == '#';
}

LineReader::LineReader(std::istream& in, const std::string& label, const LiftReadLimits& limits,
                       ReadFailure fail)
    : in_(in), label_(label), limits_(limits), fail_(fail), block_(1 << 16) {}

bool LineReader::next(std::string& line) {
  line.clear();
  bool any = false;
  for (;;) {
    if (pos_ == end_ && !refill()) {
      if (!any) return false;
      break;
    }
    if (skip_lf_) {
      skip_lf_ = false;
      if (block_[pos_] == '\n' && ++pos_ == end_) continue;
    }
    const char* begin = block_.data() + pos_;
    const char* stop = block_.data() + end_;
    const char* eol = std::find_if(begin, stop, [](char c) { return c == '\n' || c == '\r'; });
    append(line, begin, eol);
    any = true;
    pos_ = static_cast<std::size_t>(eol - block_.data());
    if (eol != stop) {
      skip_lf_ = *eol == '\r';
      ++pos_;
      break;
    }
  }
  if (++line_number_ == 1 &&
      std::string_view(line).substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark)
    line.erase(0, kUtf8ByteOrderMark.size());
  return true;
}

bool LineReader::refill() {
  if (!in_) return false;
  in_.read(block_.data(), static_cast<std::streamsize>(block_.size()));
  if (in_.bad()) fail_(fmt::format("{}: read error", label_));
  pos_ = 0;
  end_ = static_cast<std::size_t>(in_.gcount());
  total_ += end_;
  if (total_ > limits_.file_bytes) {
    fail_(fmt::format("{}: the file is larger than the limit of {} bytes", label_, limits_.file_bytes));
  }
  return end_ > 0;
}

void LineReader::append(std::string& line, const char* begin, const char* end) const {
  if (line.size() + static_cast<std::size_t>(end - begin) > limits_.line_bytes) {
    fail_(fmt::format("{}:{}: the line is longer than the limit of {} bytes", label_, line_number_ + 1,
                      limits_.line_bytes));
  }
  line.append(begin, end);
}

void split_csv(std::string_view line, const std::string& label, int line_number,
               std::vector<std::string>& fields, ReadFailure fail_with) {
  auto fail = [&](const char* problem) { fail_with(fmt::format("{}:{}: {}", label, line_number, problem)); };
  std::size_t count = 0;
  auto next_field = [&]() -> std::string& {
    if (count == fields.size()) fields.emplace_back();
    std::string& f = fields[count++];
    f.clear();
    return f;
  };
  std::size_t i = 0;
  for (;;) {
    std::string& field = next_field();
    const std::size_t start = i;
    while (i < line.size() && line[i] != ',' && line[i] != '"') ++i;
    if (i < line.size() && line[i] == '"' && trim(line.substr(start, i - start)).empty()) {
      for (++i;; ++i) {
        if (i >= line.size()) fail("unterminated quoted field");
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else if (line[i] == '"') {
          break;
        } else {
          field += line[i];
        }
      }
      ++i;
      while (i < line.size() && line[i] != ',') {
        if (line[i] != ' ' && line[i] != '\t') fail("text after the closing quote of a quoted field");
        ++i;
      }
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') fail("a quote inside an unquoted field");
        ++i;
      }
      field.assign(trim(line.substr(start, i - start)));
    }
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  fields.resize(count);
}

std::optional<std::string> decimal_number_problem(const std::string& text, double& value) {
  if (text.empty()) return std::string("empty cell, a number is required");
  const std::string shown = escape_for_message(text);
  if (!is_decimal_number(text)) {
    const std::string l = lower(text);
    const std::string_view unsigned_part = std::string_view(l).substr(l[0] == '-' || l[0] == '+');
    if (unsigned_part.rfind("0x", 0) == 0)
      return fmt::format("'{}' is a hexadecimal number; write it in decimal", shown);
    if (unsigned_part == "inf" || unsigned_part == "infinity" || unsigned_part == "nan")
      return fmt::format("'{}' is not a finite number", shown);
    return fmt::format("cannot parse '{}' as a number", shown);
  }
  const char* begin = text.data() + (text[0] == '+');
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    // Over the largest double, or nonzero but under the smallest subnormal (it would read as 0).
    if (std::isinf(std::strtod(text.c_str(), nullptr)))
      return fmt::format("'{}' is not a finite number (the largest double is 1.797e308)", shown);
    return fmt::format("'{}' is below the smallest positive double (4.9e-324) and would read as 0", shown);
  }
  if (ec != std::errc() || end != text.data() + text.size())
    return fmt::format("cannot parse '{}' as a number", shown);
  return std::nullopt;
}

void throw_invalid_argument(const std::string& message) { throw std::invalid_argument(message); }

std::ifstream open_input_file(const std::string& path, const char* empty_message, const char* what,
                              ReadFailure fail) {
  if (path.empty()) fail(empty_message);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    fail(fmt::format("{}: cannot open {} (it is a directory)", escape_for_message(path), what));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(fmt::format("{}: cannot open {} ({})", escape_for_message(path), what, std::strerror(errno)));
  return in;
}

std::vector<int> read_two_column_csv(std::istream& in, const std::string& source,
                                     const LiftReadLimits& limits, const char* first, const char* second,
                                     std::size_t max_rows,
                                     const std::function<std::optional<std::string>(double, double)>& row) {
  std::vector<int> lines;
  LineReader reader(in, source, limits, throw_invalid_argument);
  std::string line;
  std::vector<std::string> fields;
  int number = 0;
  bool header = false;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source, number, what));
  };
  const auto number_of = [&](const std::string& field, const char* name) {
    double v = 0.0;
    if (const auto problem = decimal_number_problem(field, v)) fail(fmt::format("{}: {}", name, *problem));
    return v;
  };
  while (reader.next(line)) {
    ++number;
    if (is_blank_or_comment(line)) continue;
    split_csv(line, source, number, fields, throw_invalid_argument);
    if (fields.size() != 2) {
      fail(fmt::format("expected two comma-separated fields {},{}, got {} in '{}'", first, second,
                       fields.size(), escape_for_message(std::string(trim(line)))));
    }
    if (!header) {
      if (fields[0] != first || fields[1] != second)
        fail(fmt::format("expected the header '{},{}', got '{}'", first, second,
                         escape_for_message(std::string(trim(line)))));
      header = true;
      continue;
    }
    if (lines.size() == max_rows) fail(fmt::format("more than {} rows", max_rows));
    const double a = number_of(fields[0], first);
    const double b = number_of(fields[1], second);
    if (const auto problem = row(a, b)) fail(*problem);
    lines.push_back(number);
  }
  if (!header) throw std::invalid_argument(fmt::format("{}: no header row '{},{}'", source, first, second));
  return lines;
}

}  // namespace liftdyn::detail
