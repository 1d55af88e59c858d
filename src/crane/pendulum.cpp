#include "liftdyn/crane/pendulum.hpp"

#include <cmath>
#include <stdexcept>

#include "internal/argument_checks.hpp"

namespace liftdyn::crane {

void Pendulum::validate() const {
  detail::require_positive("L", L);
  detail::require_positive("g", g);
}

double Pendulum::omega() const { return std::sqrt(g / L); }

double Pendulum::period() const { return 2.0 * kPi * std::sqrt(L / g); }

VelocityChange velocity_change(Task task, double V) {
  detail::require_non_negative("V", V);
  return task == Task::kBrake ? VelocityChange{V, 0.0} : VelocityChange{0.0, V};
}

SwayState propagate_constant_acceleration(const Pendulum& pendulum, const SwayState& x0, double u, double t) {
  const double k = pendulum.omega();
  const double psi_eq = -u / pendulum.g;  // the particular solution -c/g of Eq. (15)
  const double c = std::cos(k * t);
  const double s = std::sin(k * t);
  const double A = x0[0] - psi_eq;
  const double B = x0[1] / k;
  return SwayState(A * c + B * s + psi_eq, k * (B * c - A * s), x0[2] + u * t);
}

double constant_acceleration_cost(const Pendulum& pendulum, const SwayState& x0, double u, double t) {
  // psi = A cos(kt) + B sin(kt) + q, psi' = k (B cos(kt) - A sin(kt)); the integrals of the products of
  // cos and sin over [0, t] in closed form.
  const double k = pendulum.omega();
  const double q = -u / pendulum.g;
  const double A = x0[0] - q;
  const double B = x0[1] / k;
  const double s2 = std::sin(2.0 * k * t) / (4.0 * k);
  const double i_cc = 0.5 * t + s2;
  const double i_ss = 0.5 * t - s2;
  const double i_cs = std::pow(std::sin(k * t), 2) / (2.0 * k);
  const double i_c = std::sin(k * t) / k;
  const double i_s = (1.0 - std::cos(k * t)) / k;
  const double psi2 =
      A * A * i_cc + B * B * i_ss + 2.0 * A * B * i_cs + 2.0 * q * (A * i_c + B * i_s) + q * q * t;
  const double psi_dot2 = k * k * (A * A * i_ss + B * B * i_cc - 2.0 * A * B * i_cs);
  return 0.5 * (psi2 + psi_dot2 + u * u * t);
}

double sway_amplitude(const Pendulum& pendulum, const SwayState& x) {
  return std::hypot(x[0], x[1] / pendulum.omega());
}

void TrolleyData::validate() const {
  detail::require_positive("m1", m1);
  detail::require_positive("m2", m2);
  detail::require_non_negative("m_w", m_w);
  detail::require_positive("r_w", r_w);
  detail::require_non_negative("d", d);
  detail::require_non_negative("mu", mu);
  detail::require_non_negative("f", f);
  detail::require_non_negative("beta", beta);
}

double motion_resistance(const TrolleyData& trolley, double g) {
  return g * (trolley.m1 + trolley.m2) * (2.0 * trolley.f + trolley.mu * trolley.d) * trolley.beta /
         (2.0 * trolley.r_w);
}

double resistance_force(const TrolleyData& trolley, double v, double g) {
  if (std::abs(v) <= kRestSpeed) return 0.0;
  return std::copysign(motion_resistance(trolley, g), v);
}

double drive_force(const TrolleyData& trolley, const Pendulum& pendulum, const SwayState& x, double u) {
  const double psi_ddot = -(pendulum.g / pendulum.L) * x[0] - u / pendulum.L;  // Eq. (3)
  return (trolley.m1 + 2.0 * trolley.m_w + trolley.m2) * u + trolley.m1 * pendulum.L * psi_ddot -
         trolley.m1 * pendulum.L * x[0] * x[1] * x[1] + resistance_force(trolley, x[2], pendulum.g);
}

}  // namespace liftdyn::crane
