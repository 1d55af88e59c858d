#include <fmt/format.h>

#include <string>
#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/frequency_response.hpp"
#include "load_options.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct FrequencyResponseCommand {
  LiftOptions lift;
  double a = 0.0;
  std::string input, output;
  double from = 0.0, to = 0.0;
  int steps = 0;
  std::string format;
};

void run(const FrequencyResponseCommand& command) {
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const LoadInput input = parse_enum<LoadInput>(command.input);
  const ResponseOutput output = parse_enum<ResponseOutput>(command.output);
  const StateSpaceModel model = state_space(p, command.a, {input}, {output}, command.lift.variant());
  const FrequencyResponse r = frequency_response(model, 0, 0, command.from, command.to, command.steps);
  const std::string gain_unit = fmt::format("{}/({})", unit_of(output), unit_of(input));

  Document d = std::move(lift.document);
  d.title = fmt::format("frequency response of {} to {} of {} at a = {} m", command.output, command.input,
                        p.name, command.a);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("input", "", command.input);
  d.add("output", "", command.output);
  d.add("peak_omega", "rad/s", r.peak_omega);
  d.add("peak_magnitude", gain_unit, number(r.peak_magnitude));
  d.add("hinf_norm", gain_unit, number(r.hinf.norm));
  d.add("hinf_omega", "rad/s", number(r.hinf.status == HinfStatus::kUnstable ? std::nan("") : r.hinf.omega));
  d.add("hinf_status", "", enum_name(r.hinf.status));
  d.add("hinf_message", "", r.hinf.message);
  Table& table = d.add_table("response");
  table.columns = {{"omega", "rad/s"}, {"magnitude", gain_unit}, {"phase", "rad"}};
  for (std::size_t k = 0; k < r.omega.size(); ++k)
    table.add_row({r.omega[k], number(r.magnitude[k]), number(r.phase[k])});
  d.notes = {
      "peak_*: the grid's largest magnitude; hinf_*: sup over every frequency (Hamiltonian bisection, "
      "docs/model.md); phase: arg H in (-pi, pi]"};
  emit(d, parse_format(command.format));
}

}  // namespace

void register_frequency_response_command(CLI::App& app) {
  auto [sub, command] = add_command<FrequencyResponseCommand>(
      app, "frequency-response",
      "magnitude and phase of one load-to-response pair, its peak and H-infinity norm", run);
  add_lift_options(sub, command->lift);
  add_distance_option(sub, command->a);
  add_load_input_option(sub, command->input);
  sub->add_option("--output", command->output, "the response (state-space's output names)")
      ->required()
      ->check(CLI::IsMember(enum_name_list<ResponseOutput>()));
  sub->add_option("--from", command->from, "first omega [rad/s], >= 0")
      ->required()
      ->check(non_negative_finite());
  sub->add_option("--to", command->to, "last omega [rad/s], > from")->required()->check(positive_finite());
  sub->add_option("--steps", command->steps, "number of frequencies, >= 2")
      ->required()
      ->check(integer_at_least(2));
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
