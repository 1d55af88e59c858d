#pragma once
/// \file field_table.hpp
/// Results that describe themselves: a result struct T is paired with one table of its fields (name, unit,
/// accessor), declared beside T and defined beside the code that fills it, as EnumNames pairs an enum with
/// its names (enum_names.hpp). The program's columns and JSON keys, the MPI packing of rows, Python's
/// to_dict() and the report read that one table, so a column is written in one place.
///
/// Naming convention: the field names are the output names of docs/cli.md (CSV columns, JSON keys);
/// units are SI symbols ("m", "N/m", "1/s"), "-" for a dimensionless number, "%" for a percentage and
/// "" for texts, flags, counts and statuses.
///
/// To describe a struct T, declare beside it
///   template <> const FieldTable<T>& field_table<T>();
/// and define it in T's source file as a function-local static table of Field<T>{name, unit, accessor}.

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "liftdyn/enum_names.hpp"

namespace liftdyn {

/// A certified yes/no, or nothing where it is undecided (TriState of shiplift/stability.hpp).
using Flag = std::optional<bool>;

/// One value of a field: nothing (not computed or not finite; a status field says why), a number, a
/// count, a flag, a text. A number is never inf or nan: field_number() maps them to nothing.
using FieldValue = std::variant<std::monostate, double, std::int64_t, Flag, std::string>;

/// A finite number, else nothing (-0 is kept: the output layer writes it as 0).
inline FieldValue field_number(double value) {
  if (!std::isfinite(value)) return std::monostate{};
  return value;
}
/// field_number() of the value, nothing when it is empty.
inline FieldValue field_number(const std::optional<double>& value) {
  if (!value) return std::monostate{};
  return field_number(*value);
}

/// The name of an enumerator (enum_names.hpp) as a text field: a status.
template <class E>
FieldValue field_enum(E value) {
  return std::string(enum_name(value));
}

/// One field of a result struct T.
template <class T>
struct Field {
  const char* name;             ///< Output name (CSV column, JSON key, Python dict key).
  const char* unit;             ///< SI unit symbol, "-" dimensionless, "%" percent, "" otherwise.
  FieldValue (*get)(const T&);  ///< The field's value in one result.
  /// A number of smaller magnitude is rounding noise (e.g. 1e-9 for a deviation in % of two round-trip
  /// numbers, whose rounding is about 1e-13 %): the table format prints it as 0. 0: every value counts.
  double resolution = 0.0;
};

template <class T>
using FieldTable = std::vector<Field<T>>;

/// The field table of T; specialised (declared beside T, defined in its source file) for every
/// self-describing result.
template <class T>
const FieldTable<T>& field_table();

/// Every field's value of `result`, in table order.
template <class T>
std::vector<FieldValue> field_values(const T& result) {
  std::vector<FieldValue> values;
  for (const Field<T>& field : field_table<T>()) values.push_back(field.get(result));
  return values;
}

/// The field named `name`; throws std::logic_error when T has none (a programming error).
template <class T>
const Field<T>& find_field(std::string_view name) {
  for (const Field<T>& field : field_table<T>()) {
    if (name == field.name) return field;
  }
  throw std::logic_error("no field '" + std::string(name) + "' in the field table");
}

}  // namespace liftdyn
