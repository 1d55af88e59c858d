#include "liftdyn/io/length_profile_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "io/csv_lines.hpp"
#include "liftdyn/io/lift_data.hpp"

namespace liftdyn {

crane::LengthProfile parse_length_profile(std::istream& in, const std::string& source) {
  std::vector<double> t, L;
  detail::read_two_column_csv(in, source, {kMaxProfileLineBytes, kMaxProfileFileBytes}, "t", "L",
                              kMaxProfileRows, [&](double time, double length) -> std::optional<std::string> {
                                if (!(length > 0.0)) return fmt::format("L must be > 0, got {}", length);
                                if (!t.empty() && !(time > t.back()))
                                  return fmt::format("t must increase, got {} after {}", time, t.back());
                                t.push_back(time);
                                L.push_back(length);
                                return std::nullopt;
                              });
  if (t.size() < 2)
    throw std::invalid_argument(fmt::format("{}: need at least 2 rows (t, L), got {}", source, t.size()));
  return crane::LengthProfile::table(std::move(t), std::move(L));
}

crane::LengthProfile read_length_profile(const std::string& path) {
  std::ifstream in = detail::open_input_file(path, "the length profile file name is empty",
                                             "the length profile", detail::throw_invalid_argument);
  return parse_length_profile(in, escape_for_message(path));
}

}  // namespace liftdyn
