#include <fmt/format.h>

#include "commands.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "options.hpp"
#include "output.hpp"

namespace liftdyn::cli {
namespace {

struct StabilityCommand {
  LiftOptions lift;
  double a = 0.0;
  bool undamped = false;
  std::string format;
};

void run(const StabilityCommand& command) {
  const LiftRecord record = command.lift.load_lift();
  const LiftParameters p = command.undamped ? record.parameters.undamped() : record.parameters;
  const SecondOrderSystem system = assemble_second_order(p, command.a, command.lift.variant());
  const StateMatrix A = state_matrix(system);
  const StabilityReport report = analyze_stability(A);
  const std::vector<Mode> modes = modal_table(A, system.M.diagonal());

  if (command.format == "json") {
    nlohmann::json eig = nlohmann::json::array();
    for (int i = 0; i < kNumStates; ++i)
      eig.push_back({report.eigenvalues(i).real(), report.eigenvalues(i).imag()});
    nlohmann::json coefficients = nlohmann::json::array();
    for (int i = 0; i <= kPolynomialDegree; ++i) coefficients.push_back(report.coefficients(i));
    nlohmann::json hurwitz = nlohmann::json::array();
    for (int k = 0; k < kPolynomialDegree - 1; ++k) {
      const ScaledValue& d = report.hurwitz.delta[k];
      hurwitz.push_back({{"k", k + 1},
                         {"sign", d.sign},
                         {"log10_abs", d.sign == 0 ? nlohmann::json(nullptr) : nlohmann::json(d.log10_abs)},
                         {"value", json_number(d.value())},
                         {"relative_uncertainty", json_number(report.hurwitz.relative_uncertainty[k])}});
    }
    nlohmann::json mode_rows = nlohmann::json::array();
    for (const Mode& m : modes) {
      mode_rows.push_back({{"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                           {"natural_frequency", m.natural_frequency},
                           {"damping_ratio", m.damping_ratio},
                           {"dominant_dof", enum_name(m.dominant_dof)}});
    }
    nlohmann::json matrix = nlohmann::json::array();
    for (int i = 0; i < kNumStates; ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (int j = 0; j < kNumStates; ++j) row.push_back(A(i, j));
      matrix.push_back(row);
    }
    const nlohmann::json out = {{"lift", p.name},
                                {"a", command.a},
                                {"model", command.lift.model},
                                {"damped", !command.undamped},
                                {"eigenvalues", eig},
                                {"spectral_abscissa", report.spectral_abscissa},
                                {"coefficients", coefficients},
                                {"b14_determinant_mismatch", report.b14_determinant_mismatch},
                                {"sign_changes", report.sign_changes},
                                {"hurwitz_positive", report.hurwitz.all_positive},
                                {"hurwitz_determinants", hurwitz},
                                {"verdict", enum_name(report.verdict)},
                                {"hurwitz_verdict", enum_name(report.hurwitz_verdict)},
                                {"verdicts_agree", report.verdicts_agree},
                                {"modes", mode_rows},
                                {"state_matrix", matrix}};
    emit(out.dump(2) + "\n");
    return;
  }
  std::string text = fmt::format("lift {} at a = {} m, model {}, {}\n\n", p.name, format_number(command.a),
                                 command.lift.model, command.undamped ? "undamped" : "damped");
  TextTable mode_table;
  mode_table.columns = {"mode", "re [1/s]", "im [1/s]", "omega_n [rad/s]", "zeta [-]", "dominant"};
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    mode_table.rows.push_back({std::to_string(i + 1), format_number(m.eigenvalue.real()),
                               format_number(m.eigenvalue.imag()), format_number(m.natural_frequency),
                               format_number(m.damping_ratio), enum_name(m.dominant_dof)});
  }
  text += render_table(mode_table);
  text +=
      fmt::format("\nspectral abscissa max Re(lambda) = {} 1/s\n", format_number(report.spectral_abscissa));
  TextTable poly;
  poly.columns = {"i", "b_i", "Delta_i (sign)", "log10|Delta_i|"};
  for (int i = 0; i <= kPolynomialDegree; ++i) {
    std::string sign, magnitude;
    if (i >= 1 && i <= kPolynomialDegree - 1) {
      const ScaledValue& d = report.hurwitz.delta[i - 1];
      sign = d.sign > 0 ? "+" : (d.sign < 0 ? "-" : "0");
      magnitude = d.sign == 0 ? "" : fmt::format("{:.3f}", d.log10_abs);
    }
    poly.rows.push_back({std::to_string(i), format_number(report.coefficients(i)), sign, magnitude});
  }
  text += "\n" + render_table(poly);
  text += fmt::format(
      "\nDescartes sign changes: {}\nall Hurwitz determinants > 0: {}\nb14 vs det(-A): relative mismatch "
      "{:.2e}\n"
      "verdict: {} (eigenvalues); Routh-Hurwitz: {}{}\n",
      report.sign_changes, report.hurwitz.all_positive ? "yes" : "no", report.b14_determinant_mismatch,
      enum_name(report.verdict), enum_name(report.hurwitz_verdict),
      report.verdicts_agree ? "" : "  (DISAGREE: the eigenvalue verdict is reported)");
  emit(text);
}

}  // namespace

void register_stability_command(CLI::App& app) {
  auto command = std::make_shared<StabilityCommand>();
  CLI::App* sub =
      app.add_subcommand("stability", "eigenvalues, characteristic polynomial and Hurwitz test at one a");
  add_lift_options(sub, command->lift);
  sub->add_option("--a", command->a, "distance of the lifting points a [m], > 0")
      ->required()
      ->check(positive_finite());
  sub->add_flag("--undamped", command->undamped, "set gamma1 = gamma2 = gamma3 = 0");
  add_format_option(sub, command->format, {"table", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
