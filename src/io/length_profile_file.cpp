#include "liftdyn/io/length_profile_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace liftdyn {
namespace {

constexpr std::size_t kMaxLineLength = 4096;
constexpr std::size_t kMaxRows = 1'000'000;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// Printable rendering of a field for messages (control bytes as \xNN).
std::string printable(const std::string& s) {
  std::string out;
  for (const unsigned char c : s.substr(0, 40))
    out += (c >= 0x20 && c < 0x7f) ? std::string(1, c) : fmt::format("\\x{:02x}", c);
  return s.size() > 40 ? out + "..." : out;
}

}  // namespace

crane::LengthProfile parse_length_profile(std::istream& in, const std::string& source) {
  std::vector<double> t, L;
  std::string line;
  long number = 0;
  bool header = false;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{} line {}: {}", source, number, what));
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > kMaxLineLength) fail(fmt::format("line longer than {} characters", kMaxLineLength));
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
      fail(fmt::format("expected two comma-separated fields t,L, got '{}'", printable(text)));
    const std::string a = trim(text.substr(0, comma));
    const std::string b = trim(text.substr(comma + 1));
    if (!header) {
      if (a != "t" || b != "L") fail(fmt::format("expected the header 't,L', got '{}'", printable(text)));
      header = true;
      continue;
    }
    const auto number_of = [&](const std::string& field, const char* name, bool positive) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE || !std::isfinite(v) ||
          (positive && !(v > 0.0)))
        fail(fmt::format("{} must be a finite number{}, got '{}'", name, positive ? " > 0" : "",
                         printable(field)));
      return v;
    };
    const double time = number_of(a, "t", false);
    const double length = number_of(b, "L", true);
    if (!t.empty() && !(time > t.back()))
      fail(fmt::format("t must increase, got {} after {}", time, t.back()));
    if (t.size() == kMaxRows) fail(fmt::format("more than {} rows", kMaxRows));
    t.push_back(time);
    L.push_back(length);
  }
  if (in.bad()) throw std::invalid_argument(fmt::format("{}: read error", source));
  if (!header) throw std::invalid_argument(fmt::format("{}: no header row 't,L'", source));
  if (t.size() < 2)
    throw std::invalid_argument(fmt::format("{}: need at least 2 rows (t, L), got {}", source, t.size()));
  return crane::LengthProfile::table(std::move(t), std::move(L));
}

crane::LengthProfile read_length_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (path.empty() || !in)
    throw std::invalid_argument(fmt::format("cannot read the length profile '{}'", printable(path)));
  return parse_length_profile(in, path);
}

}  // namespace liftdyn
