#include "io/csv_lines.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace liftdyn::detail {

std::string_view trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

LineReader::LineReader(std::istream& in, const std::string& label, const LiftReadLimits& limits)
    : in_(in), label_(label), limits_(limits), block_(1 << 16) {}

bool LineReader::next(std::string& line) {
  line.clear();
  bool any = false;
  for (;;) {
    if (pos_ == end_ && !refill()) return any;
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
      ++line_number_;
      return true;
    }
  }
}

bool LineReader::refill() {
  if (!in_) return false;
  in_.read(block_.data(), static_cast<std::streamsize>(block_.size()));
  if (in_.bad()) throw LiftDataError(fmt::format("{}: read error", label_));
  pos_ = 0;
  end_ = static_cast<std::size_t>(in_.gcount());
  total_ += end_;
  if (total_ > limits_.file_bytes) {
    throw LiftDataError(
        fmt::format("{}: the file is larger than the limit of {} bytes", label_, limits_.file_bytes));
  }
  return end_ > 0;
}

void LineReader::append(std::string& line, const char* begin, const char* end) const {
  if (line.size() + static_cast<std::size_t>(end - begin) > limits_.line_bytes) {
    throw LiftDataError(fmt::format("{}:{}: the line is longer than the limit of {} bytes", label_,
                                    line_number_ + 1, limits_.line_bytes));
  }
  line.append(begin, end);
}

void split_csv(std::string_view line, const std::string& label, int line_number,
               std::vector<std::string>& fields) {
  auto fail = [&](const char* problem) {
    throw LiftDataError(fmt::format("{}:{}: {}", label, line_number, problem));
  };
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

}  // namespace liftdyn::detail
