#pragma once
/// \file length_profile.hpp
/// Rope length L(t) [m] of a trolley that hoists or lowers while it travels (paper 2, Sec. 3: "length
/// of rope is changing during the time of grab hoisting and lowering"; the paper's Eqs. (3)-(28) then
/// take L constant). Three kinds: constant, constant hoist speed L(t) = L0 + s t, and a table of
/// (t_i, L_i) interpolated linearly (held at the end values outside the table).

#include <vector>

namespace liftdyn::crane {

/// L(t), L'(t) and L''(t) of one manoeuvre, t >= 0 [s].
class LengthProfile {
 public:
  /// L(t) = L [m] > 0. Throws std::invalid_argument naming the value otherwise.
  static LengthProfile constant(double L);
  /// L(t) = L0 + speed t: L0 [m] > 0, speed [m/s] finite (< 0 hoists, > 0 lowers the load).
  static LengthProfile constant_speed(double L0, double speed);
  /// Linear interpolation of (t_i, L_i): at least 2 points, t strictly increasing and finite, every
  /// L_i finite and > 0. Throws std::invalid_argument naming the index and value otherwise.
  static LengthProfile table(std::vector<double> t, std::vector<double> L);

  double length(double t) const;        ///< L(t) [m].
  double rate(double t) const;          ///< L'(t) [m/s] (right derivative at table knots).
  double acceleration(double t) const;  ///< L''(t) [m/s^2]: 0 (piecewise linear between knots).
  /// Smallest L over [0, T] [m] (the profile is linear between knots, so at a knot or an end).
  double min_length(double T) const;
  /// True when the profile itself defines L on all of [0, T] [s]: a table starts at t <= 0 and ends at
  /// t >= T (outside it L would only be held at an end value); the other kinds always.
  bool covers(double T) const;
  /// First and last knot time of a table [s] (0 and 0 for the other kinds).
  double first_time() const { return t_.empty() ? 0.0 : t_.front(); }
  double last_time() const { return t_.empty() ? 0.0 : t_.back(); }
  /// True when L' = 0 everywhere.
  bool is_constant() const;
  double initial_length() const { return length(0.0); }

 private:
  LengthProfile() = default;
  std::vector<double> t_;  ///< Knot times [s] (empty for constant / constant speed).
  std::vector<double> L_;  ///< Knot lengths [m].
  double L0_ = 0.0;        ///< L(0) [m] of the constant and constant-speed kinds.
  double speed_ = 0.0;     ///< L' [m/s] of the constant-speed kind.
};

}  // namespace liftdyn::crane
