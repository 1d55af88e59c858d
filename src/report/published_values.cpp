#include "liftdyn/report/published_values.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace liftdyn::detail {
extern const char* const kPublishedValuesCsv;
}  // namespace liftdyn::detail

namespace liftdyn::report {
namespace {

constexpr const char* kHeader = "key,printed,source";

double parse_printed(const std::string& printed, const std::string& where) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(printed, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != printed.size() || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("{}: '{}' is not a number", where, printed));
  return value;
}

}  // namespace

PublishedValues PublishedValues::parse(std::istream& in, const std::string& label) {
  PublishedValues table;
  std::set<std::string> keys;
  std::string line;
  bool header_seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::string where = fmt::format("{}:{}", label, number);
    if (!header_seen) {
      if (line != kHeader)
        throw std::invalid_argument(
            fmt::format("{}: expected the header '{}', got '{}'", where, kHeader, line));
      header_seen = true;
      continue;
    }
    const std::size_t first = line.find(',');
    const std::size_t second = first == std::string::npos ? first : line.find(',', first + 1);
    if (second == std::string::npos || first == 0 || second == first + 1 || second + 1 == line.size())
      throw std::invalid_argument(fmt::format("{}: expected key,printed,source, got '{}'", where, line));
    PublishedValue entry;
    entry.key = line.substr(0, first);
    entry.printed = line.substr(first + 1, second - first - 1);
    entry.source = line.substr(second + 1);
    entry.value = parse_printed(entry.printed, where);
    if (!keys.insert(entry.key).second)
      throw std::invalid_argument(fmt::format("{}: key '{}' appears twice", where, entry.key));
    table.entries_.push_back(std::move(entry));
  }
  if (!header_seen) throw std::invalid_argument(fmt::format("{}: no header '{}'", label, kHeader));
  return table;
}

const PublishedValue& PublishedValues::at(const std::string& key) const {
  for (const PublishedValue& entry : entries_) {
    if (entry.key == key) return entry;
  }
  throw std::invalid_argument(fmt::format("published values: no entry '{}'", key));
}

const PublishedValues& bundled_published_values() {
  static const PublishedValues values = [] {
    std::istringstream in(detail::kPublishedValuesCsv);
    return PublishedValues::parse(in, "data/published_values.csv (bundled)");
  }();
  return values;
}

}  // namespace liftdyn::report
