// The values, tables and documents of output.hpp, and the checked write to stdout.
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "distributed.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "output.hpp"

namespace liftdyn::cli {

Format parse_format(const std::string& text) {
  if (text == "table") return Format::kTable;
  if (text == "csv") return Format::kCsv;
  if (text == "json") return Format::kJson;
  throw std::invalid_argument("--format must be table, csv or json, got '" + text + "'");
}

namespace {

/// -0 is written as 0, in single numbers and in lists alike.
Numbers without_negative_zero(Numbers v) {
  for (double& x : v) x += 0.0;
  return v;
}

}  // namespace

Value::Value(double v) {
  if (std::isfinite(v)) {
    kind_ = Kind::kNumber;
    number_ = v + 0.0;
  }
}
Value::Value(Numbers v)
    : kind_(Kind::kNumbers), numbers_(std::make_shared<Numbers>(without_negative_zero(std::move(v)))) {}
Value::Value(NumberRows v) : kind_(Kind::kNumberRows) {
  for (Numbers& row : v) row = without_negative_zero(std::move(row));
  number_rows_ = std::make_shared<NumberRows>(std::move(v));
}
Value::Value(Texts v) : kind_(Kind::kTexts), texts_(std::make_shared<Texts>(std::move(v))) {}
Value::Value(Group v) : kind_(Kind::kGroup), group_(std::make_shared<Group>(std::move(v))) {}
Value::Value(Table v) : kind_(Kind::kTable), table_(std::make_shared<Table>(std::move(v))) {}

Value number(double value) { return Value(value); }
Value number(const std::optional<double>& value) { return value ? number(*value) : Value(nullptr); }
Value tri_state(TriState value) {
  return value == TriState::kUnresolved ? Value(enum_name(value)) : Value(value == TriState::kTrue);
}

void Table::add_row(std::vector<Value> row) {
  if (row.size() != columns.size())
    throw std::logic_error(
        fmt::format("output: row of {} values for {} columns", row.size(), columns.size()));
  rows.push_back(std::move(row));
}

void Document::add(std::string name, std::string unit, Value value) {
  entries.push_back({std::move(name), std::move(unit), std::move(value)});
}

Table& Document::add_table(std::string name) {
  entries.push_back({std::move(name), "", Table{}});
  return entries.back().value.table();
}

void write_stdout(const std::string& text) {
  if (!is_root_process()) return;  // under mpirun rank 0 prints
  errno = 0;
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
  if (written != text.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    throw OutputError(
        fmt::format("cannot write the output to stdout: {}", error ? std::strerror(error) : "write failed"));
  }
}

void emit(const Document& document, Format format) {
  write_stdout(render(document, format));
  if (document.refused_rows) throw CommandFailure(*document.refused_rows, kExitUsage);
  if (document.numerical_failure) throw CommandFailure(*document.numerical_failure, kExitNumerical);
}

}  // namespace liftdyn::cli
