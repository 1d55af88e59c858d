#include "liftdyn/io/lifts_check.hpp"

#include <fmt/format.h>

#include "liftdyn/shiplift/modal_damping.hpp"

namespace liftdyn {

LiftTable with_damping_ratio(LiftTable table, const std::optional<double>& damping_ratio) {
  if (damping_ratio) {
    for (LiftRecord& record : table.lifts)
      record.parameters = with_modal_damping(record.parameters, *damping_ratio);
  }
  return table;
}

std::set<std::string> published_keys(const LiftTable& table) {
  std::set<std::string> keys;
  for (const LiftRecord& r : table.lifts)
    for (const auto& entry : r.published) keys.insert(entry.first);
  return keys;
}

std::vector<std::string> undamped_warnings(const LiftTable& table, OptionSpelling spelling) {
  std::vector<std::string> warnings;
  for (const LiftRecord& r : table.lifts) {
    if (!r.parameters.damped())
      warnings.push_back(fmt::format(
          "{} (line {}): gamma1 = gamma2 = gamma3 = 0: every mode undamped, stable_at_a0 will be unresolved: "
          "give gamma1..gamma3 or {}",
          r.parameters.name, r.line, option_name("damping_ratio", spelling)));
  }
  return warnings;
}

}  // namespace liftdyn
