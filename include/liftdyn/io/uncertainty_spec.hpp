#pragma once
/// \file uncertainty_spec.hpp
/// Reading an uncertainty spec (e.g. data/uncertainty_example.csv): a header row
/// `parameter,distribution,p1,p2,p3,lower,upper`, one row per uncertain input, `#` comment lines.
///
/// | distribution | p1 | p2 | p3 |
/// |---|---|---|---|
/// | normal | mean | standard deviation > 0 | empty |
/// | lognormal | median > 0 | sigma of ln x > 0 | empty |
/// | uniform | low | high > low | empty |
/// | triangular | low | mode | high |
///
/// `lower`, `upper` (optional, may be empty) truncate the distribution further; every distribution is
/// also truncated to the input's valid range (make_uncertainty_problem()). Values in SI units, as the
/// lifts file. Errors name the file, line and column. The lines, numbers and fields follow the lifts
/// reader's rules (io/lift_data.hpp): LF, CRLF or CR endings, an optional UTF-8 byte-order mark, decimal
/// numbers only (no hexadecimal floats, inf or nan), at most kMaxSpecLineBytes a line and
/// kMaxSpecFileBytes in all (so /dev/zero is refused at once), control bytes escaped in messages.

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

/// Longest line of a spec [bytes], terminator excluded (the lifts reader's limit).
inline constexpr std::size_t kMaxSpecLineBytes = 64 * 1024;
/// Largest spec [bytes]: one row per model input at most, plus comments.
inline constexpr std::size_t kMaxSpecFileBytes = std::size_t{1} << 20;

/// A malformed spec; what() reads "FILE:LINE: column 'p2' (field 4): <problem>".
class UncertaintySpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a spec from a stream; `file_label` names it in errors. Throws UncertaintySpecError, also for a
/// distribution with no probability where its input is valid (uniform,-5,-1 for K > 0).
std::vector<UncertainInput> parse_uncertainty_spec(std::istream& in, const std::string& file_label);
/// Reads a spec file; throws UncertaintySpecError when the path is empty, the file is missing,
/// unreadable, a directory, or malformed.
std::vector<UncertainInput> read_uncertainty_spec(const std::string& path);

}  // namespace liftdyn
