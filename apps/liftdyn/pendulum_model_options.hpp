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
#include "liftdyn/io/sway_model_options.hpp"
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

/// The flags of SwayModelOptions (io/sway_model_options.hpp, which checks them and builds the model);
/// the options' messages then name the flags.
void add_sway_model_options(CLI::App* sub, SwayModelOptions& options);

/// The model and the response of `m` on it (the `sway_model` group of the pendulum documents).
Group model_response_group(const SwayModelOptions& options, const crane::SwayModel& model,
                           const crane::Manoeuvre& m);

/// A document of the pendulum model ("linear-pendulum": paper 2, Eq. 1 linearised) with its title.
Document pendulum_document(const std::string& title);

/// Adds the table `trajectory` (t, psi, psi_dot, v, u, F_d; CSV and JSON only) as the document's CSV.
void add_trajectory(Document& d, const std::vector<crane::MotionPoint>& points);

}  // namespace liftdyn::cli
