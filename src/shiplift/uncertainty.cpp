#include "liftdyn/shiplift/uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {
namespace {}  // namespace

const char* sample_failure_name(SampleFailure failure) {
  switch (failure) {
    case SampleFailure::kDegenerate:
      return "t1 = 0 or t2 = 0";
    case SampleFailure::kNotFinite:
      return "a_cr^2 overflows";
    case SampleFailure::kCriterion:
      return "no critical distance from the criterion";
    case SampleFailure::kModel:
      return "model error";
  }
  return "?";
}

namespace {

CriterionValue evaluate_or_throw(const UncertaintyProblem& problem, const ModelInputs<double>& x) {
  switch (problem.criterion) {
    case UncertaintyCriterion::kStatic: {
      const StaticCriticalDistance s = static_critical_distance(x);
      if (s.status != CriticalStatus::kFailed) return {s.status, s.a_cr};
      return {s.status, 0.0,
              x.t1 > 0.0 && x.t2 > 0.0 ? SampleFailure::kNotFinite : SampleFailure::kDegenerate};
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

}  // namespace

CriterionValue evaluate_criterion(const UncertaintyProblem& problem, const ModelInputs<double>& x) {
  try {
    return evaluate_or_throw(problem, x);
  } catch (const std::exception&) {
    // e.g. a sample so extreme that the matrices overflow: a failed sample, not an abort
    return {CriticalStatus::kFailed, 0.0, SampleFailure::kModel};
  }
}

std::string describe_sample_failure(const UncertaintyProblem& problem, std::uint64_t j) {
  const ModelInputs<double> x = sample_inputs(problem, j);
  std::string detail;
  try {
    CriticalDistanceOptions options;
    options.variant = problem.variant;
    const LiftParameters p = with_model_inputs(problem.nominal, x);
    switch (problem.criterion) {
      case UncertaintyCriterion::kStatic:
        detail = a_cr_static(p, options).message;
        break;
      case UncertaintyCriterion::kEigen:
        detail = a_cr_eigen(p, options).message;
        break;
      case UncertaintyCriterion::kEq18:
        detail = a_cr_eq18_result(p).message;
        break;
    }
  } catch (const std::exception& e) {
    detail = e.what();
  }
  return fmt::format("sample {}: {} ({})", j, sample_failure_name(evaluate_criterion(problem, x).failure),
                     detail);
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

void accumulate(const UncertaintyProblem& problem, std::uint64_t j, UncertaintyChunkSums& s,
                std::vector<std::uint64_t>& histogram) {
  const ModelInputs<double> x = sample_inputs(problem, j);
  const CriterionValue o = evaluate_criterion(problem, x);
  switch (o.status) {
    case CriticalStatus::kFound: {
      ++s.found;
      s.moments.add(o.a_cr - problem.reference_a_cr);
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
      ++s.failures[static_cast<int>(o.failure)];
      s.first_failed = std::min(s.first_failed, j);
      break;
  }
}

}  // namespace

double histogram_bin_edge(std::size_t b, double reference) {
  const double t = 2.0 * static_cast<double>(b - 1) / kHistogramBins - 1.0;
  return reference * std::pow(kHistogramSpan, t);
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
  return std::min(problem.samples, kMaxUncertaintyChunks);
}

std::pair<std::uint64_t, std::uint64_t> uncertainty_chunk_samples(const UncertaintyProblem& problem,
                                                                  std::uint64_t c) {
  const std::uint64_t chunks = uncertainty_chunk_count(problem);
  // c N / C without overflow for N up to 2^64 / 4096.
  auto start = [&](std::uint64_t i) {
    return (problem.samples / chunks) * i + (problem.samples % chunks) * i / chunks;
  };
  return {start(c), start(c + 1)};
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
                                          std::uint64_t end, int threads,
                                          const numerics::Progress& progress) {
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
  numerics::ProgressReporter reporter(progress, uncertainty_chunk_samples(problem, end).first -
                                                    uncertainty_chunk_samples(problem, first).first);
  numerics::parallel_for(
      static_cast<std::size_t>(workers), workers,
      [&](std::size_t w) {
        const std::size_t begin = count * w / static_cast<std::size_t>(workers);
        const std::size_t stop = count * (w + 1) / static_cast<std::size_t>(workers);
        for (std::size_t c = begin; c < stop; ++c) {
          const auto [j0, j1] = uncertainty_chunk_samples(problem, first + c);
          for (std::uint64_t j = j0; j < j1; ++j) accumulate(problem, j, partial.chunks[c], histograms[w]);
          reporter.advance(j1 - j0);
        }
      },
      reporter);
  partial.histogram.assign(kHistogramBins + 2, 0);
  for (const auto& h : histograms) {
    for (std::size_t b = 0; b < h.size(); ++b) partial.histogram[b] += h[b];
  }
  return partial;
}

std::vector<UncertaintyStatistic> uncertainty_statistics(const UncertaintySummary& s) {
  std::vector<UncertaintyStatistic> rows = {{"mean_a_cr", s.mean, s.found, {}},
                                            {"sd_a_cr", s.sd, s.found, {}}};
  for (const QuantileEstimate& q : s.quantiles)
    rows.push_back({fmt::format("q{:02.0f}_a_cr", 100.0 * q.probability), q.a_cr, s.found, {}});
  rows.push_back({"p_unstable", s.p_unstable, s.decided, s.unstable_at_a0});
  rows.push_back({"p_below_required", s.p_below_required, s.decided, s.below_required});
  return rows;
}

std::string uncertainty_failure_message(const UncertaintyProblem& problem, const UncertaintySummary& s) {
  if (s.failed == 0) return "";
  std::string counts;
  for (int k = 0; k < kSampleFailureKinds; ++k) {
    if (s.failures[k] == 0) continue;
    counts += fmt::format("{}{}: {}", counts.empty() ? "" : "; ", sample_failure_name(SampleFailure(k)),
                          s.failures[k]);
  }
  return fmt::format("{} of {} samples failed ({}; first {}); they are excluded from every estimate",
                     s.failed, s.samples, counts, describe_sample_failure(problem, s.first_failed));
}

namespace {

/// A count of the summary as a field value.
FieldValue count(std::uint64_t n) { return static_cast<std::int64_t>(n); }

}  // namespace

template <>
const FieldTable<UncertaintySummary>& field_table<UncertaintySummary>() {
  using S = const UncertaintySummary&;
  static const FieldTable<UncertaintySummary> table = {
      {"outcomes.found", "", [](S s) { return count(s.found); }},
      {"outcomes.no_crossing", "", [](S s) { return count(s.no_crossing); }},
      {"outcomes.unstable_at_maximum", "", [](S s) { return count(s.unstable_at_maximum); }},
      {"outcomes.failed", "", [](S s) { return count(s.failed); }},
      {"failures.t1_or_t2_zero", "", [](S s) { return count(s.failures[int(SampleFailure::kDegenerate)]); }},
      {"failures.a_cr_overflow", "", [](S s) { return count(s.failures[int(SampleFailure::kNotFinite)]); }},
      {"failures.criterion", "", [](S s) { return count(s.failures[int(SampleFailure::kCriterion)]); }},
      {"failures.model_error", "", [](S s) { return count(s.failures[int(SampleFailure::kModel)]); }},
      {"outside_histogram", "", [](S s) { return count(s.outside_histogram); }},
      {"below_histogram", "", [](S s) { return count(s.below_histogram); }},
      {"above_histogram", "", [](S s) { return count(s.above_histogram); }},
  };
  return table;
}

template <>
const FieldTable<UncertaintyStatistic>& field_table<UncertaintyStatistic>() {
  using R = const UncertaintyStatistic&;
  static const FieldTable<UncertaintyStatistic> table = {
      {"statistic", "", [](R r) -> FieldValue { return r.statistic; }},
      {"value", "m or -", [](R r) { return field_number(r.estimate.value); }},
      {"ci95_lower", "m or -", [](R r) { return field_number(r.estimate.lower); }},
      {"ci95_upper", "m or -", [](R r) { return field_number(r.estimate.upper); }},
      {"samples", "", [](R r) -> FieldValue { return static_cast<std::int64_t>(r.samples); }},
      {"count", "",
       [](R r) { return r.count ? FieldValue(static_cast<std::int64_t>(*r.count)) : FieldValue(); }},
      {"status", "", [](R r) -> FieldValue { return r.estimate.status; }},
  };
  return table;
}

template <>
const FieldTable<HistogramBin>& field_table<HistogramBin>() {
  using R = const HistogramBin&;
  static const FieldTable<HistogramBin> table = {
      {"bin_lower", "m", [](R b) { return field_number(b.lower); }},
      {"bin_upper", "m", [](R b) { return field_number(b.upper); }},
      {"count", "", [](R b) -> FieldValue { return static_cast<std::int64_t>(b.count); }},
  };
  return table;
}

}  // namespace liftdyn
