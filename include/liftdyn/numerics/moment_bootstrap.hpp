#pragma once
/// \file moment_bootstrap.hpp
/// 95 % intervals of the mean and the standard deviation of a sample kept as block sums, by the
/// studentized (bootstrap-t) block bootstrap (Efron & Tibshirani 1993, Sec. 12.5; Davison & Hinkley
/// 1997, Sec. 5.2.1). Blocks are independent (each holds its own consecutive samples), so drawing
/// blocks with replacement is a bootstrap of the sample; with one value per block it is the ordinary
/// one. Each replicate r draws nb blocks, block floor(u nb) for draw d, u = u(seed, r nb + d, stream)
/// of the counter-based generator: a pure function of the block sums, the same on any thread or rank.
///
/// Pivots: mean: T = (m - mu) / (s / sqrt n); sd: T = (ln s - ln sigma) / se, se = sqrt((kappa - (n - 3)
/// / (n - 1)) / n) / 2 with kappa = m4 / m2^2 the sample kurtosis (the large-sample variance of s^2,
/// (mu4 - sigma^4 (n - 3) / (n - 1)) / n, on the log scale). The interval inverts the replicates'
/// 2.5 % and 97.5 % points of T: unlike the normal-theory interval of s it carries the sample's own
/// kurtosis, which heavy tails make large. No interval from n values bounds a variance (or mean) that
/// events rarer than 1/n carry (Bahadur & Savage 1956): the coverage is asymptotic, measured in
/// tests/shiplift/uncertainty_coverage_test.cpp and docs/uncertainty.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/numerics/counter_rng.hpp"

namespace liftdyn::numerics {

/// Count and power sums of d = x - reference over one block (the reference keeps the sums small).
struct MomentSums {
  double count = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
  void add(double d);
  void add(const MomentSums& o);
};

struct MomentEstimate {
  std::optional<double> value, lower, upper;
};

struct MomentIntervals {
  MomentEstimate mean, sd;  ///< Values in the units of x; sd with divisor n - 1.
  std::string status;       ///< "ok", or why the intervals are empty.
};

/// Fewest values for the intervals (a bootstrap of fewer has too few distinct replicates).
inline constexpr double kMinimumBootstrapValues = 20.0;

/// Point estimates from the sums of all blocks (mean from 1 value, sd from 2) and the studentized
/// block-bootstrap intervals from `replicates` >= 100 replicates; the intervals are empty (status says
/// why) below kMinimumBootstrapValues values or when every value is equal.
MomentIntervals moment_intervals(const std::vector<MomentSums>& blocks, double reference,
                                 const CounterRng& rng, std::uint32_t stream, int replicates);

}  // namespace liftdyn::numerics
