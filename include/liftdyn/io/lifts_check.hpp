#pragma once
/// \file lifts_check.hpp
/// What both front ends (the program's `lifts check` and --damping-ratio, the Python module's
/// lifts_check() and damping_ratio=) do with a lifts table beyond reading it: the modal-damping rule
/// applied to every lift, the published keys the table has, and the warnings of a valid table that
/// describes a model no verdict can certify. Messages name the option in the front end's spelling.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/io/lift_data.hpp"

namespace liftdyn {

/// `table` with every lift's gamma1..gamma3 replaced by modal damping of ratio `damping_ratio` [-]
/// (with_modal_damping(), shiplift/modal_damping.hpp, which checks the ratio and names it); unchanged
/// without a ratio.
LiftTable with_damping_ratio(LiftTable table, const std::optional<double>& damping_ratio);

/// The keys of the published values (the pub_* columns, without "pub_") that any row has, sorted.
std::set<std::string> published_keys(const LiftTable& table);

/// One warning per lift with gamma1 = gamma2 = gamma3 = 0 (every mode undamped, so stable_at_a0 is
/// unresolved), naming the lift, its line and the remedy: "GouPitan2 (line 3): gamma1 = gamma2 = gamma3
/// = 0: every mode undamped, stable_at_a0 will be unresolved: give gamma1..gamma3 or damping_ratio"
/// (or --damping-ratio).
std::vector<std::string> undamped_warnings(const LiftTable& table, OptionSpelling spelling);

}  // namespace liftdyn
