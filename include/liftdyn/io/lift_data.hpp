#pragma once
/// \file lift_data.hpp
/// Reading the lifts file of the contract (data/ship_lifts.csv or any file given with --lifts): a
/// header row, one row per lift, `#` comment lines, SI units. Errors name file, line and column.
///
/// What the reader accepts (docs/reliability.md):
/// - lines ending in LF, CRLF or CR alone (any mix), an optional UTF-8 byte-order mark before the header;
/// - numbers in decimal notation only: [+-]digits[.digits][(e|E)[+-]digits] (also ".5" and "5."),
///   including subnormal values (4.9e-324 is a finite double); rejected with the cell named: hexadecimal
///   floats ("0x1p3": not portable to other CSV readers, so not part of the format), "inf", "nan",
///   values beyond the largest double (1e309) and nonzero values below the smallest subnormal
///   (1e-400, which would read as 0);
/// - lift names of 1 to kMaxLiftNameLength characters from [A-Za-z0-9_.+-] (no separators, no control
///   bytes; an offending byte is shown escaped as \xHH, never raw);
/// - at most kMaxLiftsLineBytes per line and kMaxLiftsFileBytes in all (so /dev/zero or an endless pipe
///   is refused with an error instead of filling memory).
/// Time and memory are linear in the file size (bench/lift_data_bench.cpp).

#include <cstddef>
#include <istream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {

/// Longest line the reader accepts [bytes], terminator excluded. A row of the bundled file has ~370.
inline constexpr std::size_t kMaxLiftsLineBytes = 64 * 1024;
/// Largest lifts file the reader accepts [bytes] (about 2.9 million rows like the bundled ones).
inline constexpr std::size_t kMaxLiftsFileBytes = std::size_t{1} << 30;
/// Longest lift name [characters].
inline constexpr std::size_t kMaxLiftNameLength = 64;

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

  /// The published value pub_<key> (e.g. "a_cr"), or nothing when the row has none.
  std::optional<double> published_value(const std::string& key) const;
  /// The published value pub_<key>; throws std::invalid_argument("lift GouPitan2: no pub_a_cr column")
  /// when the row has none.
  double required_published_value(const std::string& key) const;
};

/// All rows of one lifts file, in file order.
struct LiftTable {
  std::string file;  ///< Path (or label) the rows were read from.
  std::vector<LiftRecord> lifts;

  /// The lift whose name matches case-insensitively; throws std::invalid_argument naming the
  /// unknown name and the names the file has.
  const LiftRecord& find(const std::string& name) const;
};

/// The size limits of the reader [bytes]; the defaults are the constants above.
struct LiftReadLimits {
  std::size_t line_bytes = kMaxLiftsLineBytes;
  std::size_t file_bytes = kMaxLiftsFileBytes;
};

/// Parses a lifts file from a stream (a file, a pipe, standard input); `file_label` names it in errors.
/// Throws LiftDataError for a malformed file, a line or stream over `limits` (checked before the
/// excess is stored) and a read error.
LiftTable parse_lift_table(std::istream& in, const std::string& file_label,
                           const LiftReadLimits& limits = {});

/// Reads a lifts file from disk; throws LiftDataError when the path is empty, the file is missing,
/// unreadable, a directory, or malformed.
LiftTable read_lift_table(const std::string& path);

/// `text` with every byte outside printable ASCII written as \xHH, for echoing file or user text in
/// a message without sending control bytes (CR, NUL, ANSI escapes) to a terminal.
std::string escape_for_message(const std::string& text);

/// The bundled data/ship_lifts.csv (embedded in the library at build time, so it is there wherever
/// the program runs). Its label in errors and outputs is kBundledLiftsLabel.
LiftTable bundled_lift_table();
inline constexpr const char* kBundledLiftsLabel = "data/ship_lifts.csv (bundled)";

/// Names of the columns every lifts file must have, in the contract's order.
const std::vector<std::string>& required_lift_columns();

}  // namespace liftdyn
