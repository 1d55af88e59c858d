#include <fmt/format.h>

#include <optional>
#include <string>
#include <utility>

#include "commands.hpp"
#include "liftdyn/shiplift/random_response.hpp"
#include "load_options.hpp"
#include "options.hpp"

namespace liftdyn::cli {
namespace {

struct RandomResponseCommand {
  LiftOptions lift;
  double a = 0.0;
  std::string input;
  std::string spectrum;
  double S0 = 0.0;
  std::optional<double> omega_g, zeta_g, omega_f, zeta_f, duration;
  std::string format;
};

/// The spectrum of the command line: the filter parameters its kind needs, and no other.
GroundSpectrum spectrum_of(const RandomResponseCommand& c) {
  GroundSpectrum s;
  s.kind = parse_enum<SpectrumKind>(c.spectrum);
  s.S0 = c.S0;
  const bool filtered = s.kind != SpectrumKind::kWhite, high_pass = s.kind == SpectrumKind::kCloughPenzien;
  const auto take = [&](const std::optional<double>& value, const char* flag, bool needed, double& field) {
    if (needed && !value)
      throw CommandFailure(fmt::format("--spectrum {} needs {}", c.spectrum, flag), kExitUsage);
    if (!needed && value)
      throw CommandFailure(fmt::format("{} does not apply to --spectrum {}", flag, c.spectrum), kExitUsage);
    if (value) field = *value;
  };
  take(c.omega_g, "--omega-g", filtered, s.omega_g);
  take(c.zeta_g, "--zeta-g", filtered, s.zeta_g);
  take(c.omega_f, "--omega-f", high_pass, s.omega_f);
  take(c.zeta_f, "--zeta-f", high_pass, s.zeta_f);
  return s;
}

void run(const RandomResponseCommand& command) {
  const GroundSpectrum spectrum = spectrum_of(command);
  ChosenLift lift = command.lift.load_lift();
  const LiftParameters& p = lift.record.parameters;
  const LoadInput input = parse_enum<LoadInput>(command.input);
  const std::vector<ResponseOutput> outputs = every_response_output();
  const StateSpaceModel model = state_space(p, command.a, {input}, outputs, command.lift.variant());
  const RandomResponse r = random_response(model, 0, spectrum, command.duration);

  Document d = std::move(lift.document);
  d.title = fmt::format("stationary response of {} at a = {} m to {} {}", p.name, command.a, command.spectrum,
                        command.input);
  d.add("lift", "", p.name);
  d.add("a", "m", command.a);
  d.add("input", "", command.input);
  d.add("spectrum", "", command.spectrum);
  d.add("S0", fmt::format("({})^2 s/rad", unit_of(input)), spectrum.S0);
  if (command.omega_g) d.add("omega_g", "rad/s", spectrum.omega_g);
  if (command.zeta_g) d.add("zeta_g", "-", spectrum.zeta_g);
  if (command.omega_f) d.add("omega_f", "rad/s", spectrum.omega_f);
  if (command.zeta_f) d.add("zeta_f", "-", spectrum.zeta_f);
  d.add("duration", "s", number(command.duration));
  d.add("status", "", enum_name(r.status));
  d.add("message", "", r.message);
  Table& table = d.add_table("outputs");
  table.columns = {{"output", ""},
                   {"rms", ""},
                   {"unit", ""},
                   {"rms_rate", ""},
                   {"upcrossing_rate", "1/s"},
                   {"peak_factor", "-"},
                   {"expected_peak", ""},
                   {"status", ""},
                   {"message", ""}};
  table.summary = {"output", "rms", "unit", "upcrossing_rate", "expected_peak", "status"};
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const OutputStatistics& o = r.outputs[k];
    table.add_row({enum_name(outputs[k]), number(o.rms), unit_of(outputs[k]), number(o.rms_rate),
                   number(o.upcrossing_rate), number(o.peak_factor), number(o.expected_peak),
                   enum_name(o.status), o.message});
  }
  d.notes = {
      "rms exactly from the Lyapunov equation of the lift and the spectrum's filter (docs/model.md); "
      "rms_rate in the output's unit per s; expected_peak = peak_factor x rms, Davenport's factor over "
      "the --duration (empty without it)"};
  if (r.status == RandomResponseStatus::kUnstable) d.numerical_failure = "random response: " + r.message;
  emit(d, parse_format(command.format));
}

}  // namespace

void register_random_response_command(CLI::App& app) {
  auto [sub, command] =
      add_command<RandomResponseCommand>(app, "random-response",
                                         "stationary rms (and expected peaks) of every response under a "
                                         "white, Kanai-Tajimi or Clough-Penzien load",
                                         run);
  add_lift_options(sub, command->lift);
  add_distance_option(sub, command->a);
  add_load_input_option(sub, command->input);
  sub->add_option("--spectrum", command->spectrum, "white, kanai-tajimi or clough-penzien")
      ->required()
      ->check(CLI::IsMember(enum_name_list<SpectrumKind>()));
  sub->add_option("--S0", command->S0,
                  "two-sided power spectral density of the white noise [input unit^2 s/rad], >= 0")
      ->required()
      ->check(non_negative_finite());
  sub->add_option("--omega-g", command->omega_g, "Kanai-Tajimi soil frequency [rad/s], > 0")
      ->check(positive_finite());
  sub->add_option("--zeta-g", command->zeta_g, "Kanai-Tajimi soil damping ratio [-], > 0")
      ->check(positive_finite());
  sub->add_option("--omega-f", command->omega_f, "Clough-Penzien filter frequency [rad/s], > 0")
      ->check(positive_finite());
  sub->add_option("--zeta-f", command->zeta_f, "Clough-Penzien filter damping ratio [-], > 0")
      ->check(positive_finite());
  sub->add_option("--duration", command->duration,
                  "duration of the strong motion [s], > 0: adds Davenport's expected peak")
      ->check(positive_finite());
  add_format_option(sub, command->format, {"csv", "json", "table"});
}

}  // namespace liftdyn::cli
