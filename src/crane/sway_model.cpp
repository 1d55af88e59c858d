#include "liftdyn/crane/sway_model.hpp"

#include <algorithm>
#include <cmath>

namespace liftdyn::crane {

SwayModel SwayModel::linear(const Pendulum& pendulum) {
  pendulum.validate();
  SwayModel model;
  model.length = LengthProfile::constant(pendulum.L);
  model.g = pendulum.g;
  return model;
}

double sway_acceleration(const SwayModel& model, double t, double psi, double psi_dot, double u) {
  const double L = model.length.length(t);
  const double damping = 2.0 * model.length.rate(t) * psi_dot;
  if (!model.nonlinear) return -(model.g * psi + u + damping) / L;
  return -(model.g * std::sin(psi) + u * std::cos(psi) + damping) / L;
}

double sway_amplitude(const SwayModel& model, double t, double psi, double psi_dot) {
  const double L = model.length.length(t);
  if (!model.nonlinear) return std::hypot(psi, psi_dot * std::sqrt(L / model.g));
  const double c = std::cos(psi) - L * psi_dot * psi_dot / (2.0 * model.g);
  return c <= -1.0 ? kPi : std::acos(std::min(1.0, c));
}

double drive_force(const TrolleyData& trolley, const SwayModel& model, double t, const SwayState& x,
                   double u) {
  const double L = model.length.length(t);
  const double Ld = model.length.rate(t);
  const double Ldd = model.length.acceleration(t);
  const double psi = x[0];
  const double w = x[1];
  const double s = model.nonlinear ? std::sin(psi) : psi;
  const double c = model.nonlinear ? std::cos(psi) : 1.0;
  const double psi_ddot = sway_acceleration(model, t, psi, w, u);
  return (trolley.m1 + 2.0 * trolley.m_w + trolley.m2) * u +
         trolley.m1 * (Ldd * s + 2.0 * Ld * w * c + L * psi_ddot * c - L * w * w * s) +
         resistance_force(trolley, x[2], model.g);
}

}  // namespace liftdyn::crane
