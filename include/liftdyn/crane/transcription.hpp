#pragma once
/// \file transcription.hpp
/// Direct transcription of the bounded optimal damping problem (paper 2, cost (8), Eqs. (5), (6) / (7),
/// |u| <= u_max) for the linear constant-length pendulum, solved by NLopt's SLSQP: an independent check
/// of the shooting solution of optimal_control.hpp.
///
/// u is piecewise constant on N equal intervals of h = T / N. Over each interval the sway is exact
/// (Eqs. 15-16) and so is its cost (pendulum.hpp constant_acceleration_cost()), so the discrete
/// problem is the quadratic programme min u^T H u subject to psi(T) = psi'(T) = 0, h sum u = dv and
/// |u_i| <= u_max, with H assembled exactly. Its optimum exceeds the continuous one by O(h^2); the
/// solver runs N and 2 N and extrapolates (Richardson, (4 J_2N - J_N) / 3).

#include <vector>

#include "liftdyn/crane/pendulum.hpp"

namespace liftdyn::crane {

/// Outcome and values of the transcription.
struct Transcription {
  bool solved = false;         ///< NLopt reported success for both N and 2 N and the constraints hold.
  int nlopt_result = 0;        ///< NLopt's return code of the 2 N run (> 0: success).
  double cost_coarse = 0.0;    ///< J_N [-].
  double cost_fine = 0.0;      ///< J_2N [-].
  double cost = 0.0;           ///< (4 J_2N - J_N) / 3 [-].
  double max_violation = 0.0;  ///< Largest |terminal condition| of the 2 N solution [rad, rad/s, m/s].
  std::vector<double> u;       ///< The 2 N controls [m/s^2].
};

/// Transcribes and solves with N intervals (and 2 N), N >= 4; u_max [m/s^2] > 0 or infinity (no
/// bound). Throws std::invalid_argument naming the value for a bad pendulum, V, T, u_max or N.
Transcription transcribe_optimal(const Pendulum& pendulum, Task task, double V, double T, double u_max,
                                 int N);

}  // namespace liftdyn::crane
