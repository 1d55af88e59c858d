#include "pendulum_model_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/io/length_profile_file.hpp"
#include "output.hpp"

namespace liftdyn::cli {

using namespace liftdyn::crane;

void add_sway_model_options(CLI::App* sub, SwayModelOptions& o) {
  sub->add_flag("--nonlinear", o.nonlinear,
                "drive the full nonlinear pendulum (sin psi, cos psi); optimal is then solved on it");
  CLI::Option* speed = sub->add_option("--hoist-speed", o.hoist_speed,
                                       "rope length changes at S [m/s] during the manoeuvre (< 0 hoists)");
  CLI::Option* profile = sub->add_option("--length-profile", o.length_profile,
                                         "rope length L(t) from a file of rows t,L [s, m]");
  speed->excludes(profile);
  profile->excludes(speed);
}

SwayModel make_sway_model(const SwayModelOptions& o, double L) {
  SwayModel model = SwayModel::linear(Pendulum{L});
  model.nonlinear = o.nonlinear;
  if (o.hoist_speed) {
    if (!std::isfinite(*o.hoist_speed) || std::abs(*o.hoist_speed) > 100.0)
      throw std::invalid_argument(
          fmt::format("--hoist-speed must be a finite speed of at most 100 m/s, got {}", *o.hoist_speed));
    model.length = LengthProfile::constant_speed(L, *o.hoist_speed);
  } else if (!o.length_profile.empty()) {
    model.length = read_length_profile(o.length_profile);
  }
  return model;
}

void check_rope_length(const SwayModelOptions& o, const SwayModel& model, double T) {
  const double L_min = model.length.min_length(T);
  if (L_min > 0.0) return;
  if (o.hoist_speed)
    throw std::invalid_argument(fmt::format("--hoist-speed {} m/s shortens the rope to {} m within T = {} s",
                                            *o.hoist_speed, L_min, T));
  throw std::invalid_argument(fmt::format("--length-profile {}: the rope length reaches {} m within T = {} s",
                                          o.length_profile, L_min, T));
}

nlohmann::json model_response_json(const SwayModelOptions& o, const SwayModel& model, const Manoeuvre& m) {
  const ModelResponse r = model_response(m, model);
  return {{"nonlinear", o.nonlinear},
          {"hoist_speed", json_number(o.hoist_speed)},
          {"length_profile", o.length_profile.empty() ? nlohmann::json() : nlohmann::json(o.length_profile)},
          {"L_end", model.length.length(m.T)},
          {"status", enum_name(r.status)},
          {"residual", r.residual},
          {"psi_max", r.psi_max},
          {"terminal_psi", r.terminal[0]},
          {"terminal_psi_dot", r.terminal[1]},
          {"terminal_v", r.terminal[2]}};
}

std::string trajectory_csv(const std::vector<MotionPoint>& points) {
  TextTable table{{"t", "psi", "psi_dot", "v", "u", "F_d"}, {}};
  for (const MotionPoint& q : points)
    table.rows.push_back({format_number(q.t), format_number(q.psi), format_number(q.psi_dot),
                          format_number(q.v), format_number(q.u), format_number(q.F_d)});
  return render_csv(table);
}

void check_finite(const ManoeuvreSummary& s, const ManoeuvreRequest& q) {
  if (!s.finite())
    throw std::invalid_argument(
        fmt::format("--L {} m with --V {} m/s is out of range: the manoeuvre's cost or peaks overflow",
                    q.pendulum.L, q.V));
}

}  // namespace liftdyn::cli
