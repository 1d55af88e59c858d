#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

// summarize_uncertainty() of uncertainty.hpp: the statistics and their intervals from the chunks.

namespace liftdyn {
namespace {

constexpr double kQuantileProbabilities[] = {0.01, 0.05, 0.5, 0.95, 0.99};
constexpr int kDisplayBins = 40;
constexpr int kBootstrapReplicates = 2000;
// The bootstrap's uniforms: stream 62 of the generator; sampling uses streams 0 .. 17.
constexpr std::uint32_t kBootstrapStream = 62;
/// Relative widening of a bin edge used as a bound on an order statistic: histogram_bin_edge() is a
/// pow() of a few roundings (each 1.1e-16 relative), so 1e-15 (about 9 of them) keeps the sample that
/// lies on the edge inside the bound.
constexpr double kBinEdgeRounding = 1e-15;

/// The found samples' order statistics as seen through the histogram's fine bins.
class HistogramQuantiles {
 public:
  HistogramQuantiles(const std::vector<std::uint64_t>& h, double reference) : h_(h), reference_(reference) {}

  /// a_cr at the real rank r in [0, n], log-interpolated inside its fine bin; empty where r falls into
  /// the under- or overflow bin.
  std::optional<double> at_rank(double r) const {
    const std::size_t b = bin_of_rank(r);
    if (b == 0 || b >= h_.size() - 1) return std::nullopt;
    const double c = static_cast<double>(h_[b]);
    const double f = std::clamp((r - (above_[b] - c)) / c, 0.0, 1.0);
    const double lo = histogram_bin_edge(b, reference_), hi = histogram_bin_edge(b + 1, reference_);
    return lo * std::pow(hi / lo, f);
  }

  /// A lower bound on the order statistic X_(r) (1-based): the lower edge of its bin, kBinEdgeRounding
  /// lower for the rounding of the edge; empty in the underflow bin (no lower edge).
  std::optional<double> lower_bound(std::uint64_t r) const {
    const std::size_t b = bin_of_rank(static_cast<double>(r));
    if (b == 0) return std::nullopt;
    return histogram_bin_edge(b, reference_) * (1.0 - kBinEdgeRounding);
  }

  /// An upper bound on X_(r): the upper edge of its bin; empty in the overflow bin.
  std::optional<double> upper_bound(std::uint64_t r) const {
    const std::size_t b = bin_of_rank(static_cast<double>(r));
    if (b >= h_.size() - 1) return std::nullopt;
    return histogram_bin_edge(b + 1, reference_) * (1.0 + kBinEdgeRounding);
  }

 private:
  /// The first bin whose cumulative count reaches r (r > 0), the last bin otherwise.
  std::size_t bin_of_rank(double r) const {
    if (above_.empty()) {
      above_.resize(h_.size());
      double total = 0.0;
      for (std::size_t b = 0; b < h_.size(); ++b) above_[b] = total += static_cast<double>(h_[b]);
    }
    // above_ (the count up to and including bin b) is non-decreasing: the first b with above_[b] >= r
    // (an empty bin there has the same count as the bin before it, which comes first).
    const auto it = std::lower_bound(above_.begin(), above_.end(), r);
    return it == above_.end() ? h_.size() - 1 : static_cast<std::size_t>(it - above_.begin());
  }

  const std::vector<std::uint64_t>& h_;
  double reference_;
  mutable std::vector<double> above_;  ///< Found samples in bins 0..b.
};

/// The quantile p of n found samples with the exact order-statistic interval, each end rounded out
/// to its bin.
Estimate quantile_estimate(const HistogramQuantiles& q, double p, std::uint64_t n) {
  Estimate e;
  if (n == 0) {
    e.status = "no sample has an a_cr";
    return e;
  }
  const double nd = static_cast<double>(n);
  e.value = q.at_rank(p * nd);
  const numerics::QuantileRanks ranks = numerics::quantile_ranks(p, n);
  std::vector<std::string> why;
  const double tail = std::log(0.025);
  if (ranks.lower) {
    e.lower = q.lower_bound(*ranks.lower);
    if (!e.lower) why.push_back("the lower end is below the histogram range");
  } else {
    why.push_back(fmt::format("too few samples for the lower end (needs {:.0f} found)",
                              std::ceil(tail / std::log1p(-p))));
  }
  if (ranks.upper) {
    e.upper = q.upper_bound(*ranks.upper);
    if (!e.upper) why.push_back("the upper end is above the histogram range");
  } else {
    why.push_back(
        fmt::format("too few samples for the upper end (needs {:.0f} found)", std::ceil(tail / std::log(p))));
  }
  if (!e.value) why.insert(why.begin(), "the quantile is outside the histogram range");
  if (!why.empty()) {
    e.status = why[0];
    for (std::size_t i = 1; i < why.size(); ++i) e.status += "; " + why[i];
  }
  return e;
}

Estimate proportion_estimate(std::uint64_t k, std::uint64_t n) {
  Estimate e;
  if (n == 0) {
    e.status = "no sample was decided";
    return e;
  }
  const numerics::BinomialInterval i = numerics::clopper_pearson(k, n);
  e.value = static_cast<double>(k) / static_cast<double>(n);
  e.lower = i.lower;
  e.upper = i.upper;
  return e;
}

}  // namespace

UncertaintySummary summarize_uncertainty(const UncertaintyProblem& problem, const UncertaintyPartial& all) {
  if (all.first_chunk != 0 || all.chunks.size() != uncertainty_chunk_count(problem)) {
    throw std::invalid_argument("summarize_uncertainty: not every chunk is present");
  }
  UncertaintySummary s;
  s.samples = problem.samples;
  std::vector<numerics::MomentSums> moments;
  moments.reserve(all.chunks.size());
  for (const UncertaintyChunkSums& c : all.chunks) {
    s.found += c.found;
    s.no_crossing += c.no_crossing;
    s.unstable_at_maximum += c.unstable_at_maximum;
    s.failed += c.failed;
    for (int k = 0; k < kSampleFailureKinds; ++k) s.failures[k] += c.failures[k];
    s.first_failed = std::min(s.first_failed, c.first_failed);
    s.unstable_at_a0 += c.unstable_at_a0;
    s.below_required += c.below_required;
    moments.push_back(c.moments);
  }
  s.decided = s.samples - s.failed;
  s.p_unstable = proportion_estimate(s.unstable_at_a0, s.decided);
  s.p_below_required = proportion_estimate(s.below_required, s.decided);
  const numerics::MomentIntervals m =
      numerics::moment_intervals(moments, problem.reference_a_cr, numerics::CounterRng(problem.seed),
                                 kBootstrapStream, kBootstrapReplicates);
  s.mean = {m.mean.value, m.mean.lower, m.mean.upper, s.found == 0 ? "no sample has an a_cr" : m.status};
  s.sd = {m.sd.value, m.sd.lower, m.sd.upper, s.found == 0 ? "no sample has an a_cr" : m.status};
  const HistogramQuantiles q(all.histogram, problem.reference_a_cr);
  for (const double p : kQuantileProbabilities) s.quantiles.push_back({p, quantile_estimate(q, p, s.found)});
  const double n = static_cast<double>(s.found);
  const auto lo = s.found >= 1 ? q.at_rank(0.005 * n) : std::nullopt;
  const auto hi = s.found >= 1 ? q.at_rank(0.995 * n) : std::nullopt;
  if (lo && hi && *hi > *lo) {
    for (int d = 0; d < kDisplayBins; ++d) {
      s.histogram.push_back(
          {*lo + (*hi - *lo) * d / kDisplayBins, *lo + (*hi - *lo) * (d + 1) / kDisplayBins, 0});
    }
    s.below_histogram = all.histogram.front();  // below the quantile histogram's range
    s.above_histogram = all.histogram.back();
    for (std::size_t b = 1; b <= static_cast<std::size_t>(kHistogramBins); ++b) {
      if (all.histogram[b] == 0) continue;
      const double centre = std::sqrt(histogram_bin_edge(b, problem.reference_a_cr) *
                                      histogram_bin_edge(b + 1, problem.reference_a_cr));
      const double t = (centre - *lo) / (*hi - *lo) * kDisplayBins;
      if (t < 0.0)
        s.below_histogram += all.histogram[b];
      else if (t < kDisplayBins)
        s.histogram[static_cast<std::size_t>(t)].count += all.histogram[b];
      else
        s.above_histogram += all.histogram[b];
    }
    s.outside_histogram = s.below_histogram + s.above_histogram;
  } else {
    s.outside_histogram = s.found;
  }
  return s;
}

}  // namespace liftdyn
