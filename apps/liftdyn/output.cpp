#include "output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "liftdyn/version.hpp"
#include "output_json.hpp"

namespace liftdyn::cli {
namespace {

/// Every name of one level is unique, and one name has one unit across the whole document.
class NameCheck {
 public:
  void level(const std::vector<std::string>& names, const std::string& where) {
    std::set<std::string> seen;
    for (const std::string& name : names) {
      if (!seen.insert(name).second)
        throw std::logic_error(fmt::format("output: '{}' repeats in {}", name, where));
    }
  }
  void unit(const std::string& name, const std::string& unit) {
    if (unit.empty()) return;
    const auto [it, inserted] = units_.emplace(name, unit);
    if (!inserted && it->second != unit)
      throw std::logic_error(fmt::format("output: '{}' has two units, {} and {}", name, it->second, unit));
    if (inserted) order_.push_back(name);
  }
  Json units() const {
    Json out = Json::object();
    for (const std::string& name : order_) out[name] = units_.at(name);
    return out;
  }

 private:
  std::map<std::string, std::string> units_;
  std::vector<std::string> order_;
};

void check_entries(const std::vector<Entry>& entries, const std::string& where, NameCheck& check);

void check_value(const std::string& name, const Value& value, NameCheck& check) {
  if (value.kind() == Value::Kind::kGroup) check_entries(value.group().entries, name, check);
  if (value.kind() == Value::Kind::kTable) {
    std::vector<std::string> names;
    for (const Column& c : value.table().columns) {
      names.push_back(c.name);
      check.unit(c.name, c.unit);
    }
    check.level(names, name);
  }
}

void check_entries(const std::vector<Entry>& entries, const std::string& where, NameCheck& check) {
  std::vector<std::string> names;
  for (const Entry& e : entries) {
    names.push_back(e.name);
    check.unit(e.name, e.unit);
    check_value(e.name, e.value, check);
  }
  check.level(names, where);
}

// ---- text of one value -------------------------------------------------------------------------

std::string full_number(double v) { return fmt::format("{}", v); }
std::string short_number(double v) { return fmt::format("{:.10g}", v); }

template <class T>
std::string joined(const std::vector<T>& items, const std::function<std::string(const T&)>& text) {
  std::string out;
  for (const T& x : items) out += (out.empty() ? "" : " ") + text(x);
  return out;
}

std::string scalar_text(const Value& value, bool full) {
  const std::function<std::string(const double&)> num = [full](const double& v) {
    return full ? full_number(v) : short_number(v);
  };
  switch (value.kind()) {
    case Value::Kind::kNumber:
      return num(value.number());
    case Value::Kind::kInteger:
      return std::to_string(value.integer());
    case Value::Kind::kFlag:
      return value.flag() ? "true" : "false";
    case Value::Kind::kText:
      return value.text();
    case Value::Kind::kNumbers:
      return joined(value.numbers(), num);
    case Value::Kind::kNumberRows:
      return fmt::format("({} rows, see --format json)", value.number_rows().size());
    case Value::Kind::kTexts:
      return joined<std::string>(value.texts(), [](const std::string& x) { return x; });
    default:
      return "";
  }
}

// ---- CSV and tables ----------------------------------------------------------------------------

struct TextGrid {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string escaped = "\"";
  for (const char c : cell) escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
  return escaped + "\"";
}

void append_csv_line(std::string& out, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
  out += '\n';
}

std::string render_csv_grid(const TextGrid& grid) {
  std::string out;
  append_csv_line(out, grid.header);
  for (const auto& row : grid.rows) append_csv_line(out, row);
  return out;
}

/// A table as CSV, formatted a row at a time (no text copy of the whole table).
std::string render_csv_table(const Table& table) {
  std::vector<std::string> cells;
  for (const Column& c : table.columns) cells.push_back(c.name);
  std::string out;
  append_csv_line(out, cells);
  for (const auto& row : table.rows) {
    cells.clear();
    for (const Value& v : row) cells.push_back(scalar_text(v, true));
    append_csv_line(out, cells);
  }
  return out;
}

bool is_numeric_text(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+');
}

/// The table format's view of a table: the summary columns unless `wide`, and numbers below their
/// column's resolution as 0.
struct TableView {
  const Table& table;
  std::vector<std::size_t> shown;  ///< Column indices, in order.

  std::string header(std::size_t k) const {
    const Column& c = table.columns[shown[k]];
    return c.unit.empty() ? c.name : c.name + " [" + c.unit + "]";
  }
  std::string cell(const std::vector<Value>& row, std::size_t k) const {
    const Value& v = row[shown[k]];
    const bool noise =
        v.kind() == Value::Kind::kNumber && std::abs(v.number()) < table.columns[shown[k]].resolution;
    return scalar_text(noise ? Value(0.0) : v, false);
  }
};

TableView readable(const Table& table, bool wide) {
  TableView view{table, {}};
  if (wide || table.summary.empty()) {
    for (std::size_t i = 0; i < table.columns.size(); ++i) view.shown.push_back(i);
    return view;
  }
  for (const std::string& name : table.summary) {
    const auto it = std::find_if(table.columns.begin(), table.columns.end(),
                                 [&](const Column& c) { return c.name == name; });
    if (it == table.columns.end())
      throw std::logic_error("output: summary column '" + name + "' is not a column");
    view.shown.push_back(static_cast<std::size_t>(it - table.columns.begin()));
  }
  return view;
}

/// Aligned columns: each cell is formatted twice (for the widths, then for the line) rather than
/// kept, so the text of the whole table is never held but once, as the output.
std::string render_aligned(const TableView& view) {
  const std::size_t n = view.shown.size();
  std::vector<std::size_t> width(n);
  for (std::size_t k = 0; k < n; ++k) width[k] = view.header(k).size();
  for (const auto& row : view.table.rows) {
    for (std::size_t k = 0; k < n; ++k)
      width[k] = std::max(width[k], std::max<std::size_t>(view.cell(row, k).size(), 1));
  }
  std::string out;
  auto append = [&](const std::vector<Value>* row) {
    std::string line;
    for (std::size_t k = 0; k < n; ++k) {
      const std::string text = row ? view.cell(*row, k) : view.header(k);
      const std::string cell = text.empty() && row ? "-" : text;
      const bool right = row && is_numeric_text(cell);
      line += (k ? "  " : "") +
              (right ? fmt::format("{:>{}}", cell, width[k]) : fmt::format("{:<{}}", cell, width[k]));
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + '\n';
  };
  if (n > 0) append(nullptr);
  for (const auto& row : view.table.rows) append(&row);
  return out;
}

/// Flattened scalar entries (groups as "group.name") for the one-row CSV and the table format.
void flatten(const std::vector<Entry>& entries, const std::string& prefix, std::vector<Entry>& out) {
  for (const Entry& e : entries) {
    if (e.value.kind() == Value::Kind::kTable) continue;
    if (e.value.kind() == Value::Kind::kGroup) {
      flatten(e.value.group().entries, prefix + e.name + ".", out);
      continue;
    }
    out.push_back({prefix + e.name, e.unit, e.value});
  }
}

const Table* first_table(const Document& document) {
  for (const Entry& e : document.entries) {
    if (e.value.kind() == Value::Kind::kTable) return &e.value.table();
  }
  return nullptr;
}

std::string render_csv(const Document& document) {
  if (const Table* table = first_table(document)) {
    std::string out = render_csv_table(*table);
    for (const Entry& e : document.entries) {
      if (e.value.kind() == Value::Kind::kTable && &e.value.table() != table && e.value.table().csv_block)
        out += "\n" + render_csv_table(e.value.table());
    }
    return out;
  }
  std::vector<Entry> flat;
  flatten(document.entries, "", flat);
  TextGrid grid;
  grid.rows.emplace_back();
  for (const Entry& e : flat) {
    if (e.value.kind() == Value::Kind::kNumberRows)
      throw std::logic_error("output: '" + e.name + "' has no CSV form");
    if (e.value.kind() == Value::Kind::kNumbers) {
      const Numbers& list = e.value.numbers();
      for (std::size_t i = 0; i < list.size(); ++i) {
        grid.header.push_back(fmt::format("{}_{}", e.name, i));
        grid.rows[0].push_back(std::isfinite(list[i]) ? full_number(list[i]) : "");
      }
      continue;
    }
    grid.header.push_back(e.name);
    grid.rows[0].push_back(scalar_text(e.value, true));
  }
  return render_csv_grid(grid);
}

std::string render_table(const Document& document) {
  std::string out = document.title.empty() ? "" : document.title + "\n";
  std::vector<Entry> flat;
  flatten(document.entries, "", flat);
  if (!flat.empty()) {
    // name, value and unit; a list of more than four numbers one element a line.
    std::vector<std::pair<std::string, std::string>> lines;
    for (const Entry& e : flat) {
      const std::string unit = e.unit.empty() || e.unit == "-" ? "" : " " + e.unit;
      if (e.value.kind() == Value::Kind::kNumbers && e.value.numbers().size() > 4) {
        const Numbers& list = e.value.numbers();
        for (std::size_t i = 0; i < list.size(); ++i)
          lines.emplace_back(fmt::format("{}[{}]", e.name, i), scalar_text(Value(list[i]), false) + unit);
        continue;
      }
      if (e.value.kind() == Value::Kind::kNumberRows && !e.value.number_rows().empty() &&
          e.value.number_rows().front().size() <= 2) {
        const NumberRows& rows = e.value.number_rows();
        for (std::size_t i = 0; i < rows.size(); ++i)
          lines.emplace_back(fmt::format("{}[{}]", e.name, i), scalar_text(Value(rows[i]), false) + unit);
        continue;
      }
      const std::string text = scalar_text(e.value, false);
      lines.emplace_back(e.name, (text.empty() ? "-" : text) + unit);
    }
    std::size_t width = 0;
    for (const auto& line : lines) width = std::max(width, line.first.size());
    out += out.empty() ? "" : "\n";
    for (const auto& [name, text] : lines) out += fmt::format("{:<{}}  {}\n", name, width, text);
  }
  for (const Entry& e : document.entries) {
    if (e.value.kind() == Value::Kind::kTable) {
      const Table& table = e.value.table();
      if (!table.show_in_table) continue;
      out += (out.empty() ? "" : "\n") + (flat.empty() ? "" : e.name + ":\n");
      out += render_aligned(readable(table, document.wide));
      if (!document.wide && !table.summary.empty() && table.summary.size() < table.columns.size())
        out += fmt::format("({} of {} columns; --wide for all, --format csv|json for full precision)\n",
                           table.summary.size(), table.columns.size());
    }
  }
  if (!document.notes.empty()) {
    out += "\n";
    for (const std::string& note : document.notes) out += note + "\n";
  }
  return out;
}

}  // namespace

const char* program_version() { return liftdyn::version(); }

std::string render(const Document& document, Format format) {
  NameCheck check;
  std::vector<Entry> top = {
      {"version", "", std::string()}, {"model", "", std::string()}, {"units", "", nullptr}};
  top.insert(top.end(), document.entries.begin(), document.entries.end());
  check_entries(top, "the document", check);
  switch (format) {
    case Format::kCsv: {
      std::string out = render_csv(document);
      std::vector<std::string> header;
      std::string line = out.substr(0, out.find('\n'));
      for (std::size_t start = 0;;) {
        const std::size_t comma = line.find(',', start);
        header.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      check.level(header, "the CSV header");
      return out;
    }
    case Format::kJson:
      return render_json(document, check.units());
    case Format::kTable:
    default:
      return render_table(document);
  }
}

}  // namespace liftdyn::cli
