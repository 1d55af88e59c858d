#include "liftdyn/numerics/work_limits.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/grid.hpp"

namespace liftdyn::numerics {

void require_grid_points(const char* name, long steps) {
  if (steps < 2 || steps > kMaxGridPoints) {
    throw std::invalid_argument(
        fmt::format("{} must be >= 2 and <= {} (the grid-point limit), got {}", name, kMaxGridPoints, steps));
  }
}

void require_simulation_samples(double t_end, double dt) {
  // time_grid_size() in double, so that t_end / dt = 1e302 is measured, not converted to an
  // overflowing integer.
  const double samples = std::floor(t_end / dt + kTimeGridSlack) + 1.0;
  if (!(samples <= static_cast<double>(kMaxSimulationSamples))) {
    throw std::invalid_argument(fmt::format(
        "t_end = {:g} s with dt = {:g} s would give {:.3g} output samples, more than the limit of {}; "
        "raise dt or lower t_end",
        t_end, dt, samples, kMaxSimulationSamples));
  }
}

void require_samples(std::uint64_t samples, std::uint64_t limit) {
  if (samples > limit) {
    throw std::invalid_argument(fmt::format(
        "samples must be <= {} (the sample limit; --max-samples raises it), got {}", limit, samples));
  }
}

}  // namespace liftdyn::numerics
