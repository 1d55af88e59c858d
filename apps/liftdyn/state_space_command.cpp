#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "liftdyn/shiplift/state_space.hpp"
#include "load_options.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct StateSpaceCommand {
  LiftOptions lift;
  double a = 0.0;
  std::vector<std::string> inputs = enum_name_list<LoadInput>();
  std::vector<std::string> outputs = enum_name_list<ResponseOutput>();
  std::string format;
};

void run(const StateSpaceCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const StateSpaceModel model =
      state_space(p, command.a, parse_enum_list<LoadInput>(command.inputs),
                  parse_enum_list<ResponseOutput>(command.outputs), command.lift.variant());
  Texts states, state_units, input_units, output_units;
  for (int i = 0; i < kNumStates; ++i) {
    states.push_back(state_name(i));
    state_units.emplace_back(state_unit(i));
  }
  for (LoadInput input : model.inputs) input_units.emplace_back(unit_of(input));
  for (ResponseOutput output : model.outputs) output_units.emplace_back(unit_of(output));

  Document d = std::move(lift.document);
  d.title =
      fmt::format("state-space form of {} at a = {} m: X' = A X + B u, y = C X + D u", p.name, command.a);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("states", "", states);
  d.add("state_units", "", state_units);
  d.add("inputs", "", command.inputs);
  d.add("input_units", "", input_units);
  d.add("outputs", "", command.outputs);
  d.add("output_units", "", output_units);
  d.add("A", "SI", number_rows(model.A));
  d.add("B", "SI", number_rows(model.B));
  d.add("C", "SI", number_rows(model.C));
  d.add("D", "SI", number_rows(model.D));
  d.notes = {
      "A, B, C, D row by row; the unit of entry (i, j) is the unit of row i's quantity over the unit of "
      "column j's (the *_units lists); docs/model.md derives every column of B and row of C"};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_state_space_command(CLI::App& app) {
  auto [sub, command] = add_command<StateSpaceCommand>(
      app, "state-space", "the forced model (A, B, C, D) with named loads and responses at one a", run);
  add_lift_options(sub, command->lift);
  add_distance_option(sub, command->a);
  sub->add_option("--inputs", command->inputs, "comma-separated loads (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(enum_name_list<LoadInput>()));
  add_response_outputs_option(sub, command->outputs);
  add_format_option(sub, command->format, {"json", "table"});
}

}  // namespace liftdyn::cli
