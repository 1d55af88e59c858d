#pragma once
/// \file load_record_file.hpp
/// Reads a load record u(t) for `liftdyn forced-response` (shiplift/forced_response.hpp) from a text
/// file:
///   # comment lines and blank lines are skipped
///   t,value        (header: time [s], the load in its input's unit, e.g. m/s^2 or N m)
///   0,0
///   0.01,0.0132
/// with the rules of record_problem() (at least two rows, t strictly increasing, no gap, finite
/// numbers); comma-separated, surrounding spaces allowed. Lines, fields and numbers follow the lifts
/// reader's rules (io/lift_data.hpp): LF, CRLF or CR endings, an optional UTF-8 byte-order mark, quoted
/// fields, decimal numbers only (no hexadecimal floats, inf or nan), at most kMaxRecordLineBytes a
/// line, kMaxRecordFileBytes and kMaxRecordRows in all.

#include <cstddef>
#include <istream>
#include <string>

#include "liftdyn/shiplift/forced_response.hpp"

namespace liftdyn {

/// Longest line of a record [bytes], terminator excluded (the lifts reader's limit).
inline constexpr std::size_t kMaxRecordLineBytes = 64 * 1024;
/// Largest record file [bytes].
inline constexpr std::size_t kMaxRecordFileBytes = std::size_t{64} << 20;
/// Most rows of a record (a 1000 s accelerogram at 1 kHz).
inline constexpr std::size_t kMaxRecordRows = 1'000'000;

/// Parses the record from `in`; `source` names it in messages. Throws std::invalid_argument with one
/// line naming the source, the line number, the field and the value, e.g.
/// "quake.csv:7: t must increase, got 0.02 after 0.03".
LoadRecord parse_load_record(std::istream& in, const std::string& source);

/// Opens and parses the file at `path` (errors as parse_load_record(), or that the path is empty, a
/// directory or cannot be read).
LoadRecord read_load_record(const std::string& path);

}  // namespace liftdyn
