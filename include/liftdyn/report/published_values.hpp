#pragma once
/// \file published_values.hpp
/// The numbers printed in paper 1 (Cheng, Shi et al. 2018) and paper 2 (Bugaric & Vukovic 2002) that
/// the reproduction report compares with the engine, each with its source (paper, table or equation).
/// They live in data/published_values.csv, embedded in the library at build time; Table 1 of paper 1
/// is the pub_* columns of data/ship_lifts.csv instead (lift_data.hpp).

#include <istream>
#include <string>
#include <vector>

namespace liftdyn::report {

/// One published number.
struct PublishedValue {
  std::string key;      ///< Identifier, e.g. "p1.sec4.a_cr_damped" or "p2.table1.L6.C1.V0.8333".
  std::string printed;  ///< The number as printed, e.g. "0.02e7" (shown in the report as it stands).
  double value = 0.0;   ///< The printed number as a double.
  std::string source;   ///< Where it is printed, e.g. "paper 1, Sec. 4 (Fig. 8) [m]".
};

/// All published numbers of one file, in file order.
class PublishedValues {
 public:
  /// Parses the format of data/published_values.csv: `#` comment lines, the header
  /// "key,printed,source", then one number a line (the source is the rest of the line). Throws
  /// std::invalid_argument naming the label and line for a malformed line, a number that does not
  /// parse or a repeated key.
  static PublishedValues parse(std::istream& in, const std::string& label);

  /// The entry for `key`; throws std::invalid_argument naming the key when there is none.
  const PublishedValue& at(const std::string& key) const;
  /// at(key).value.
  double value(const std::string& key) const { return at(key).value; }
  const std::vector<PublishedValue>& entries() const { return entries_; }

 private:
  std::vector<PublishedValue> entries_;
};

/// The bundled data/published_values.csv.
const PublishedValues& bundled_published_values();

}  // namespace liftdyn::report
