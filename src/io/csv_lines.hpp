#pragma once
// Internal: what the file readers share (the lifts file, the uncertainty spec, the length profile, the
// load record): opening the file, the line reader with its limits, the CSV field splitting, the one
// number grammar (linear in the input), and the reader of the two-column t,x files.

#include <cstddef>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::detail {

/// Throws the reader's own error type (LiftDataError, UncertaintySpecError, ...) with `message`; never
/// returns.
using ReadFailure = void (*)(const std::string& message);

/// The lifts reader's failure: throws LiftDataError.
[[noreturn]] void throw_lift_data_error(const std::string& message);

/// The failure of the readers whose errors are std::invalid_argument (the length profile, the load record).
[[noreturn]] void throw_invalid_argument(const std::string& message);

/// `path` opened for reading (binary). Calls `fail` with `empty_message` for an empty path, and with
/// "PATH: cannot open WHAT (it is a directory)" or "PATH: cannot open WHAT (<reason>)" (PATH escaped)
/// when it cannot be opened.
std::ifstream open_input_file(const std::string& path, const char* empty_message, const char* what,
                              ReadFailure fail);

/// `s` without leading and trailing blanks (space, tab).
std::string_view trim(std::string_view s);

/// True for a line without content (blanks only) or a `#` comment line.
bool is_blank_or_comment(std::string_view line);

/// Splits a stream into lines ended by LF, CRLF or a lone CR (any mix), reading it in blocks; removes a
/// UTF-8 byte-order mark before the first line; calls `fail` for a line over limits.line_bytes or a
/// stream over limits.file_bytes before storing the excess, or for a read error.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& label, const LiftReadLimits& limits,
             ReadFailure fail = throw_lift_data_error);
  /// The next line (terminator removed) into `line`; false at the end of the stream.
  bool next(std::string& line);

 private:
  bool refill();
  void append(std::string& line, const char* begin, const char* end) const;

  std::istream& in_;
  const std::string& label_;
  const LiftReadLimits limits_;
  const ReadFailure fail_;
  std::vector<char> block_;
  std::size_t pos_ = 0, end_ = 0, total_ = 0;
  bool skip_lf_ = false;  ///< The last line ended in CR: a LF right after it belongs to it.
  int line_number_ = 0;   ///< Lines returned so far.
};

/// Splits one CSV line into `fields` (reusing their storage). A field may be double-quoted ("" inside
/// quotes is a quote, blanks around the quotes are ignored); unquoted fields are trimmed. `label` and
/// `line_number` prefix the message of `fail` for an unterminated quote or a stray quote
/// ("FILE:LINE: ").
void split_csv(std::string_view line, const std::string& label, int line_number,
               std::vector<std::string>& fields, ReadFailure fail = throw_lift_data_error);

/// The number grammar of every reader: [+-]digits[.digits][(e|E)[+-]digits] with at least one mantissa
/// digit (also ".5" and "5."), finite, subnormal values included. Hexadecimal floats, inf, nan, values
/// beyond the largest double and nonzero values below the smallest subnormal are refused. Stores the
/// number in `value` and returns nothing, or returns what is wrong with `text` (the text escaped).
std::optional<std::string> decimal_number_problem(const std::string& text, double& value);

/// The data rows of a CSV of two numeric columns under the header `first,second` (blank and `#` lines
/// skipped; the length profile's t,L, the load record's t,value): calls row(a, b) for each row in order,
/// and a message it returns is that row's error. Errors through `fail`, each "SOURCE:LINE: ...": a line
/// without exactly two fields, another header, more than max_rows rows (checked before the row is
/// read), a field that is not a number (named by its column), the row's own error; and
/// "SOURCE: no header row 'first,second'". Returns the line number of each row.
std::vector<int> read_two_column_csv(std::istream& in, const std::string& source,
                                     const LiftReadLimits& limits, const char* first, const char* second,
                                     std::size_t max_rows,
                                     const std::function<std::optional<std::string>(double, double)>& row);

}  // namespace liftdyn::detail
