#pragma once
/// \file pendulum_model_options.hpp
/// What the pendulum commands share: --L, --V, --m1, --m2, the options beyond paper 2's model
/// (--nonlinear, --hoist-speed S, --length-profile FILE, crane/sway_model.hpp) of
/// `pendulum brake|accelerate|compare`, and the trajectory table of `brake|accelerate` and
/// `time-optimal`.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/sway_model.hpp"
#include "output.hpp"

namespace liftdyn::cli {

/// --L, --V, --m1 and --m2: the pendulum and the trolley of every manoeuvre command.
struct TrolleyOptions {
  double L = 0.0;              ///< Rope length [m], > 0.
  double V = 0.0;              ///< Stationary trolley speed [m/s], >= 0.
  crane::TrolleyData trolley;  ///< Paper 2, Sec. 3 unless --m1 / --m2 override.

  /// The request of `method` for `task` with these L and V under the bound u_max [m/s^2] (none:
  /// unbounded); throws std::invalid_argument naming --m1 or --m2 for a bad trolley.
  crane::ManoeuvreRequest request(crane::Task task, crane::Method method, std::optional<double> u_max) const;
};

void add_trolley_options(CLI::App* sub, TrolleyOptions& options);

struct SwayModelOptions {
  bool nonlinear = false;
  std::optional<double> hoist_speed;
  std::optional<std::string> length_profile;  ///< Given: the path (an empty one is refused).

  /// True when any of the three flags is given.
  bool any() const { return nonlinear || hoist_speed || length_profile; }
};

void add_sway_model_options(CLI::App* sub, SwayModelOptions& options);

/// The model for rope length L [m] at t = 0 (--L); the profile file is read here. Throws
/// std::invalid_argument naming the flag and value (and the file's line).
crane::SwayModel make_sway_model(const SwayModelOptions& options, double L);

/// Throws std::invalid_argument naming the flags when the rope length reaches 0 within the
/// manoeuvre's duration T [s], or when a --length-profile does not cover [0, T] (it is not
/// extrapolated).
void check_rope_length(const SwayModelOptions& options, const crane::SwayModel& model, double T);

/// The model and the response of `m` on it (the `sway_model` group of the pendulum documents).
Group model_response_group(const SwayModelOptions& options, const crane::SwayModel& model,
                           const crane::Manoeuvre& m);

/// A document of the pendulum model ("linear-pendulum": paper 2, Eq. 1 linearised) with its title.
Document pendulum_document(const std::string& title);

/// Adds the table `trajectory` (t, psi, psi_dot, v, u, F_d; CSV and JSON only) as the document's CSV.
void add_trajectory(Document& d, const std::vector<crane::MotionPoint>& points);

/// Throws std::invalid_argument naming --L and --V when a summary overflowed (extreme inputs).
void check_finite(const crane::ManoeuvreSummary& s, const crane::ManoeuvreRequest& request);

}  // namespace liftdyn::cli
