#pragma once
/// \file output.hpp
/// The one way a command emits its result: it describes the result once, as a Document of named
/// entries (name, unit, value), and emit() renders that description as an aligned table for people,
/// CSV or JSON for tools. The same names reach every format; units are stated once per output (the
/// `units` object of JSON, the headers of a table, docs/cli.md for CSV); numbers are written to
/// shortest round-trip precision in CSV and JSON (10 significant digits in tables); a value that
/// cannot be computed is null (JSON) / empty (CSV) / "-" (table), never inf or nan.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "liftdyn/field_table.hpp"

namespace liftdyn {
enum class TriState;  // shiplift/stability.hpp
}

namespace liftdyn::cli {

/// --format.
enum class Format { kTable, kCsv, kJson };
Format parse_format(const std::string& text);

struct Entry;
struct Table;
struct Group;

/// Lists: numbers, number lists (eigenvalue pairs, a matrix), texts.
using Numbers = std::vector<double>;
using NumberRows = std::vector<std::vector<double>>;
using Texts = std::vector<std::string>;

/// One value: null (not computed), a number, an integer, a flag, a text, a list, a group of named
/// entries or a table. A non-finite number is stored as null, -0 as 0.
class Value {
 public:
  enum class Kind { kNull, kNumber, kInteger, kFlag, kText, kNumbers, kNumberRows, kTexts, kGroup, kTable };
  Value() = default;
  Value(std::nullptr_t) {}
  Value(double v);
  Value(std::int64_t v) : data_(v) {}
  Value(bool v) : data_(v) {}
  Value(std::string v) : data_(std::move(v)) {}
  Value(const char* v) : Value(std::string(v)) {}
  Value(Numbers v);
  Value(NumberRows v);
  Value(Texts v);
  Value(Group v);
  Value(Table v);

  Kind kind() const { return static_cast<Kind>(data_.index()); }
  double number() const { return scalar<double>(); }
  std::int64_t integer() const { return scalar<std::int64_t>(); }
  bool flag() const { return scalar<bool>(); }
  const std::string& text() const;
  const Numbers& numbers() const { return *std::get<std::shared_ptr<Numbers>>(data_); }
  const NumberRows& number_rows() const { return *std::get<std::shared_ptr<NumberRows>>(data_); }
  const Texts& texts() const { return *std::get<std::shared_ptr<Texts>>(data_); }
  const Group& group() const { return *std::get<std::shared_ptr<Group>>(data_); }
  const Table& table() const { return *std::get<std::shared_ptr<Table>>(data_); }
  Table& table() { return *std::get<std::shared_ptr<Table>>(data_); }

 private:
  /// The scalar of that kind, or its zero for a value of another kind.
  template <class T>
  T scalar() const {
    const T* held = std::get_if<T>(&data_);
    return held ? *held : T{};
  }
  /// In the order of Kind (kind() is the index). 40 bytes: a table of 1e5 rows x 30 columns holds
  /// 120 MB of values, where a value with a member per kind (144 bytes) took 430 MB.
  std::variant<std::monostate, double, std::int64_t, bool, std::string, std::shared_ptr<Numbers>,
               std::shared_ptr<NumberRows>, std::shared_ptr<Texts>, std::shared_ptr<Group>,
               std::shared_ptr<Table>>
      data_;
};

/// The entries of an Eigen vector in order (coefficients, error bounds, constants).
template <class Derived>
Numbers numbers(const Eigen::DenseBase<Derived>& v) {
  Numbers out;
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v.derived()(i));
  return out;
}

/// An Eigen matrix row by row (A, B, C, D of a state-space model); complex entries (eigenvalues, a
/// column vector) as one [re, im] row each.
template <class Derived>
NumberRows number_rows(const Eigen::DenseBase<Derived>& m) {
  NumberRows rows(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const auto x = m.derived()(i, j);
      if constexpr (std::is_same_v<typename Derived::Scalar, std::complex<double>>)
        rows[static_cast<std::size_t>(i)].insert(rows[static_cast<std::size_t>(i)].end(),
                                                 {x.real(), x.imag()});
      else
        rows[static_cast<std::size_t>(i)].push_back(x);
    }
  }
  return rows;
}

/// A number, or null when it is empty or not finite.
Value number(double value);
Value number(const std::optional<double>& value);
/// A certified yes/no (the flag true or false) or the text "unresolved": `stable_at_a0`,
/// `hurwitz_positive`.
Value tri_state(TriState value);

/// A named value with its unit: SI symbol ("m", "1/s", "N m/rad"), "-" for dimensionless numbers,
/// "" for text, flags, counts and groups.
struct Entry {
  std::string name;
  std::string unit;
  Value value;
};

/// A column of a table.
struct Column {
  std::string name;
  std::string unit;
  /// Table format only: a number of smaller magnitude is rounding noise, printed as 0 (e.g. 1e-9 for a
  /// deviation in % computed from two round-trip numbers, whose rounding is about 1e-13 %). A column
  /// whose values span many decades (Hurwitz determinants, eigenvalues) keeps 0: every value is shown.
  double resolution = 0.0;
};

/// Named entries nested under one key (JSON object; dotted names in tables and one-row CSV).
struct Group {
  std::vector<Entry> entries;
};

/// Rows of equal columns (JSON: an array of objects; CSV: a header row then one line per row).
struct Table {
  std::vector<Column> columns;
  std::vector<std::vector<Value>> rows;
  bool show_in_table = true;  ///< False: JSON and CSV only (long trajectories and grids).
  /// Table format without Document::wide: only these columns, in this order (empty: every column).
  std::vector<std::string> summary;
  /// True: a table after the first one that CSV prints too, after a blank line, with its own header.
  bool csv_block = false;
  /// Appends a row; throws std::logic_error unless it has one value per column.
  void add_row(std::vector<Value> row);
};

/// A field value (field_table.hpp) as an output value: nothing is null, a flag without value the text
/// "unresolved" (as tri_state()).
Value field_value(const FieldValue& value);

/// The columns of T's field table (name, unit, resolution), in table order.
template <class T>
std::vector<Column> field_columns() {
  std::vector<Column> columns;
  for (const Field<T>& field : field_table<T>())
    columns.push_back({field.name, field.unit, field.resolution});
  return columns;
}

/// One row of T's field table: field_value() of every field of `result`.
template <class T>
std::vector<Value> field_row(const T& result) {
  std::vector<Value> row;
  for (const Field<T>& field : field_table<T>()) row.push_back(field_value(field.get(result)));
  return row;
}

/// `entries` with every entry named "group.name" moved into a group entry `group` (as "name"), the
/// group placed where its first field was; nested the same way ("a.b.c" in group a, group b).
std::vector<Entry> nest_dotted(std::vector<Entry> entries);

/// One entry per field of `result` (name, unit, field_value()), in table order: the entries of a
/// document or of a group. A field named "group.name" is the entry `name` of the group `group`
/// (nest_dotted()): JSON nests it, the table format and one-row CSV show it as "group.name".
template <class T>
std::vector<Entry> field_entries(const T& result) {
  std::vector<Entry> entries;
  for (const Field<T>& field : field_table<T>())
    entries.push_back({field.name, field.unit, field_value(field.get(result))});
  return nest_dotted(std::move(entries));
}

/// field_entries() of `result` as a group: the value of a group entry.
template <class T>
Value field_group(const T& result) {
  return Group{field_entries(result)};
}

/// Inserts `entry` right after the entry named `after` (a list or a group that a field table, being
/// scalar, cannot hold, at its place among the fields); throws std::logic_error when no entry has that
/// name (a programming error).
void insert_after(std::vector<Entry>& entries, const std::string& after, Entry entry);

/// The whole result of one command.
struct Document {
  std::string model;  ///< Model variant ("eq12", "appendix-a", "linear-pendulum"); JSON key `model`.
  std::string title;  ///< First line of the table format (may be empty).
  std::vector<Entry> entries;
  std::vector<std::string> notes;  ///< Table format only: lines printed after everything else.
  bool wide = false;               ///< Table format: every column, not only a table's summary (--wide).
  /// Exit code 3 after the output: a root finder or integrator gave up (the output says which value).
  std::optional<std::string> numerical_failure;
  /// Exit code 2 after the output (before numerical_failure): some rows' input was refused, each row
  /// with its status and message in the output (batch over a lifts file).
  std::optional<std::string> refused_rows;

  void add(std::string name, std::string unit, Value value);
  /// add() of every field of `result` (field_table.hpp), in table order.
  template <class T>
  void add_fields(const T& result) {
    add_entries(field_entries(result));
  }
  /// add() of every entry, in order.
  void add_entries(std::vector<Entry> entries);
  /// Adds a table under `name` (JSON array of row objects); the first table is the CSV of the document,
  /// followed by the tables marked csv_block.
  Table& add_table(std::string name);
  /// add_table() with T's columns (field_columns()) and one row per result (field_row()).
  template <class T>
  Table& add_field_table(std::string name, const std::vector<T>& results) {
    Table& table = add_table(std::move(name));
    table.columns = field_columns<T>();
    for (const T& result : results) table.add_row(field_row(result));
    return table;
  }
  /// add_table() of the rows row_of(0) .. row_of(count - 1), each a result (or a view of one) with a
  /// field table: rows whose values live in parallel arrays (the times and states of a simulation).
  template <class RowOf>
  Table& add_field_table(std::string name, std::size_t count, RowOf row_of) {
    using T = std::decay_t<decltype(row_of(std::size_t{0}))>;
    Table& table = add_table(std::move(name));
    table.columns = field_columns<T>();
    table.rows.reserve(count);
    for (std::size_t k = 0; k < count; ++k) table.add_row(field_row(row_of(k)));
    return table;
  }
};

/// The program's version and the entries every JSON document starts with.
const char* program_version();

/// Renders the document; throws std::logic_error when a name repeats at one level or one name has two
/// units (a programming error, checked on every output). In the table format only, a number below
/// its column's resolution is printed as 0; CSV and JSON keep every number at full precision.
std::string render(const Document& document, Format format);

/// Exit codes of the program (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;      ///< Bad usage or input, or the output could not be written.
inline constexpr int kExitNumerical = 3;  ///< An integrator or root finder gave up.

/// A write to stdout failed (disk full, closed stdout): exit code 2 with this message.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` with every control byte (0x00-0x1F, 0x7F) written as \xHH; other bytes, UTF-8 included, kept:
/// the last guard of the one-line error message against raw control bytes reaching a terminal.
std::string escape_control_bytes(const std::string& text);

/// Writes text to stdout at once and flushes; throws OutputError when the write fails. Under mpirun
/// only rank 0 writes (distributed.hpp); the other ranks write nothing.
void write_stdout(const std::string& text);

/// What is wrong with `path` as an --output FILE, or empty: an empty path, a directory, a missing or
/// unwritable directory, an unwritable file. Creates nothing, so an interrupted command leaves no file.
std::string output_file_problem(const std::string& path);

/// Writes text to `path` the checked way: a temporary file beside it, written, flushed and synced, then
/// renamed over `path`, so the file is whole or absent; throws OutputError naming the path and the
/// reason (full disk, no permission) and removes the temporary file. Under mpirun only rank 0 writes.
void write_file(const std::string& path, const std::string& text);

/// --output FILE of the commands that run under mpirun (and of `report`): the result goes to FILE,
/// written by rank 0 with write_file(), instead of stdout; output_file_problem() is checked when the
/// command line is parsed, on every rank, before any work.
void add_output_option(CLI::App* command, std::optional<std::string>& file);

/// A failure with its exit code (kExitUsage or kExitNumerical): the program says what() on stderr and
/// exits with exit_code. emit() throws it after the whole output for a document that reports refused
/// rows or a numerical failure; a command throws it before any output when nothing can be shown.
class CommandFailure : public std::runtime_error {
 public:
  CommandFailure(const std::string& message, int code) : std::runtime_error(message), exit_code(code) {}
  int exit_code;
};

/// render() then write_stdout() (or write_file() to `file`); then throws CommandFailure for
/// document.refused_rows (exit 2) or document.numerical_failure (exit 3).
void emit(const Document& document, Format format, const std::optional<std::string>& file = std::nullopt);

}  // namespace liftdyn::cli
