#pragma once
// Internal: the bootstrap percentile shared by the Sobol and the moment intervals (src/numerics).

#include <cstddef>
#include <vector>

namespace liftdyn::detail {

/// The q-quantile (0 <= q <= 1) of non-empty ascending `sorted`, by linear interpolation between the
/// order statistics at q (n - 1).
inline double percentile(const std::vector<double>& sorted, double q) {
  const double x = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (x - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

}  // namespace liftdyn::detail
