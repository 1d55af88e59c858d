#pragma once
/// \file grid.hpp
/// Evenly spaced grids, defined once: the parameter grids of sweeps, loci and scans (both ends pinned)
/// and the output time grids of the integrators (t_k = k dt up to t_end).

#include <cmath>
#include <cstddef>

namespace liftdyn::numerics {

/// Point k of n >= 2 evenly spaced points from `from` to `to`: from + (to - from) k / (n - 1), with the
/// last point exactly `to` (the formula can miss it by an ulp). n = 1 gives `from`.
inline double grid_point(double from, double to, std::size_t k, std::size_t n) {
  if (k + 1 == n && n > 1) return to;
  return n > 1 ? from + (to - from) * static_cast<double>(k) / static_cast<double>(n - 1) : from;
}

/// Relative slack of the time grid: a grid point within kTimeGridSlack * dt of t_end counts as t_end,
/// so t_end = 500 s with dt = 0.1 s has its 5001 points although 5000 * 0.1 rounds above 500.
inline constexpr double kTimeGridSlack = 1e-9;

/// Number of time-grid points t_k = k dt, k = 0 .. n-1, with t_k <= t_end (kTimeGridSlack); dt > 0.
inline long time_grid_size(double t_end, double dt) {
  return static_cast<long>(std::floor(t_end / dt + kTimeGridSlack)) + 1;
}
/// Time-grid point t_k = k dt [s], snapped to t_end when within kTimeGridSlack * dt of it.
inline double time_grid_point(long k, double t_end, double dt) {
  const double t = static_cast<double>(k) * dt;
  return std::abs(t - t_end) <= kTimeGridSlack * dt ? t_end : t;
}

}  // namespace liftdyn::numerics
