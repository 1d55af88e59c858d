#include "liftdyn/shiplift/uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {
namespace {

constexpr double kZ95 = 1.959963984540054;  // Phi^-1(0.975)
constexpr double kQuantileProbabilities[] = {0.01, 0.05, 0.5, 0.95, 0.99};
constexpr int kDisplayBins = 40;

}  // namespace

CriterionValue evaluate_criterion(const UncertaintyProblem& problem, const ModelInputs<double>& x) {
  switch (problem.criterion) {
    case UncertaintyCriterion::kStatic: {
      const StaticCriticalDistance s = static_critical_distance(x);
      return {s.status, s.a_cr};
    }
    case UncertaintyCriterion::kEigen: {
      CriticalDistanceOptions options;
      options.variant = problem.variant;
      const CriticalDistance c = a_cr_eigen(with_model_inputs(problem.nominal, x), options);
      return {c.status, c.a_cr};
    }
    case UncertaintyCriterion::kEq18: {
      const auto a = a_cr_eq18(with_model_inputs(problem.nominal, x));
      return a ? CriterionValue{CriticalStatus::kFound, *a} : CriterionValue{};
    }
  }
  return {};
}

namespace {

/// Histogram bin of a_cr: 0 below the range, kHistogramBins + 1 above it.
std::size_t bin_of(double a_cr, double reference) {
  const double t = std::log(a_cr / reference) / std::log(kHistogramSpan);  // [-1, 1) inside
  if (!(t >= -1.0)) return 0;
  if (!(t < 1.0)) return kHistogramBins + 1;
  return 1 + std::min<std::size_t>(kHistogramBins - 1,
                                   static_cast<std::size_t>((t + 1.0) * 0.5 * kHistogramBins));
}

/// Lower edge of fine bin b (1-based), b = kHistogramBins + 1 gives the upper end of the range.
double bin_edge(std::size_t b, double reference) {
  const double t = 2.0 * static_cast<double>(b - 1) / kHistogramBins - 1.0;
  return reference * std::pow(kHistogramSpan, t);
}

void accumulate(const UncertaintyProblem& problem, std::uint64_t j, UncertaintyChunkSums& s,
                std::vector<std::uint64_t>& histogram) {
  const ModelInputs<double> x = sample_inputs(problem, j);
  CriterionValue o;
  try {
    o = evaluate_criterion(problem, x);
  } catch (const std::exception&) {
    o = {};  // e.g. a sample so extreme that the matrices overflow: a failed sample, not an abort
  }
  switch (o.status) {
    case CriticalStatus::kFound: {
      ++s.found;
      const double d = o.a_cr - problem.reference_a_cr;
      s.sum += d;
      s.sum_squares += d * d;
      ++histogram[bin_of(o.a_cr, problem.reference_a_cr)];
      if (x.a0 <= o.a_cr) ++s.unstable_at_a0;
      if (x.a0 < problem.n_required * o.a_cr) ++s.below_required;
      break;
    }
    case CriticalStatus::kNoCrossing:
      ++s.no_crossing;
      break;
    case CriticalStatus::kUnstableAtMaximum:
      ++s.unstable_at_maximum;
      ++s.unstable_at_a0;
      ++s.below_required;
      break;
    case CriticalStatus::kFailed:
      ++s.failed;
      break;
  }
}

Estimate wilson(std::uint64_t k, std::uint64_t n) {
  if (n == 0) return {};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = kZ95 * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
  // At k = 0 (k = n) the interval's lower (upper) end is 0 (1) exactly; rounding would leave 1e-22.
  return {p, k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

/// a_cr at the (real) rank r in [0, n] of the found samples, log-interpolated inside its fine bin;
/// empty where r falls into the under- or overflow bin.
class HistogramQuantiles {
 public:
  HistogramQuantiles(const std::vector<std::uint64_t>& h, double reference) : h_(h), reference_(reference) {}

  std::optional<double> at_rank(double r) const {
    double below = 0.0;
    for (std::size_t b = 0; b < h_.size(); ++b) {
      const double c = static_cast<double>(h_[b]);
      if (c > 0.0 && below + c >= r) {
        if (b == 0 || b == h_.size() - 1) return std::nullopt;
        const double f = std::clamp((r - below) / c, 0.0, 1.0);
        const double lo = bin_edge(b, reference_), hi = bin_edge(b + 1, reference_);
        return lo * std::pow(hi / lo, f);
      }
      below += c;
    }
    return std::nullopt;
  }

 private:
  const std::vector<std::uint64_t>& h_;
  double reference_;
};

}  // namespace

const char* uncertainty_criterion_name(UncertaintyCriterion criterion) {
  switch (criterion) {
    case UncertaintyCriterion::kStatic:
      return "static";
    case UncertaintyCriterion::kEigen:
      return "eigen";
    case UncertaintyCriterion::kEq18:
      return "eq18";
  }
  return "?";
}

UncertaintyCriterion parse_uncertainty_criterion(const std::string& text) {
  if (text == "static") return UncertaintyCriterion::kStatic;
  if (text == "eigen") return UncertaintyCriterion::kEigen;
  if (text == "eq18") return UncertaintyCriterion::kEq18;
  throw std::invalid_argument("criterion must be static, eigen or eq18, got '" + text + "'");
}

UncertaintyProblem make_uncertainty_problem(const LiftParameters& nominal, std::vector<UncertainInput> inputs,
                                            UncertaintyCriterion criterion, ModelVariant variant,
                                            std::uint64_t samples, std::uint64_t seed, double n_required) {
  nominal.validate();
  if (samples < 1) throw std::invalid_argument("samples must be >= 1, got 0");
  if (!(std::isfinite(n_required) && n_required > 0.0)) {
    throw std::invalid_argument(fmt::format("n-required must be finite and > 0, got {}", n_required));
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const int k = inputs[i].input;
    if (k < 0 || k >= kNumModelInputs) throw std::invalid_argument(fmt::format("no model input {}", k));
    for (std::size_t j = 0; j < i; ++j) {
      if (inputs[j].input == k) {
        throw std::invalid_argument(fmt::format("parameter {} is uncertain twice", model_input_name(k)));
      }
    }
    const double lower = model_input_may_be_zero(k) ? 0.0 : std::numeric_limits<double>::min();
    inputs[i].distribution = inputs[i].distribution.truncated(lower, std::numeric_limits<double>::infinity());
  }
  UncertaintyProblem problem;
  problem.nominal = nominal;
  problem.inputs = std::move(inputs);
  problem.criterion = criterion;
  problem.variant = variant;
  problem.samples = samples;
  problem.seed = seed;
  problem.n_required = n_required;
  problem.reference_a_cr = 1.0;
  const CriterionValue o = evaluate_criterion(problem, model_inputs(nominal));
  // The histogram's centre: the nominal a_cr, or a'' = sqrt(2 Cs / K) (Eq. 29) when it has none.
  problem.reference_a_cr = o.status == CriticalStatus::kFound ? o.a_cr : a_dprime_eq29(nominal);
  return problem;
}

ModelInputs<double> sample_inputs(const UncertaintyProblem& problem, std::uint64_t j) {
  const numerics::CounterRng rng(problem.seed);
  ModelInputs<double> x = model_inputs(problem.nominal);
  const std::size_t n = problem.inputs.size();
  for (std::size_t k = 0; k < n; k += 2) {
    const auto u = rng.uniform_pair(j, static_cast<std::uint32_t>(k / 2));
    x[problem.inputs[k].input] = problem.inputs[k].distribution.sample(u[0]);
    if (k + 1 < n) x[problem.inputs[k + 1].input] = problem.inputs[k + 1].distribution.sample(u[1]);
  }
  return x;
}

std::uint64_t uncertainty_chunk_count(const UncertaintyProblem& problem) {
  return (problem.samples + kUncertaintyChunkSize - 1) / kUncertaintyChunkSize;
}

void UncertaintyPartial::merge(const UncertaintyPartial& next) {
  if (next.first_chunk != first_chunk + chunks.size()) {
    throw std::invalid_argument("UncertaintyPartial::merge: ranges are not consecutive");
  }
  chunks.insert(chunks.end(), next.chunks.begin(), next.chunks.end());
  if (histogram.empty()) histogram.assign(next.histogram.size(), 0);
  for (std::size_t b = 0; b < next.histogram.size(); ++b) histogram[b] += next.histogram[b];
}

UncertaintyPartial run_uncertainty_chunks(const UncertaintyProblem& problem, std::uint64_t first,
                                          std::uint64_t end, int threads) {
  const std::uint64_t total = uncertainty_chunk_count(problem);
  if (first > end || end > total) {
    throw std::invalid_argument(fmt::format("chunks [{}, {}) are not within [0, {})", first, end, total));
  }
  UncertaintyPartial partial;
  partial.first_chunk = first;
  partial.chunks.resize(end - first);
  const auto count = static_cast<std::size_t>(end - first);
  const int workers = numerics::resolve_threads(threads, count, "uncertainty");
  std::vector<std::vector<std::uint64_t>> histograms(static_cast<std::size_t>(workers),
                                                     std::vector<std::uint64_t>(kHistogramBins + 2, 0));
  numerics::parallel_for(static_cast<std::size_t>(workers), workers, [&](std::size_t w) {
    const std::size_t begin = count * w / static_cast<std::size_t>(workers);
    const std::size_t stop = count * (w + 1) / static_cast<std::size_t>(workers);
    for (std::size_t c = begin; c < stop; ++c) {
      const std::uint64_t j0 = (first + c) * kUncertaintyChunkSize;
      const std::uint64_t j1 = std::min(problem.samples, j0 + kUncertaintyChunkSize);
      for (std::uint64_t j = j0; j < j1; ++j) accumulate(problem, j, partial.chunks[c], histograms[w]);
    }
  });
  partial.histogram.assign(kHistogramBins + 2, 0);
  for (const auto& h : histograms) {
    for (std::size_t b = 0; b < h.size(); ++b) partial.histogram[b] += h[b];
  }
  return partial;
}

UncertaintySummary summarize_uncertainty(const UncertaintyProblem& problem, const UncertaintyPartial& all) {
  if (all.first_chunk != 0 || all.chunks.size() != uncertainty_chunk_count(problem)) {
    throw std::invalid_argument("summarize_uncertainty: not every chunk is present");
  }
  UncertaintySummary s;
  s.samples = problem.samples;
  double sum = 0.0, sum_squares = 0.0;
  for (const UncertaintyChunkSums& c : all.chunks) {
    s.found += c.found;
    s.no_crossing += c.no_crossing;
    s.unstable_at_maximum += c.unstable_at_maximum;
    s.failed += c.failed;
    s.unstable_at_a0 += c.unstable_at_a0;
    s.below_required += c.below_required;
    sum += c.sum;
    sum_squares += c.sum_squares;
  }
  s.decided = s.samples - s.failed;
  s.p_unstable = wilson(s.unstable_at_a0, s.decided);
  s.p_below_required = wilson(s.below_required, s.decided);
  const double n = static_cast<double>(s.found);
  if (s.found >= 1) {
    const double mean = problem.reference_a_cr + sum / n;
    s.mean.value = mean;
  }
  if (s.found >= 2) {
    const double sd = std::sqrt(std::max(0.0, (sum_squares - sum * sum / n) / (n - 1.0)));
    const double half = kZ95 * sd / std::sqrt(n);
    s.mean.lower = *s.mean.value - half;
    s.mean.upper = *s.mean.value + half;
    const double relative = kZ95 / std::sqrt(2.0 * (n - 1.0));  // large-sample interval of sd
    s.sd = {sd, sd * std::max(0.0, 1.0 - relative), sd * (1.0 + relative)};
  }
  const HistogramQuantiles q(all.histogram, problem.reference_a_cr);
  for (const double p : kQuantileProbabilities) {
    QuantileEstimate e;
    e.probability = p;
    if (s.found >= 1) {
      const double spread = kZ95 * std::sqrt(n * p * (1.0 - p));
      e.a_cr = {q.at_rank(p * n), q.at_rank(std::max(0.0, p * n - spread)),
                q.at_rank(std::min(n, p * n + spread))};
    }
    s.quantiles.push_back(e);
  }
  const auto lo = s.found >= 1 ? q.at_rank(0.005 * n) : std::nullopt;
  const auto hi = s.found >= 1 ? q.at_rank(0.995 * n) : std::nullopt;
  if (lo && hi && *hi > *lo) {
    for (int d = 0; d < kDisplayBins; ++d) {
      s.histogram.push_back(
          {*lo + (*hi - *lo) * d / kDisplayBins, *lo + (*hi - *lo) * (d + 1) / kDisplayBins, 0});
    }
    std::uint64_t inside = 0;
    for (std::size_t b = 1; b <= static_cast<std::size_t>(kHistogramBins); ++b) {
      if (all.histogram[b] == 0) continue;
      const double centre =
          std::sqrt(bin_edge(b, problem.reference_a_cr) * bin_edge(b + 1, problem.reference_a_cr));
      const double t = (centre - *lo) / (*hi - *lo) * kDisplayBins;
      if (t >= 0.0 && t < kDisplayBins) {
        s.histogram[static_cast<std::size_t>(t)].count += all.histogram[b];
        inside += all.histogram[b];
      }
    }
    s.outside_histogram = s.found - inside;
  }
  return s;
}

}  // namespace liftdyn
