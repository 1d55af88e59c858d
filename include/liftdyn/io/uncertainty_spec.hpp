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
/// lifts file. Errors name the file, line and column.

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

/// A malformed spec; what() reads "FILE:LINE: column 'p2' (field 4): <problem>".
class UncertaintySpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a spec from a stream; `file_label` names it in errors. Throws UncertaintySpecError.
std::vector<UncertainInput> parse_uncertainty_spec(std::istream& in, const std::string& file_label);
/// Reads a spec file; throws UncertaintySpecError when it is missing, unreadable or malformed.
std::vector<UncertainInput> read_uncertainty_spec(const std::string& path);

}  // namespace liftdyn
