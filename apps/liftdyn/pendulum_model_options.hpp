#pragma once
/// \file pendulum_model_options.hpp
/// The pendulum options beyond paper 2's model: --nonlinear, --hoist-speed S, --length-profile FILE
/// (crane/sway_model.hpp), shared by `pendulum brake|accelerate|compare`, and the check that turns a
/// plan's numerical status into a message naming the flags.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/sway_model.hpp"

namespace liftdyn::cli {

struct SwayModelOptions {
  bool nonlinear = false;
  std::optional<double> hoist_speed;
  std::string length_profile;

  /// True when any of the three flags is given.
  bool any() const { return nonlinear || hoist_speed || !length_profile.empty(); }
};

void add_sway_model_options(CLI::App* sub, SwayModelOptions& options);

/// The model for rope length L [m] at t = 0 (--L); the profile file is read here. Throws
/// std::invalid_argument naming the flag and value (and the file's line).
crane::SwayModel make_sway_model(const SwayModelOptions& options, double L);

/// Throws std::invalid_argument naming the flags when the rope length reaches 0 within the
/// manoeuvre's duration T [s].
void check_rope_length(const SwayModelOptions& options, const crane::SwayModel& model, double T);

/// JSON object describing the model and the response of `m` on it.
nlohmann::json model_response_json(const SwayModelOptions& options, const crane::SwayModel& model,
                                   const crane::Manoeuvre& m);

/// The trajectory as CSV, columns t,psi,psi_dot,v,u,F_d.
std::string trajectory_csv(const std::vector<crane::MotionPoint>& points);

/// Throws std::invalid_argument naming --L and --V when a summary overflowed (extreme inputs).
void check_finite(const crane::ManoeuvreSummary& s, const crane::ManoeuvreRequest& request);

}  // namespace liftdyn::cli
