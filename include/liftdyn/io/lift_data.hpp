#pragma once
/// \file lift_data.hpp
/// Reading the lifts file of the contract (data/ship_lifts.csv or any file given with --lifts): a
/// header row, one row per lift, `#` comment lines, SI units. Errors name file, line and column.

#include <istream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {

/// A malformed lifts file; what() reads "FILE:LINE: column 'K' (field 12): <problem>".
class LiftDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One row of the lifts file.
struct LiftRecord {
  LiftParameters parameters;                ///< Validated.
  std::map<std::string, double> published;  ///< `pub_*` columns that have a value, key without `pub_`.
  std::string source;                       ///< Free-text `source` column (may be empty).
  int line = 0;                             ///< Line number in the file (1-based).
};

/// All rows of one lifts file, in file order.
struct LiftTable {
  std::string file;  ///< Path (or label) the rows were read from.
  std::vector<LiftRecord> lifts;

  /// The lift whose name matches case-insensitively; throws std::invalid_argument naming the
  /// unknown name and the names the file has.
  const LiftRecord& find(const std::string& name) const;
};

/// Parses a lifts file from a stream; `file_label` names it in errors. Throws LiftDataError.
LiftTable parse_lift_table(std::istream& in, const std::string& file_label);

/// Reads a lifts file from disk; throws LiftDataError when it is missing, unreadable or malformed.
LiftTable read_lift_table(const std::string& path);

/// The bundled data/ship_lifts.csv (embedded in the library at build time, so it is there wherever
/// the program runs). Its label in errors and outputs is kBundledLiftsLabel.
LiftTable bundled_lift_table();
inline constexpr const char* kBundledLiftsLabel = "data/ship_lifts.csv (bundled)";

/// Names of the columns every lifts file must have, in the contract's order.
const std::vector<std::string>& required_lift_columns();

}  // namespace liftdyn
