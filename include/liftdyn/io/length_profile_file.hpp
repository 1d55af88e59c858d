#pragma once
/// \file length_profile_file.hpp
/// Reads a rope-length profile L(t) for the crane (crane/length_profile.hpp) from a text file:
///   # comment lines and blank lines are skipped
///   t,L            (header: time [s], rope length [m])
///   0,7.0
///   2.5,6.0
/// with at least two rows, t strictly increasing, L > 0; comma-separated, surrounding spaces allowed.

#include <istream>
#include <string>

#include "liftdyn/crane/length_profile.hpp"

namespace liftdyn {

/// Parses the profile from `in`; `source` names it in messages. Throws std::invalid_argument with one
/// line naming the source, the line number, the field and the value, e.g.
/// "profile.csv line 4: L must be a finite number > 0, got '-1'".
crane::LengthProfile parse_length_profile(std::istream& in, const std::string& source);

/// Opens and parses the file at `path` (errors as parse_length_profile(), or that it cannot be read).
crane::LengthProfile read_length_profile(const std::string& path);

}  // namespace liftdyn
