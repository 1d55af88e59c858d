#pragma once
/// \file enum_names.hpp
/// The one vocabulary of names: every enum of liftdyn is paired with its strings in one table, next to
/// its declaration, and both directions (enum -> name for outputs, name -> enum for options and
/// files) come from that table (cf. Ceres' types.h, LinearSolverTypeToString / StringToLinearSolverType).
///
/// Spelling convention: lower case, words joined by '-' ("no-crossing", "step-size-underflow",
/// "appendix-a"), the same in tables, CSV, JSON, the command line and Python.
///
/// To name an enum E, specialise EnumNames<E> in namespace liftdyn beside E:
///   template <> struct EnumNames<E> {
///     static constexpr const char* kWhat = "integrator";             // what a value names
///     static constexpr std::array kEntries{std::pair{E::kA, "a"}, ...}; // every enumerator once
///   };

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace liftdyn {

/// Specialised for every enum of the engine; see the file comment.
template <class E>
struct EnumNames;

/// The name of `value`; "unknown" only for a value outside the enum (a cast from an integer).
template <class E>
constexpr const char* enum_name(E value) {
  for (const auto& [entry, name] : EnumNames<E>::kEntries) {
    if (entry == value) return name;
  }
  return "unknown";
}

/// The enumerator named `text` (exact, case-sensitive match), or nothing.
template <class E>
std::optional<E> find_enum(std::string_view text) {
  for (const auto& [entry, name] : EnumNames<E>::kEntries) {
    if (text == name) return entry;
  }
  return std::nullopt;
}

/// Every name of E, "a, b or c".
template <class E>
std::string enum_choices() {
  std::string out;
  const auto& entries = EnumNames<E>::kEntries;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0) out += i + 1 == entries.size() ? " or " : ", ";
    out += entries[i].second;
  }
  return out;
}

/// The enumerator named `text`; throws std::invalid_argument("unknown integrator 'x': expected rk45,
/// cvode or exact") otherwise.
template <class E>
E parse_enum(std::string_view text) {
  if (const std::optional<E> value = find_enum<E>(text)) return *value;
  throw std::invalid_argument(std::string("unknown ") + EnumNames<E>::kWhat + " '" + std::string(text) +
                              "': expected " + enum_choices<E>());
}

/// parse_enum() of each name, in order (e.g. the comma-separated list of an option).
template <class E>
std::vector<E> parse_enum_list(const std::vector<std::string>& names) {
  std::vector<E> values;
  values.reserve(names.size());
  for (const std::string& name : names) values.push_back(parse_enum<E>(name));
  return values;
}

/// How an error message names an option of a front end: as the program's flag ("--hoist-speed") or
/// as the Python module's keyword ("hoist_speed"). The library's checks that both front ends share
/// (e.g. SwayModelOptions::validate()) take the spelling, so each front end speaks its own words.
enum class OptionSpelling { kKeyword, kFlag };

/// `keyword` (words joined by '_', as the Python keyword) as `spelling` writes it: unchanged, or
/// "--" followed by the words joined by '-' ("u_max" -> "--u-max", "T" -> "--T").
inline std::string option_name(std::string_view keyword, OptionSpelling spelling) {
  if (spelling == OptionSpelling::kKeyword) return std::string(keyword);
  std::string flag = "--";
  for (const char c : keyword) flag += c == '_' ? '-' : c;
  return flag;
}

}  // namespace liftdyn
