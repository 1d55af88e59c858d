#include "liftdyn/report/text_template.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace liftdyn::report {
namespace {

bool is_name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.';
}

int line_of(const std::string& text, std::size_t position) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(position), '\n'));
}

}  // namespace

std::string fill_template(const std::string& text, const TemplateValues& values, const std::string& label) {
  std::string out;
  out.reserve(text.size() * 2);
  std::set<std::string> used;
  std::size_t position = 0;
  while (true) {
    const std::size_t open = text.find("{{", position);
    out.append(text, position, open == std::string::npos ? std::string::npos : open - position);
    if (open == std::string::npos) break;
    const std::size_t close = text.find("}}", open + 2);
    const std::string name =
        close == std::string::npos ? std::string() : text.substr(open + 2, close - open - 2);
    if (name.empty() || !std::all_of(name.begin(), name.end(), is_name_character)) {
      throw std::invalid_argument(
          fmt::format("{}:{}: malformed placeholder (expected {{{{name}}}})", label, line_of(text, open)));
    }
    const auto value = values.find(name);
    if (value == values.end()) {
      throw std::invalid_argument(
          fmt::format("{}:{}: placeholder '{}' has no value", label, line_of(text, open), name));
    }
    out += value->second;
    used.insert(name);
    position = close + 2;
  }
  for (const auto& [name, value] : values) {
    if (used.count(name) == 0)
      throw std::invalid_argument(fmt::format("{}: value '{}' is not used by the template", label, name));
  }
  return out;
}

}  // namespace liftdyn::report
