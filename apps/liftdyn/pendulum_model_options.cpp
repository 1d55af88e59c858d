#include "pendulum_model_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/io/length_profile_file.hpp"
#include "liftdyn/io/lift_data.hpp"
#include "output.hpp"

namespace liftdyn::cli {

using namespace liftdyn::crane;

crane::ManoeuvreRequest TrolleyOptions::request(crane::Task task, crane::Method method,
                                                std::optional<double> u_max) const {
  trolley.validate();
  crane::ManoeuvreRequest request;
  request.task = task;
  request.method = method;
  request.pendulum.L = L;
  request.V = V;
  request.u_max = u_max;
  return request;
}

void add_trolley_options(CLI::App* sub, TrolleyOptions& options) {
  sub->add_option("--L", options.L, "rope length L [m], > 0")->required();
  sub->add_option("--V", options.V, "stationary trolley speed V [m/s], >= 0")->required();
  sub->add_option("--m1", options.trolley.m1,
                  "mass of grab and cargo m1 [kg] (default 12500, paper 2 Sec. 3)");
  sub->add_option("--m2", options.trolley.m2, "mass of the trolley m2 [kg] (default 15000, paper 2 Sec. 3)");
}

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
  } else if (o.length_profile) {
    if (o.length_profile->empty()) throw std::invalid_argument("--length-profile: the file name is empty");
    model.length = read_length_profile(*o.length_profile);
  }
  return model;
}

void check_rope_length(const SwayModelOptions& o, const SwayModel& model, double T) {
  if (!model.length.covers(T)) {
    throw std::invalid_argument(fmt::format(
        "--length-profile {} covers t = {} .. {} s, not the whole manoeuvre t = 0 .. {} s (a profile is not "
        "extrapolated)",
        escape_for_message(*o.length_profile), model.length.first_time(), model.length.last_time(), T));
  }
  const double L_min = model.length.min_length(T);
  if (L_min > 0.0) return;
  if (o.hoist_speed)
    throw std::invalid_argument(fmt::format("--hoist-speed {} m/s shortens the rope to {} m within T = {} s",
                                            *o.hoist_speed, L_min, T));
  throw std::invalid_argument(fmt::format("--length-profile {}: the rope length reaches {} m within T = {} s",
                                          escape_for_message(*o.length_profile), L_min, T));
}

Group model_response_group(const SwayModelOptions& o, const SwayModel& model, const Manoeuvre& m) {
  Group group{{{"nonlinear", "", o.nonlinear},
               {"hoist_speed", "m/s", number(o.hoist_speed)},
               {"length_profile", "", o.length_profile ? Value(*o.length_profile) : Value()},
               {"L_end", "m", model.length.length(m.T)}}};
  for (Entry& e : field_entries(model_response(m, model))) group.entries.push_back(std::move(e));
  return group;
}

Document pendulum_document(const std::string& title) {
  Document d;
  d.model = "linear-pendulum";
  d.title = title;
  return d;
}

void add_trajectory(Document& d, const std::vector<MotionPoint>& points) {
  d.add_field_table("trajectory", points).show_in_table = false;
}

void check_finite(const ManoeuvreSummary& s, const ManoeuvreRequest& q) {
  if (!s.finite())
    throw std::invalid_argument(
        fmt::format("--L {} m with --V {} m/s is out of range: the manoeuvre's cost or peaks overflow",
                    q.pendulum.L, q.V));
}

}  // namespace liftdyn::cli
