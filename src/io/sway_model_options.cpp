#include "liftdyn/io/sway_model_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/io/length_profile_file.hpp"
#include "liftdyn/io/lift_data.hpp"

namespace liftdyn {

void SwayModelOptions::validate() const {
  const std::string speed = option_name("hoist_speed", spelling);
  const std::string profile = option_name("length_profile", spelling);
  if (hoist_speed && length_profile)
    throw std::invalid_argument(fmt::format("{} and {} exclude each other", speed, profile));
  if (hoist_speed && !(std::isfinite(*hoist_speed) && std::abs(*hoist_speed) <= kMaxHoistSpeed))
    throw std::invalid_argument(fmt::format("{} must be a finite speed of at most {} m/s, got {}", speed,
                                            kMaxHoistSpeed, *hoist_speed));
  if (length_profile && length_profile->empty())
    throw std::invalid_argument(fmt::format("{}: the file name is empty", profile));
}

std::optional<crane::SwayModel> SwayModelOptions::model(double L) const {
  validate();
  if (!any()) return std::nullopt;
  crane::SwayModel model = crane::SwayModel::linear(crane::Pendulum{L});
  model.nonlinear = nonlinear;
  if (hoist_speed) model.length = crane::LengthProfile::constant_speed(L, *hoist_speed);
  if (length_profile) model.length = read_length_profile(*length_profile);
  return model;
}

void SwayModelOptions::check_rope(const std::optional<crane::SwayModel>& model, double T) const {
  if (!model) return;
  const std::string profile = option_name("length_profile", spelling);
  if (!model->length.covers(T)) {
    throw std::invalid_argument(fmt::format(
        "{} {} covers t = {} .. {} s, not the whole manoeuvre t = 0 .. {} s (a profile is not extrapolated)",
        profile, escape_for_message(length_profile.value_or("")), model->length.first_time(),
        model->length.last_time(), T));
  }
  const double L_min = model->length.min_length(T);
  if (L_min > 0.0) return;
  if (hoist_speed)
    throw std::invalid_argument(fmt::format("{} {} m/s shortens the rope to {} m within T = {} s",
                                            option_name("hoist_speed", spelling), *hoist_speed, L_min, T));
  throw std::invalid_argument(fmt::format("{} {}: the rope length reaches {} m within T = {} s", profile,
                                          escape_for_message(length_profile.value_or("")), L_min, T));
}

}  // namespace liftdyn
