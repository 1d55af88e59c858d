#include "liftdyn/io/uncertainty_spec.hpp"

#include <fmt/format.h>

#include <fstream>
#include <limits>
#include <optional>

#include "io/csv_lines.hpp"
#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"

namespace liftdyn {
namespace {

const std::vector<std::string> kColumns = {"parameter", "distribution", "p1", "p2", "p3", "lower", "upper"};
enum Column : std::size_t { kParameter, kDistribution, kP1, kP2, kP3, kLower, kUpper };

void throw_spec_error(const std::string& message) { throw UncertaintySpecError(message); }

class SpecRow {
 public:
  SpecRow(const std::string& file, int line, const std::vector<std::string>& fields)
      : file_(file), line_(line), fields_(fields) {}

  [[noreturn]] void fail(std::size_t column, const std::string& problem) const {
    throw UncertaintySpecError(fmt::format("{}:{}: column '{}' (field {}): {}", file_, line_,
                                           kColumns[column], column + 1, problem));
  }
  const std::string& text(std::size_t column) const { return fields_[column]; }
  double number(std::size_t column) const {
    double value = 0.0;
    if (const auto problem = detail::decimal_number_problem(fields_[column], value)) fail(column, *problem);
    return value;
  }
  std::optional<double> optional_number(std::size_t column) const {
    if (fields_[column].empty()) return std::nullopt;
    return number(column);
  }
  void require_empty(std::size_t column, const std::string& distribution) const {
    if (!fields_[column].empty()) fail(column, fmt::format("must be empty for {}", distribution));
  }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& fields_;
};

numerics::Distribution distribution_of(const SpecRow& row) {
  const std::string& kind = row.text(kDistribution);
  // The factories name the parameter (e.g. "normal: sd must be ..."); the row names the column.
  auto build = [&](std::size_t column, auto&& make) {
    try {
      return make();
    } catch (const std::invalid_argument& e) {
      row.fail(column, e.what());
    }
  };
  using numerics::DistributionKind;
  const std::optional<DistributionKind> known = find_enum<DistributionKind>(kind);
  if (!known)
    row.fail(kDistribution, fmt::format("unknown distribution '{}' (expected {})", escape_for_message(kind),
                                        enum_choices<DistributionKind>()));
  if (*known == DistributionKind::kTriangular) {
    const double low = row.number(kP1), mode = row.number(kP2), high = row.number(kP3);
    return build(kP2, [&] { return numerics::Distribution::triangular(low, mode, high); });
  }
  row.require_empty(kP3, kind);
  const double p1 = row.number(kP1), p2 = row.number(kP2);
  if (*known == DistributionKind::kNormal)
    return build(kP2, [&] { return numerics::Distribution::normal(p1, p2); });
  if (*known == DistributionKind::kLognormal)
    return build(p1 > 0.0 ? kP2 : kP1, [&] { return numerics::Distribution::lognormal(p1, p2); });
  return build(kP2, [&] { return numerics::Distribution::uniform(p1, p2); });
}

/// Refuses a distribution with no probability where its input is valid (> 0, or >= 0 for t1, t2,
/// gamma1..3: the truncation make_uncertainty_problem() applies), naming the row.
void check_valid_range(const SpecRow& row, const UncertainInput& input) {
  const bool may_be_zero = model_input_may_be_zero(input.input);
  try {
    (void)input.distribution.truncated(may_be_zero ? 0.0 : std::numeric_limits<double>::min(),
                                       std::numeric_limits<double>::infinity());
  } catch (const std::invalid_argument&) {
    row.fail(kDistribution,
             fmt::format("{} has no probability where {} is valid ({} 0)", input.distribution.describe(),
                         model_input_name(input.input), may_be_zero ? ">=" : ">"));
  }
}

}  // namespace

std::vector<UncertainInput> parse_uncertainty_spec(std::istream& in, const std::string& file_label) {
  std::vector<UncertainInput> inputs;
  std::vector<int> lines;
  bool have_header = false;
  detail::LineReader reader(in, file_label, {kMaxSpecLineBytes, kMaxSpecFileBytes}, throw_spec_error);
  std::string line;
  std::vector<std::string> fields;
  int line_number = 0;
  while (reader.next(line)) {
    ++line_number;
    if (detail::is_blank_or_comment(line)) continue;
    const std::string where = fmt::format("{}:{}", file_label, line_number);
    detail::split_csv(line, file_label, line_number, fields, throw_spec_error);
    if (!have_header) {
      if (fields != kColumns) {
        throw UncertaintySpecError(
            fmt::format("{}: the header must be '{}'", where, fmt::join(kColumns, ",")));
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kColumns.size()) {
      throw UncertaintySpecError(
          fmt::format("{}: {} fields, the header has {}", where, fields.size(), kColumns.size()));
    }
    const SpecRow row(file_label, line_number, fields);
    UncertainInput input{model_input_index(row.text(kParameter).c_str()),
                         numerics::Distribution::uniform(0, 1)};
    if (input.input < 0) {
      row.fail(kParameter, fmt::format("'{}' is not a numeric column of the lifts file",
                                       escape_for_message(row.text(kParameter))));
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (inputs[i].input == input.input) {
        row.fail(kParameter, fmt::format("'{}' is already given on line {}", row.text(kParameter), lines[i]));
      }
    }
    input.distribution = distribution_of(row);
    const auto lower = row.optional_number(kLower), upper = row.optional_number(kUpper);
    if (lower || upper) {
      const double lo = lower.value_or(-std::numeric_limits<double>::infinity());
      const double hi = upper.value_or(std::numeric_limits<double>::infinity());
      if (!(lo < hi))
        row.fail(kUpper, fmt::format("upper must be > lower, got lower = {}, upper = {}", lo, hi));
      try {
        input.distribution = input.distribution.truncated(lo, hi);
      } catch (const std::invalid_argument& e) {
        row.fail(lower ? kLower : kUpper, e.what());
      }
    }
    check_valid_range(row, input);
    inputs.push_back(input);
    lines.push_back(line_number);
  }
  if (!have_header) throw UncertaintySpecError(fmt::format("{}: no header row", file_label));
  if (inputs.empty()) throw UncertaintySpecError(fmt::format("{}: no parameter rows", file_label));
  return inputs;
}

std::vector<UncertainInput> read_uncertainty_spec(const std::string& path) {
  std::ifstream in =
      detail::open_input_file(path, "the spec file name is empty", "spec file", throw_spec_error);
  return parse_uncertainty_spec(in, escape_for_message(path));
}

}  // namespace liftdyn
