#include "report_format.hpp"

#include <fmt/format.h>

namespace liftdyn::report::detail {

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

std::string sci(double value, int decimals) {
  std::string text = fmt::format("{:.{}e}", value, decimals);
  const std::size_t e = text.find('e');
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

std::string signed_sci(double value, int decimals) { return fmt::format("{:+.{}e}", value, decimals); }

std::string signed_percent(double fraction, int decimals) {
  std::string text = fmt::format("{:+.{}f} %", 100.0 * fraction, decimals);
  if (text.find_first_not_of("+-0. %") == std::string::npos) text[0] = ' ', text.erase(0, 1);
  return text;
}

std::string percent(double engine, double reference, int decimals) {
  return signed_percent((engine - reference) / reference, decimals);
}

std::string fixed_or_dash(const std::optional<double>& value, int decimals) {
  return value ? fixed(*value, decimals) : "-";
}

}  // namespace liftdyn::report::detail
