#pragma once
/// \file length_profile_file.hpp
/// Reads a rope-length profile L(t) for the crane (crane/length_profile.hpp) from a text file:
///   # comment lines and blank lines are skipped
///   t,L            (header: time [s], rope length [m])
///   0,7.0
///   2.5,6.0
/// with at least two rows, t strictly increasing, L > 0; comma-separated, surrounding spaces allowed.
/// Lines, fields and numbers follow the lifts reader's rules (io/lift_data.hpp): LF, CRLF or CR endings,
/// an optional UTF-8 byte-order mark, quoted fields, decimal numbers only (no hexadecimal floats, inf or
/// nan), at most kMaxProfileLineBytes a line, kMaxProfileFileBytes and kMaxProfileRows in all.

#include <cstddef>
#include <istream>
#include <string>

#include "liftdyn/crane/length_profile.hpp"

namespace liftdyn {

/// Longest line of a profile [bytes], terminator excluded (the lifts reader's limit).
inline constexpr std::size_t kMaxProfileLineBytes = 64 * 1024;
/// Largest profile [bytes]: kMaxProfileRows rows of up to 64 characters.
inline constexpr std::size_t kMaxProfileFileBytes = std::size_t{64} << 20;
/// Most rows of a profile.
inline constexpr std::size_t kMaxProfileRows = 1'000'000;

/// Parses the profile from `in`; `source` names it in messages. Throws std::invalid_argument with one
/// line naming the source, the line number, the field and the value, e.g.
/// "profile.csv:4: L must be > 0, got -1".
crane::LengthProfile parse_length_profile(std::istream& in, const std::string& source);

/// Opens and parses the file at `path` (errors as parse_length_profile(), or that the path is empty,
/// a directory or cannot be read).
crane::LengthProfile read_length_profile(const std::string& path);

}  // namespace liftdyn
