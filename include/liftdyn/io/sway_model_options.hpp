#pragma once
/// \file sway_model_options.hpp
/// The options that choose the crane's plant beyond paper 2's linear, constant-length pendulum
/// (crane/sway_model.hpp): the full nonlinear pendulum, a rope hoisted at a constant speed, or a rope
/// length read from a profile file (length_profile_file.hpp). The program's --nonlinear, --hoist-speed S
/// and --length-profile FILE and the Python keywords nonlinear, hoist_speed and length_profile are these
/// options: both front ends check them, build the model and check its rope here, each naming the
/// options in its own spelling (enum_names.hpp).

#include <optional>
#include <string>

#include "liftdyn/crane/sway_model.hpp"
#include "liftdyn/enum_names.hpp"

namespace liftdyn {

/// Largest |hoist_speed| accepted [m/s]: far above any crane's hoist, small enough that the rope length
/// stays an ordinary number over any manoeuvre the planner accepts.
inline constexpr double kMaxHoistSpeed = 100.0;

struct SwayModelOptions {
  bool nonlinear = false;                              ///< Keep sin psi and cos psi in (S1).
  std::optional<double> hoist_speed;                   ///< dL/dt [m/s] during the manoeuvre; < 0 hoists.
  std::optional<std::string> length_profile;           ///< Path of a file of rows t,L [s, m].
  OptionSpelling spelling = OptionSpelling::kKeyword;  ///< How the messages name the options.

  /// True when any option is given (the plant is then not paper 2's).
  bool any() const { return nonlinear || hoist_speed || length_profile; }

  /// Throws std::invalid_argument naming the option and its value: hoist_speed and length_profile
  /// together, a hoist_speed that is not finite or above kMaxHoistSpeed in magnitude
  /// ("hoist_speed must be a finite speed of at most 100 m/s, got 1000"), an empty length_profile.
  void validate() const;

  /// The model whose rope is L [m] at t = 0 (validate(), then the profile file is read, its errors
  /// naming file and line); nothing when no option is given.
  std::optional<crane::SwayModel> model(double L) const;

  /// Throws std::invalid_argument naming the option when `model`'s rope length reaches 0 within the
  /// manoeuvre's duration T [s], or when a length profile does not cover [0, T] (it is not
  /// extrapolated). Nothing to check without a model.
  void check_rope(const std::optional<crane::SwayModel>& model, double T) const;
};

}  // namespace liftdyn
