#include "output_json.hpp"

#include <cmath>

namespace liftdyn::cli {
namespace {

// ---- JSON --------------------------------------------------------------------------------------

Json json_value(const Value& value);

Json json_entries(const std::vector<Entry>& entries) {
  Json out = Json::object();
  for (const Entry& e : entries) out[e.name] = json_value(e.value);
  return out;
}

/// Row r of a table as one object, column name -> value.
Json json_row(const Table& table, std::size_t r) {
  Json object = Json::object();
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    object[table.columns[c].name] = json_value(table.rows[r][c]);
  return object;
}

Json json_numbers(const Numbers& v) {
  Json out = Json::array();
  for (const double x : v) out.push_back(std::isfinite(x) ? Json(x) : Json(nullptr));
  return out;
}

Json json_value(const Value& value) {
  switch (value.kind()) {
    case Value::Kind::kNull:
      return nullptr;
    case Value::Kind::kNumber:
      return value.number();
    case Value::Kind::kInteger:
      return value.integer();
    case Value::Kind::kFlag:
      return value.flag();
    case Value::Kind::kText:
      return value.text();
    case Value::Kind::kNumbers:
      return json_numbers(value.numbers());
    case Value::Kind::kNumberRows: {
      Json out = Json::array();
      for (const Numbers& row : value.number_rows()) out.push_back(json_numbers(row));
      return out;
    }
    case Value::Kind::kTexts:
      return value.texts();
    case Value::Kind::kGroup:
      return json_entries(value.group().entries);
    case Value::Kind::kTable: {
      const Table& table = value.table();
      Json out = Json::array();
      for (std::size_t r = 0; r < table.rows.size(); ++r) out.push_back(json_row(table, r));
      return out;
    }
  }
  return nullptr;
}

/// `text` (a dump at indent 2) with each line after the first indented by `depth` more levels: the
/// dump of a value nested `depth` deep.
std::string nested(const std::string& text, int depth) {
  const std::string pad(2 * static_cast<std::size_t>(depth), ' ');
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  return out;
}

}  // namespace

/// The document as Json::dump(2) writes it, each top-level table dumped a row at a time (no JSON tree
/// of the whole table: for 1e5 rows of 30 columns that tree alone is about 170 MB).
std::string render_json(const Document& document, const Json& units) {
  std::string out = "{";
  auto member = [&out](const std::string& name) {
    out += (out.size() > 1 ? ",\n  " : "\n  ") + Json(name).dump() + ": ";
  };
  member("version");
  out += Json(program_version()).dump();
  member("model");
  out += Json(document.model).dump();
  for (const Entry& e : document.entries) {
    member(e.name);
    if (e.value.kind() != Value::Kind::kTable) {
      out += nested(json_value(e.value).dump(2), 1);
      continue;
    }
    const Table& table = e.value.table();
    out += table.rows.empty() ? "[]" : "[";
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      out += (r ? ",\n    " : "\n    ") + nested(json_row(table, r).dump(2), 2);
    if (!table.rows.empty()) out += "\n  ]";
  }
  member("units");
  out += nested(units.dump(2), 1);
  return out + "\n}\n";
}

}  // namespace liftdyn::cli
