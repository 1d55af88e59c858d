#pragma once
/// \file sobol.hpp
/// First-order and total Sobol indices by Saltelli sampling (Saltelli et al. 2010, "Variance based
/// sensitivity analysis of model output", Comput. Phys. Commun. 181, Table 2): matrices A and B of N
/// rows of k uniforms (row j of A is u(seed, j, 0..k-1), of B u(seed, j, k..2k-1), counter_rng.hpp),
/// and A_B^(i), A with column i from B. With V the variance of f over the 2N rows of A and B:
///
///   S_i  = (1/N) sum_j f(B)_j (f(A_B^(i))_j - f(A)_j) / V                  (Saltelli 2010, Eq. b)
///   ST_i = (1/2N) sum_j (f(A)_j - f(A_B^(i))_j)^2 / V                       (Jansen 1999, Eq. f)
///
/// The N rows are cut into sobol_block_count(N) blocks fixed by N alone; each block keeps its sums, so
/// blocks may be computed anywhere (threads, ranks) and the result is the same bit for bit.
///
/// 95 % intervals: studentized (bootstrap-t) block bootstrap (Efron & Tibshirani 1993, Sec. 12.5;
/// blocks are independent and identically sized to within one row, so drawing blocks with
/// replacement is a bootstrap of the rows), resampled with the same counter generator. Each index is
/// a ratio of block sums; its standard error is the delta-method one, sqrt(sum_b L_b^2) over the
/// blocks' influences L_b (sobol.cpp), in the sample and in every replicate, and the interval inverts
/// the replicates' 2.5 % and 97.5 % points of t = (theta* - theta) / se*. The central-limit behaviour
/// this rests on needs rows enough for the tails of the L_b: an index whose L_b have a Pareto tail
/// shape above 1 - 1/log10(blocks) (pareto_tail.hpp, Vehtari et al. 2024) gets no interval and a
/// status that says so, as does one from fewer than kMinimumParetoValues (21) blocks (too few for the tail
/// fit). Coverage measured in tests/shiplift/uncertainty_coverage_test.cpp and docs/uncertainty.md.

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/progress.hpp"

namespace liftdyn::numerics {

/// The model as a function of k uniforms in (0, 1): it maps them to its inputs itself. Returns false
/// when it has no value there (the whole row j is then excluded and counted).
using SobolModel = std::function<bool(const std::vector<double>& u, double& value)>;

struct SobolPlan {
  std::uint64_t samples = 0;  ///< N base rows, >= 2.
  int dimensions = 0;         ///< k >= 1.
  std::uint64_t seed = 0;
  int bootstrap = 1000;    ///< Bootstrap replicates, >= 10.
  double reference = 0.0;  ///< Subtracted from f before summing (e.g. f at the nominal point).
  /// Absolute accuracy of f: a standard deviation of f below 10 x resolution is rounding or solver
  /// noise, not variance of the model, and gives no indices.
  double resolution = 0.0;
};

/// Blocks of a plan with N rows: min(N, 256); block b holds rows [b N / B, (b + 1) N / B).
std::uint64_t sobol_block_count(std::uint64_t samples);
/// The first row of block b, b N / B (b = B: N, the end of the last block).
std::uint64_t sobol_block_first_row(std::uint64_t samples, std::uint64_t block);

/// The sums of one block (all over its rows with a value, f shifted by the reference).
struct SobolBlockSums {
  double rows = 0.0, excluded = 0.0;
  double sum_a = 0.0, sum_a2 = 0.0, sum_b = 0.0, sum_b2 = 0.0;
  std::vector<double> first;  ///< k sums of f(B) (f(A_B^(i)) - f(A))
  std::vector<double> total;  ///< k sums of (f(A) - f(A_B^(i)))^2
  /// Adds another block's sums.
  void add(const SobolBlockSums& o);
};

/// The sums of block b (N (k + 2) model calls over all blocks). Each row is counted by
/// progress->advance(1) once its model calls are made, when `progress` is given (progress.hpp).
SobolBlockSums sobol_block(const SobolPlan& plan, const SobolModel& model, std::uint64_t block,
                           ProgressReporter* progress = nullptr);

struct SobolIndex {
  double estimate = 0.0;               ///< Point estimate.
  std::optional<double> lower, upper;  ///< 95 % bootstrap-t interval; empty when status says why.
  double tail_shape = -INFINITY;       ///< Pareto k of the blocks' influences (-inf: not fitted).
  std::string status = "ok";           ///< "ok", or why the interval is empty.
};

/// Whether sobol_indices() could give indices.
enum class SobolStatus {
  kOk,                   ///< Indices and their intervals.
  kTooFewRows,           ///< Fewer than 2 rows with a value: no variance.
  kNoVariance,           ///< The model value is the same on every row.
  kVarianceNotResolved,  ///< The sd of f is within 10 x the model's accuracy (SobolPlan::resolution).
};

struct SobolResult {
  std::vector<SobolIndex> first, total;           ///< One per dimension.
  double mean = 0.0, variance = 0.0;              ///< Of f over the rows of A and B.
  std::uint64_t rows = 0, excluded = 0;           ///< Rows used and rows without a value.
  SobolStatus status = SobolStatus::kTooFewRows;  ///< first / total are filled only with kOk.
  /// "ok", or why there are no indices for people, e.g. "no variance: fewer than 2 rows with a value",
  /// "variance not resolved: the sd of f, 2e-16, is within 10 x the model's accuracy 1e-13".
  std::string message;
  bool ok() const { return status == SobolStatus::kOk; }
};

/// The indices from every block's sums, in block order (blocks.size() == sobol_block_count(N)).
SobolResult sobol_indices(const SobolPlan& plan, const std::vector<SobolBlockSums>& blocks);

/// Block sums as 6 + 2k numbers each (rows, excluded, the four sums, first, total), in block order: the
/// form the blocks travel in between processes. sobol_blocks_from_numbers(sobol_block_numbers(b), k) == b.
std::vector<double> sobol_block_numbers(const std::vector<SobolBlockSums>& blocks);
/// The blocks of sobol_block_numbers() with k dimensions; throws std::invalid_argument when the count of
/// numbers is not a multiple of 6 + 2k.
std::vector<SobolBlockSums> sobol_blocks_from_numbers(const std::vector<double>& numbers, std::size_t k);

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::SobolStatus (enum_names.hpp).
template <>
struct EnumNames<numerics::SobolStatus> {
  static constexpr const char* kWhat = "Sobol status";
  static constexpr std::array kEntries{
      std::pair{numerics::SobolStatus::kOk, "ok"},
      std::pair{numerics::SobolStatus::kTooFewRows, "too-few-rows"},
      std::pair{numerics::SobolStatus::kNoVariance, "no-variance"},
      std::pair{numerics::SobolStatus::kVarianceNotResolved, "variance-not-resolved"}};
};

}  // namespace liftdyn
