#include "output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "distributed.hpp"

namespace liftdyn::cli {

std::string render_csv(const TextTable& table) {
  std::string out;
  auto append_row = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool quote = cells[i].find_first_of(",\"\n") != std::string::npos;
      std::string cell = cells[i];
      if (quote) {
        std::string escaped;
        for (char c : cell) escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
        cell = "\"" + escaped + "\"";
      }
      out += (i ? "," : "") + cell;
    }
    out += '\n';
  };
  append_row(table.columns);
  for (const auto& row : table.rows) append_row(row);
  return out;
}

std::string render_table(const TextTable& table) {
  std::vector<std::size_t> width(table.columns.size());
  for (std::size_t i = 0; i < table.columns.size(); ++i) width[i] = table.columns[i].size();
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], row[i].size());
  }
  auto is_numeric = [](const std::string& s) {
    return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+');
  };
  std::string out;
  auto append_row = [&](const std::vector<std::string>& cells, bool header) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string cell = cells[i].empty() && !header ? "-" : cells[i];
      const bool right = !header && is_numeric(cell);
      out += (i ? "  " : "") +
             (right ? fmt::format("{:>{}}", cell, width[i]) : fmt::format("{:<{}}", cell, width[i]));
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  };
  append_row(table.columns, true);
  for (const auto& row : table.rows) append_row(row, false);
  return out;
}

std::string format_number(double value) {
  if (!std::isfinite(value)) return "";
  return fmt::format("{:.10g}", value);
}

std::string format_number(const std::optional<double>& value) { return value ? format_number(*value) : ""; }

nlohmann::json json_number(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

void emit(const std::string& text) {
  if (!is_root_process()) return;  // under mpirun rank 0 prints
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace liftdyn::cli
