#include "pendulum_model_options.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/time_optimal.hpp"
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
  o.spelling = OptionSpelling::kFlag;
  sub->add_flag("--nonlinear", o.nonlinear,
                "drive the full nonlinear pendulum (sin psi, cos psi); optimal is then solved on it");
  CLI::Option* speed = sub->add_option("--hoist-speed", o.hoist_speed,
                                       "rope length changes at S [m/s] during the manoeuvre (< 0 hoists)");
  CLI::Option* profile = sub->add_option("--length-profile", o.length_profile,
                                         "rope length L(t) from a file of rows t,L [s, m]");
  speed->excludes(profile);
  profile->excludes(speed);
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

}  // namespace liftdyn::cli
