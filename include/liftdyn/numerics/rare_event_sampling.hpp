#pragma once
/// \file rare_event_sampling.hpp
/// Sampling estimates of Pf = P(g(U) <= 0), U standard normal (form.hpp's StandardLimitState), with a
/// coefficient of variation and a 95 % interval:
///
/// - plain Monte Carlo: Pf = k / N, Clopper-Pearson interval (binomial.hpp), cov sqrt((1 - Pf) / (N Pf));
/// - importance sampling from the equal mixture h of N(u*_j, I) centred at the design points:
///   Pf = mean of 1[g <= 0] phi(u) / h(u), its standard error from the sample variance, the interval
///   Pf +- 1.96 se (the weights are bounded on a half-space beyond a design point, so the mean is
///   close to normal);
/// - subset simulation (Au & Beck 2001): N samples a level, thresholds at the p0 quantile of g
///   (p0 = 0.1), p0 N seeds each grown into a chain of 1 / p0 states by the modified (component-wise)
///   Metropolis algorithm with a unit normal proposal; Pf = p0^(m - 1) P_m, cov^2 = sum over levels of
///   (1 - P_i) / (N P_i) (1 + gamma_i), gamma_i from the correlation of the chains' indicators (their
///   Eq. 29), and the interval Pf exp(+-1.96 s) with s^2 = ln(1 + cov^2) (the estimate is a product).
///
/// A sample where g is NaN (the model has no value there) counts as failed: the conservative side.
///
/// Sample j's numbers are counter-based (counter_rng.hpp): a pure function of (seed, level, j), and
/// the sums are formed in blocks of consecutive samples fixed by N alone and combined in block order,
/// so every estimate is bit-identical for any number of threads. The same holds over processes
/// (WorkSharing, e.g. MPI ranks): each computes a contiguous range of the blocks (subset simulation:
/// of the level's samples and of its chains) and every process gets all of them in order before the
/// sums, so each process holds the same estimate, bit for bit. `target_cov` > 0 repeats Monte Carlo
/// and importance sampling in rounds of N further samples (subset simulation: doubles N) until the
/// cov is met or max_samples evaluations are spent.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/form.hpp"

namespace liftdyn::numerics {

/// How the work units of a run (blocks of samples, subset simulation's samples and chains) are spread
/// over processes: this process computes units range(count) = [first, end) (contiguous, in process
/// order, covering [0, count) over the processes), and all_gather(mine) returns every process's values
/// concatenated in process order, on every process (a collective: every process calls it the same
/// number of times). Empty functions: this process does all the work.
struct WorkSharing {
  std::function<std::pair<std::uint64_t, std::uint64_t>(std::uint64_t count)> range;
  std::function<std::vector<double>(const std::vector<double>& mine)> all_gather;
};

struct RareEventOptions {
  std::uint64_t samples = 0;      ///< N (Monte Carlo, importance) or samples a level (subset), >= 1.
  std::uint64_t seed = 0;         ///< Key of the counter-based generator.
  int threads = 0;                ///< 0 = all cores; the results do not depend on it.
  double target_cov = 0.0;        ///< 0: one round; > 0: rounds until cov <= target_cov.
  std::uint64_t max_samples = 0;  ///< Most evaluations with target_cov (0: 1000 N).
  double p0 = 0.1;                ///< Subset simulation's conditional probability, 1 / p0 an integer.
  int max_levels = 20;            ///< Subset simulation: Pf below p0^max_levels is not resolved.
  WorkSharing sharing;            ///< Processes sharing the work; the results do not depend on it.
  /// Throws std::invalid_argument naming the field (samples < 1, target_cov < 0 or not finite,
  /// p0 not 1 / integer in (0, 0.5], max_levels < 1, subset samples not a multiple of 1 / p0).
  void validate(bool subset) const;
};

/// "ok"; "below-resolution": no failing sample (Pf is not 0: `upper` bounds it where the method
/// can, Monte Carlo by Clopper-Pearson); "all-fail": every sample of the first level fails.
enum class SamplingStatus { kOk, kBelowResolution, kAllFail };

struct SamplingEstimate {
  std::optional<double> pf, cov, lower, upper;  ///< Empty where the method cannot give them.
  SamplingStatus status = SamplingStatus::kOk;
  std::uint64_t evaluations = 0;     ///< Calls of g (over all processes).
  std::uint64_t model_failures = 0;  ///< Calls where g was NaN (over all processes).
  std::uint64_t failures = 0;        ///< Failing samples (subset: at the last level).
  int levels = 0;                    ///< Subset simulation's levels (1 = plain Monte Carlo).
  std::vector<double> thresholds;    ///< Subset simulation's intermediate thresholds b_1 > b_2 > ... > 0.
};

SamplingEstimate monte_carlo(const StandardLimitState& g, const RareEventOptions& options);
/// `centres` the design points (at least one, each of g.dimension).
SamplingEstimate importance_sampling(const StandardLimitState& g,
                                     const std::vector<std::vector<double>>& centres,
                                     const RareEventOptions& options);
SamplingEstimate subset_simulation(const StandardLimitState& g, const RareEventOptions& options);

}  // namespace liftdyn::numerics

namespace liftdyn {

template <>
struct EnumNames<numerics::SamplingStatus> {
  static constexpr const char* kWhat = "sampling status";
  static constexpr std::array kEntries{
      std::pair{numerics::SamplingStatus::kOk, "ok"},
      std::pair{numerics::SamplingStatus::kBelowResolution, "below-resolution"},
      std::pair{numerics::SamplingStatus::kAllFail, "all-fail"}};
};

}  // namespace liftdyn
