/// `liftdyn lifts check FILE`: reads a lifts file as every command does and prints what the engine
/// reads from it (every numeric field with its unit, the published values, the source), or the one
/// error that makes the file unusable.

#include <fmt/format.h>

#include <cstdio>
#include <set>

#include "commands.hpp"
#include "liftdyn/io/lifts_check.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct LiftsCheckCommand {
  LiftsFileOptions lifts;
  std::string format;
};

void run_check(const LiftsCheckCommand& command) {
  const LiftTable lifts = command.lifts.load();
  Document d = command.lifts.document(lifts);
  d.title = fmt::format("{}: {} lift(s), every value as the engine reads it", lifts.file, lifts.lifts.size());
  d.add("lift_count", "", static_cast<std::int64_t>(lifts.lifts.size()));
  const std::set<std::string> published = published_keys(lifts);
  Table& table = d.add_table("lifts");
  table.columns = {{"name", ""}, {"line", ""}};
  for (const Column& c : field_columns<LiftParameters>()) table.columns.push_back(c);
  for (const std::string& key : published) table.columns.push_back({"pub_" + key, ""});
  table.columns.push_back({"source", ""});
  table.rows.reserve(lifts.lifts.size());
  for (const LiftRecord& r : lifts.lifts) {
    std::vector<Value> row{r.parameters.name, std::int64_t{r.line}};
    row.reserve(table.columns.size());
    for (Value& v : field_row(r.parameters)) row.push_back(std::move(v));
    for (const std::string& key : published) row.push_back(number(r.published_value(key)));
    row.push_back(r.source);
    table.add_row(std::move(row));
  }
  // A valid file can still describe a model no verdict can certify: all gammas 0 leave every mode
  // undamped (eigenvalues on the imaginary axis, stable_at_a0 unresolved).
  const Texts warnings = undamped_warnings(lifts, OptionSpelling::kFlag);
  d.add("warnings", "", warnings);
  d.notes = {
      "the file is valid: every command reads these values (an empty cell: an optional column left "
      "empty)"};
  for (const std::string& w : warnings) d.notes.push_back("warning: " + w);
  emit(d, parse_format(command.format));
  for (const std::string& w : warnings) std::fprintf(stderr, "liftdyn: warning: %s\n", w.c_str());
}

}  // namespace

void register_lifts_command(CLI::App& app) {
  CLI::App* lifts = app.add_subcommand("lifts", "lifts files: check one before using it");
  lifts->require_subcommand(1);
  auto [sub, check] = add_command<LiftsCheckCommand>(
      *lifts, "check",
      "validate a lifts file (data/lift_template.csv shows the columns) and print what the engine reads",
      run_check);
  sub->add_option("FILE", check->lifts.lifts_file, "the lifts file")->required();
  sub->add_option("--damping-ratio", check->lifts.damping_ratio,
                  "replace the gammas by modal damping of this ratio [-], >= 0 (as every lift command)")
      ->check(non_negative_finite());
  add_format_option(sub, check->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
