#pragma once
// Internal: the line and field splitting of the lifts reader (io/lift_data.hpp), linear in the input.

#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::detail {

/// `s` without leading and trailing blanks (space, tab).
std::string_view trim(std::string_view s);

/// Splits a stream into lines ended by LF, CRLF or a lone CR (any mix), reading it in blocks, and
/// throws LiftDataError for a line over limits.line_bytes or a stream over limits.file_bytes before
/// storing the excess, or for a read error.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& label, const LiftReadLimits& limits);
  /// The next line (terminator removed) into `line`; false at the end of the stream.
  bool next(std::string& line);

 private:
  bool refill();
  void append(std::string& line, const char* begin, const char* end) const;

  std::istream& in_;
  const std::string& label_;
  const LiftReadLimits& limits_;
  std::vector<char> block_;
  std::size_t pos_ = 0, end_ = 0, total_ = 0;
  bool skip_lf_ = false;  ///< The last line ended in CR: a LF right after it belongs to it.
  int line_number_ = 0;   ///< Lines returned so far.
};

/// Splits one CSV line into `fields` (reusing their storage). A field may be double-quoted ("" inside
/// quotes is a quote, blanks around the quotes are ignored); unquoted fields are trimmed. `label` and
/// `line_number` prefix the LiftDataError for an unterminated quote or a stray quote ("FILE:LINE: ").
void split_csv(std::string_view line, const std::string& label, int line_number,
               std::vector<std::string>& fields);

}  // namespace liftdyn::detail
