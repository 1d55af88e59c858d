#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "liftdyn/io/load_record_file.hpp"
#include "liftdyn/shiplift/forced_response.hpp"
#include "load_options.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct ForcedResponseCommand {
  LiftOptions lift;
  double a = 0.0;
  std::string input;
  std::vector<std::string> outputs = enum_name_list<ResponseOutput>();
  std::string record;
  std::string format;
};

void run(const ForcedResponseCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const LoadInput input = parse_enum<LoadInput>(command.input);
  const std::vector<ResponseOutput> outputs = parse_enum_list<ResponseOutput>(command.outputs);
  const LoadRecord record = read_load_record(command.record);
  const StateSpaceModel model = state_space(p, command.a, {input}, outputs, command.lift.variant());
  const ForcedResponse r = forced_response(model, 0, record);

  Document d = std::move(lift.document);
  d.title = fmt::format("response of {} at a = {} m to the {} record {}", p.name, command.a, command.input,
                        command.record);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("input", "", command.input);
  d.add("input_unit", "", unit_of(input));
  d.add("record", "", command.record);
  d.add("samples", "", static_cast<std::int64_t>(r.t.size()));
  d.add("status", "", enum_name(r.summary.status));
  d.add("message", "", r.summary.message);
  Table& response = d.add_table("response");
  response.show_in_table = false;
  response.columns.push_back({"t", "s"});
  for (ResponseOutput output : outputs) response.columns.push_back({enum_name(output), unit_of(output)});
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    std::vector<Value> row;
    row.reserve(outputs.size() + 1);
    row.emplace_back(r.t[k]);
    for (Eigen::Index j = 0; j < r.y.cols(); ++j) row.emplace_back(r.y(static_cast<Eigen::Index>(k), j));
    response.add_row(std::move(row));
  }
  Table& peaks = d.add_table("peaks");
  peaks.csv_block = true;
  peaks.columns = {{"output", ""}, {"peak", ""}, {"peak_value", ""}, {"peak_time", "s"}, {"unit", ""}};
  for (std::size_t j = 0; j < outputs.size(); ++j) {
    const OutputPeak& peak = r.peaks[j];
    peaks.add_row({enum_name(outputs[j]), peak.peak, peak.value, peak.time, unit_of(outputs[j])});
  }
  d.notes = {
      "from rest at the first sample, the load linear between samples, each step exact (docs/model.md); "
      "the time histories are in the csv and json formats; peak = max |y| over the samples, peak_value = y "
      "there (with its sign), peak_time its first sample"};
  if (r.summary.failed())
    d.numerical_failure =
        fmt::format("forced response: {} (the output stops at the last finite sample)", r.summary.message);
  emit(d, parse_format(command.format));
}

}  // namespace

void register_forced_response_command(CLI::App& app) {
  auto [sub, command] = add_command<ForcedResponseCommand>(
      app, "forced-response", "time histories and peaks of the responses to one sampled load record", run);
  add_lift_options(sub, command->lift);
  add_distance_option(sub, command->a);
  add_load_input_option(sub, command->input);
  add_response_outputs_option(sub, command->outputs);
  sub->add_option("--record", command->record,
                  "t,value CSV of the load [s, input unit] (e.g. data/synthetic_accelerogram.csv)")
      ->required();
  add_format_option(sub, command->format, {"csv", "json", "table"});
}

}  // namespace liftdyn::cli
