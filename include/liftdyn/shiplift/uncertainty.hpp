#pragma once
/// \file uncertainty.hpp
/// Monte Carlo distribution of the critical distance a_cr when the lift's inputs are only known to
/// within their tolerances. Sample j's inputs are the nominal lift with input k of the spec set to
/// distribution_k.sample(u(seed, j, k)), u from the counter-based generator (counter_rng.hpp): a pure
/// function of (seed, j), so results never depend on threads, ranks or batch sizes.
///
/// Work is split into min(N, kMaxUncertaintyChunks) chunks of consecutive samples, fixed by N alone.
/// Each chunk's sums are accumulated in sample order and the chunks are combined in chunk order; the
/// quantiles come from a fixed log-spaced histogram of integer counts. So the summary is bit-identical
/// however the chunks are spread over threads and processes (run_uncertainty_chunks() computes any
/// range of chunks, merge() joins them), and memory does not grow with N.
///
/// Intervals (95 %; docs/uncertainty.md): quantiles from exact binomial order-statistic ranks
/// (binomial.hpp), each end rounded outward to its histogram bin; probabilities Clopper-Pearson; mean
/// and sd by the studentized bootstrap over the chunks (moment_bootstrap.hpp). An interval that
/// cannot be given is empty and its status says why.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/moment_bootstrap.hpp"
#include "liftdyn/numerics/progress.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"

namespace liftdyn {

/// Which critical distance is sampled.
enum class UncertaintyCriterion {
  kStatic,  ///< det S(a) = 0 in closed form (static_criterion.hpp).
  kEigen,   ///< a_cr_eigen(): every eigenvalue Re < 0 above it.
  kEq18,    ///< Eq. (18) as printed.
};
/// Names of UncertaintyCriterion (enum_names.hpp): "static", "eigen", "eq18" (--criterion).
template <>
struct EnumNames<UncertaintyCriterion> {
  static constexpr const char* kWhat = "criterion";
  static constexpr std::array kEntries{std::pair{UncertaintyCriterion::kStatic, "static"},
                                       std::pair{UncertaintyCriterion::kEigen, "eigen"},
                                       std::pair{UncertaintyCriterion::kEq18, "eq18"}};
};

/// One uncertain input: which of the 18 model inputs, and its distribution (truncated to the input's
/// valid range by make_uncertainty_problem()).
struct UncertainInput {
  int input = 0;  ///< Index into ModelInputs (model_input_name()).
  numerics::Distribution distribution;
};

struct UncertaintyProblem {
  LiftParameters nominal;              ///< Inputs not in `inputs` keep these values.
  std::vector<UncertainInput> inputs;  ///< Distinct inputs.
  UncertaintyCriterion criterion = UncertaintyCriterion::kStatic;
  ModelVariant variant = ModelVariant::kEq12;
  std::uint64_t samples = 0;    ///< N >= 1.
  std::uint64_t seed = 0;       ///< Key of the generator.
  double n_required = 1.0;      ///< Required safety factor for P(a0 / a_cr < n_required), > 0.
  double reference_a_cr = 0.0;  ///< Centre of the histogram and of the sums [m] (set by make_).
};

/// Validates and completes a problem: each distribution truncated to its input's valid range (> 0,
/// or >= 0 for t1, t2, gamma1..3), reference_a_cr from the nominal lift. Throws std::invalid_argument
/// for a repeated input, N < 1, n_required not > 0 or an invalid nominal lift.
UncertaintyProblem make_uncertainty_problem(const LiftParameters& nominal, std::vector<UncertainInput> inputs,
                                            UncertaintyCriterion criterion, ModelVariant variant,
                                            std::uint64_t samples, std::uint64_t seed, double n_required);

/// Why a sample has no outcome (kFailed).
enum class SampleFailure {
  kDegenerate,  ///< t1 = 0 or t2 = 0: det S = 0 for every a (static criterion).
  kNotFinite,   ///< a_cr^2 beyond the range of double (static criterion).
  kCriterion,   ///< The eigen search or Eq. (18) gave no critical distance.
  kModel,       ///< The model could not be evaluated (e.g. its matrices overflow).
};
inline constexpr int kSampleFailureKinds = 4;
/// "t1 = 0 or t2 = 0", "a_cr^2 overflows", "no critical distance from the criterion", "model error".
const char* sample_failure_name(SampleFailure failure);

/// The chosen criterion's a_cr for inputs x (static: the closed form, no message built); exceptions
/// of the model become kFailed with failure kModel.
struct CriterionValue {
  CriticalStatus status = CriticalStatus::kFailed;
  double a_cr = 0.0;                                  ///< [m] when status == kFound.
  SampleFailure failure = SampleFailure::kCriterion;  ///< When status == kFailed.
};
CriterionValue evaluate_criterion(const UncertaintyProblem& problem, const ModelInputs<double>& x);

/// One line on why sample j failed (its failure name and the criterion's or the model's message).
std::string describe_sample_failure(const UncertaintyProblem& problem, std::uint64_t j);

/// The inputs of sample j.
ModelInputs<double> sample_inputs(const UncertaintyProblem& problem, std::uint64_t j);

/// Most chunks of a problem (fixed: the chunking must not depend on threads or ranks). They are also
/// the blocks of the bootstrap of mean and sd.
inline constexpr std::uint64_t kMaxUncertaintyChunks = 4096;
/// Number of chunks of a problem, min(N, kMaxUncertaintyChunks).
std::uint64_t uncertainty_chunk_count(const UncertaintyProblem& problem);
/// Samples [c N / C, (c + 1) N / C) of chunk c, C = uncertainty_chunk_count().
std::pair<std::uint64_t, std::uint64_t> uncertainty_chunk_samples(const UncertaintyProblem& problem,
                                                                  std::uint64_t c);

/// Sums of one chunk. Sample outcomes: found (a_cr exists), no_crossing (stable on the whole range:
/// counted as stable at a0, margin infinite), unstable_at_maximum (unstable on the whole range:
/// unstable at a0), failed (excluded from every estimate).
struct UncertaintyChunkSums {
  std::uint64_t found = 0, no_crossing = 0, unstable_at_maximum = 0, failed = 0;
  std::uint64_t unstable_at_a0 = 0;                  ///< a0 <= a_cr (or unstable everywhere).
  std::uint64_t below_required = 0;                  ///< a0 / a_cr < n_required (or unstable everywhere).
  std::uint64_t failures[kSampleFailureKinds] = {};  ///< Failed samples by SampleFailure.
  std::uint64_t first_failed = UINT64_MAX;           ///< Index of the chunk's first failed sample.
  numerics::MomentSums moments;                      ///< Of a_cr - reference_a_cr over found samples [m].
};

/// Log-spaced bins of a_cr over [reference / kHistogramSpan, reference * kHistogramSpan], plus an
/// underflow bin (index 0) and an overflow bin (last): relative bin width ln(span^2) / bins = 4.2e-5.
inline constexpr int kHistogramBins = 1 << 16;
inline constexpr double kHistogramSpan = 4.0;
/// Lower edge of fine bin b in 1..kHistogramBins + 1 (b = kHistogramBins + 1: the range's upper end)
/// [m]: reference * span^(2 (b - 1) / bins - 1).
double histogram_bin_edge(std::size_t b, double reference);

/// The results of a range of chunks.
struct UncertaintyPartial {
  std::uint64_t first_chunk = 0;             ///< Index of chunks[0].
  std::vector<UncertaintyChunkSums> chunks;  ///< Consecutive chunks.
  std::vector<std::uint64_t> histogram;      ///< kHistogramBins + 2 counts.
  /// Appends the next range (its first_chunk must be this range's end).
  void merge(const UncertaintyPartial& next);
};

/// Chunks [first, end) on `threads` threads (0 = all cores). `progress` counts their samples, a chunk
/// at a time (numerics/progress.hpp); it changes nothing in the results.
UncertaintyPartial run_uncertainty_chunks(const UncertaintyProblem& problem, std::uint64_t first,
                                          std::uint64_t end, int threads,
                                          const numerics::Progress& progress = {});

/// An estimate with its 95 % confidence interval; an end that cannot be given honestly is empty and
/// `status` says why ("ok" otherwise).
struct Estimate {
  std::optional<double> value, lower, upper;
  std::string status = "ok";
};

struct QuantileEstimate {
  double probability = 0.0;  ///< e.g. 0.05
  Estimate a_cr;             ///< [m]; ends from the exact order-statistic ranks, each a 97.5 % bound
};

struct HistogramBin {
  double lower = 0.0, upper = 0.0;  ///< [m]
  std::uint64_t count = 0;
};

struct UncertaintySummary {
  std::uint64_t samples = 0, found = 0, no_crossing = 0, unstable_at_maximum = 0, failed = 0;
  std::uint64_t failures[kSampleFailureKinds] = {};  ///< failed by SampleFailure.
  std::uint64_t first_failed = UINT64_MAX;           ///< Lowest index of a failed sample.
  Estimate mean, sd;                        ///< Of a_cr over found samples [m]; studentized bootstrap.
  std::vector<QuantileEstimate> quantiles;  ///< 1, 5, 50, 95, 99 %.
  std::uint64_t unstable_at_a0 = 0, below_required = 0;
  std::uint64_t decided = 0;            ///< samples - failed: the count behind both probabilities.
  Estimate p_unstable;                  ///< P(a0 <= a_cr), Clopper-Pearson interval.
  Estimate p_below_required;            ///< P(a0 / a_cr < n_required), Clopper-Pearson interval.
  std::vector<HistogramBin> histogram;  ///< 40 bins from the 0.5 % to the 99.5 % quantile.
  std::uint64_t outside_histogram = 0;  ///< Found samples outside those 40 bins.
  /// The tails of outside_histogram: found samples below the first bin and above the last (filled
  /// as the bins are, from the quantile histogram); both 0 when there are no bins.
  std::uint64_t below_histogram = 0, above_histogram = 0;
};

/// The summary of all chunks (partial.first_chunk == 0 and every chunk present).
UncertaintySummary summarize_uncertainty(const UncertaintyProblem& problem, const UncertaintyPartial& all);

/// "12 of 1000 samples failed (t1 = 0 or t2 = 0: 12; first sample 3: ...); they are excluded from
/// every estimate", or "" when none failed.
std::string uncertainty_failure_message(const UncertaintyProblem& problem, const UncertaintySummary& s);

/// The counts of a summary (`uncertainty`): outcomes.found, outcomes.no_crossing,
/// outcomes.unstable_at_maximum, outcomes.failed; failures.t1_or_t2_zero, failures.a_cr_overflow,
/// failures.criterion, failures.model_error (the failed samples by SampleFailure); outside_histogram,
/// below_histogram, above_histogram.
template <>
const FieldTable<UncertaintySummary>& field_table<UncertaintySummary>();

/// One row of `uncertainty`'s statistics table: an estimate with the samples behind it.
struct UncertaintyStatistic {
  std::string statistic;      ///< mean_a_cr, sd_a_cr, q01_a_cr .. q99_a_cr, p_unstable, p_below_required.
  Estimate estimate;          ///< [m] for the a_cr statistics, [-] for the probabilities.
  std::uint64_t samples = 0;  ///< Behind the estimate: found (a_cr) or decided (probabilities).
  std::optional<std::uint64_t> count;  ///< A probability's count (unstable_at_a0, below_required).
};

/// The statistics of the summary in table order: mean, sd, the quantiles of a_cr, then the two
/// probabilities.
std::vector<UncertaintyStatistic> uncertainty_statistics(const UncertaintySummary& s);

/// The columns of the statistics table: statistic, value, ci95_lower, ci95_upper ["m or -": the unit of
/// the row's statistic], samples, count, status (why an interval end is missing).
template <>
const FieldTable<UncertaintyStatistic>& field_table<UncertaintyStatistic>();
/// The columns of the histogram table: bin_lower, bin_upper [m], count.
template <>
const FieldTable<HistogramBin>& field_table<HistogramBin>();

}  // namespace liftdyn
