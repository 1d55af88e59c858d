#include "liftdyn/io/load_record_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "io/csv_lines.hpp"
#include "liftdyn/io/lift_data.hpp"

namespace liftdyn {

LoadRecord parse_load_record(std::istream& in, const std::string& source) {
  LoadRecord record;
  // The line of each sample, for record_problem()'s index.
  const std::vector<int> lines =
      detail::read_two_column_csv(in, source, {kMaxRecordLineBytes, kMaxRecordFileBytes}, "t", "value",
                                  kMaxRecordRows, [&](double t, double value) -> std::optional<std::string> {
                                    record.t.push_back(t);
                                    record.value.push_back(value);
                                    return std::nullopt;
                                  });
  if (const auto problem = record_problem(record)) {
    if (problem->index >= lines.size())
      throw std::invalid_argument(fmt::format("{}: {}", source, problem->message));
    throw std::invalid_argument(fmt::format("{}:{}: {}", source, lines[problem->index], problem->message));
  }
  return record;
}

LoadRecord read_load_record(const std::string& path) {
  std::ifstream in = detail::open_input_file(path, "the record file name is empty", "the record",
                                             detail::throw_invalid_argument);
  return parse_load_record(in, escape_for_message(path));
}

}  // namespace liftdyn
