#pragma once
/// \file work_limits.hpp
/// Limits on work whose size the caller sets (grid points of a sweep, a root locus, a coefficient curve
/// or a robustness study; output samples of a simulation). Work over a limit is refused before any
/// memory is allocated, with the size it would have had, instead of failing in the allocator or
/// running for days (docs/reliability.md).

#include <cstdint>

namespace liftdyn::numerics {

/// Most points of a grid whose size the caller sets. Each point keeps about 0.2 to 1 kB of results
/// and their text, so the limit bounds one run to about 1 GB.
inline constexpr long kMaxGridPoints = 1'000'000;

/// Most output samples of one simulation (t_end / dt + 1). Each sample keeps one state vector
/// (120 bytes) and about 200 bytes of text.
inline constexpr long kMaxSimulationSamples = 1'000'000;

/// Default most samples of one sampling run (Monte Carlo samples of `uncertainty`, base rows of
/// `sobol`): 1e10, about 1900 core-seconds with the static criterion and 5e5 with the eigen one
/// (docs/scaling.md). Memory does not grow with the samples; the limit bounds the time, and the caller
/// may raise it (`--max-samples`).
inline constexpr std::uint64_t kDefaultMaxSamples = 10'000'000'000;

/// Throws std::invalid_argument("samples must be <= 10000000000 (the sample limit; --max-samples
/// raises it), got 1000000000000") when samples > limit.
void require_samples(std::uint64_t samples, std::uint64_t limit);

/// Throws std::invalid_argument("steps must be >= 2 and <= 1000000 (the grid-point limit), got
/// 2147483647") unless 2 <= steps <= kMaxGridPoints; `name` is the caller's name of the count.
void require_grid_points(const char* name, long steps);

/// Throws std::invalid_argument naming t_end, dt and the sample count the grid t_k = k dt <= t_end
/// would have when it exceeds kMaxSimulationSamples. Requires finite t_end >= 0 and dt > 0.
void require_simulation_samples(double t_end, double dt);

}  // namespace liftdyn::numerics
