#include "liftdyn/numerics/rare_event_sampling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/parallel_for.hpp"

namespace liftdyn::numerics {
namespace {

/// Consecutive samples summed together: the blocks are fixed by N alone, so the sums do not depend on
/// the threads.
constexpr std::uint64_t kBlockSamples = 256;
/// 1.96: the two-sided 95 % normal quantile.
constexpr double kZ95 = 1.959963984540054;
/// g with NaN (no model value) as -infinity: a failed sample, deepest in the order of subset simulation.
double failing_nan(double g) { return std::isnan(g) ? -std::numeric_limits<double>::infinity() : g; }
/// Subset simulation's chain states are numbered from level << kLevelShift (level 0: the samples).
constexpr int kLevelShift = 40;

std::uint64_t block_count(std::uint64_t n) { return (n + kBlockSamples - 1) / kBlockSamples; }

/// Records of `width` numbers for units [0, count), unit k's written by fill(k, record): this process's
/// range (options.sharing) on options.threads threads, the other processes' gathered, in unit order.
template <class Fill>
std::vector<double> unit_records(const RareEventOptions& o, std::uint64_t count, std::size_t width,
                                 const char* what, const Fill& fill) {
  // Not a structured binding: C++17 lambdas cannot capture one (clang refuses it).
  const std::pair<std::uint64_t, std::uint64_t> range =
      o.sharing.range ? o.sharing.range(count) : std::pair<std::uint64_t, std::uint64_t>{0, count};
  const std::uint64_t first = range.first, end = range.second;
  std::vector<double> mine((end - first) * width, 0.0);
  parallel_for(end - first, resolve_threads(o.threads, end - first, what),
               [&](std::size_t i) { fill(first + i, mine.data() + i * width); });
  if (!o.sharing.all_gather) return mine;
  std::vector<double> all = o.sharing.all_gather(mine);
  if (all.size() != count * width)
    throw std::logic_error(fmt::format("{}: the processes' ranges do not cover the {} units", what, count));
  return all;
}

/// g(u) with NaN counted in `nan`.
double counted(const StandardLimitState& g, const std::vector<double>& u, double& nan) {
  const double v = g.value(u);
  if (std::isnan(v)) nan += 1.0;
  return v;
}

std::vector<double> standard_normal_point(const CounterRng& rng, std::uint64_t index, int n,
                                          std::uint32_t first) {
  std::vector<double> u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    u[static_cast<std::size_t>(k)] =
        normal_quantile(rng.uniform(index, first + static_cast<std::uint32_t>(k)));
  return u;
}

std::uint64_t evaluation_budget(const RareEventOptions& o) {
  return o.max_samples > 0 ? o.max_samples : 1000 * o.samples;
}

bool cov_met(const SamplingEstimate& e, const RareEventOptions& o) {
  return o.target_cov <= 0.0 || (e.cov && *e.cov <= o.target_cov);
}

/// Monte Carlo over samples [0, total) from failures k.
SamplingEstimate binomial_estimate(std::uint64_t k, std::uint64_t total) {
  SamplingEstimate e;
  e.evaluations = total;
  e.failures = k;
  e.levels = 1;
  const BinomialInterval ci = clopper_pearson(k, total);
  e.upper = ci.upper;
  if (k == 0) {
    e.status = SamplingStatus::kBelowResolution;
    return e;
  }
  const double p = static_cast<double>(k) / static_cast<double>(total);
  e.pf = p;
  e.lower = ci.lower;
  e.cov = std::sqrt((1.0 - p) / (static_cast<double>(total) * p));
  if (k == total) e.status = SamplingStatus::kAllFail;
  return e;
}

/// 1 / p0 counts as an integer (the chains of subset simulation) within this absolute difference: the
/// rounding of 1 / p0 for p0 = 1 / n given in decimal (0.1, 0.2) is about 1e-15 n, far below it.
constexpr double kChainCountSlack = 1e-9;

}  // namespace

void RareEventOptions::validate(bool subset) const {
  if (samples < 1) throw std::invalid_argument("samples must be >= 1, got 0");
  if (!(std::isfinite(target_cov) && target_cov >= 0.0))
    throw std::invalid_argument(fmt::format("target-cov must be finite and >= 0, got {}", target_cov));
  if (!subset) return;
  const double chain = 1.0 / p0;
  if (!(p0 > 0.0 && p0 <= 0.5 && std::abs(chain - std::round(chain)) < kChainCountSlack))
    throw std::invalid_argument(fmt::format("p0 must be 1 / an integer in (0, 0.5], got {}", p0));
  if (max_levels < 1) throw std::invalid_argument(fmt::format("levels must be >= 1, got {}", max_levels));
  const auto per = static_cast<std::uint64_t>(std::round(chain));
  if (samples % per != 0 || samples < 2 * per)
    throw std::invalid_argument(
        fmt::format("samples must be a multiple of {} (1 / p0) and >= {} for subset simulation, got {}", per,
                    2 * per, samples));
}

SamplingEstimate monte_carlo(const StandardLimitState& g, const RareEventOptions& options) {
  options.validate(false);
  const CounterRng rng(options.seed);
  std::uint64_t failures = 0, total = 0, nan = 0;
  for (;;) {
    const std::uint64_t first = total;
    // Per block: failing samples, NaN values.
    const std::vector<double> counts = unit_records(
        options, block_count(options.samples), 2, "monte-carlo", [&](std::uint64_t b, double* out) {
          const std::uint64_t j0 = b * kBlockSamples, j1 = std::min(options.samples, j0 + kBlockSamples);
          for (std::uint64_t j = j0; j < j1; ++j) {
            if (!(counted(g, standard_normal_point(rng, first + j, g.dimension, 0), out[1]) > 0.0))
              out[0] += 1.0;
          }
        });
    for (std::size_t b = 0; b < counts.size(); b += 2) {
      failures += static_cast<std::uint64_t>(counts[b]);
      nan += static_cast<std::uint64_t>(counts[b + 1]);
    }
    total += options.samples;
    SamplingEstimate e = binomial_estimate(failures, total);
    e.model_failures = nan;
    if (cov_met(e, options) || total + options.samples > evaluation_budget(options)) return e;
  }
}

SamplingEstimate importance_sampling(const StandardLimitState& g,
                                     const std::vector<std::vector<double>>& centres,
                                     const RareEventOptions& options) {
  options.validate(false);
  if (centres.empty()) throw std::invalid_argument("importance sampling needs at least one centre");
  const auto n = static_cast<std::size_t>(g.dimension);
  for (const auto& c : centres)
    if (c.size() != n) throw std::invalid_argument("importance sampling: a centre has the wrong dimension");
  const CounterRng rng(options.seed);
  const double m = static_cast<double>(centres.size());
  struct Sums {
    double w = 0.0, w2 = 0.0;
    std::uint64_t hits = 0, nan = 0;
  };
  Sums all;
  std::uint64_t total = 0;
  for (;;) {
    const std::uint64_t first = total;
    // Per block: sum of w, of w^2, failing samples, NaN values.
    const std::vector<double> sums = unit_records(
        options, block_count(options.samples), 4, "importance", [&](std::uint64_t b, double* out) {
          const std::uint64_t j0 = b * kBlockSamples, j1 = std::min(options.samples, j0 + kBlockSamples);
          for (std::uint64_t j = j0; j < j1; ++j) {
            std::vector<double> u = standard_normal_point(rng, first + j, g.dimension, 0);
            const auto c =
                std::min(centres.size() - 1,
                         static_cast<std::size_t>(rng.uniform(first + j, static_cast<std::uint32_t>(n)) * m));
            for (std::size_t i = 0; i < n; ++i) u[i] += centres[c][i];
            if (counted(g, u, out[3]) > 0.0) continue;
            // w = phi(u) / h(u), h the equal mixture, as exp of a log-sum-exp.
            std::vector<double> e(centres.size());
            for (std::size_t k = 0; k < centres.size(); ++k) {
              double d2 = 0.0;
              for (std::size_t i = 0; i < n; ++i) d2 += (u[i] - centres[k][i]) * (u[i] - centres[k][i]);
              e[k] = -0.5 * d2;
            }
            const double top = *std::max_element(e.begin(), e.end());
            double s = 0.0;
            for (double x : e) s += std::exp(x - top);
            double u2 = 0.0;
            for (double x : u) u2 += x * x;
            const double w = std::exp(-0.5 * u2 - top - std::log(s / m));
            out[0] += w;
            out[1] += w * w;
            out[2] += 1.0;
          }
        });
    for (std::size_t b = 0; b < sums.size(); b += 4) {
      all.w += sums[b];
      all.w2 += sums[b + 1];
      all.hits += static_cast<std::uint64_t>(sums[b + 2]);
      all.nan += static_cast<std::uint64_t>(sums[b + 3]);
    }
    total += options.samples;
    SamplingEstimate e;
    e.evaluations = total;
    e.failures = all.hits;
    e.model_failures = all.nan;
    e.levels = 1;
    if (all.hits == 0 || !(all.w > 0.0)) {  // no failing sample, or weights below the range of double
      e.status = SamplingStatus::kBelowResolution;
    } else {
      const double N = static_cast<double>(total), mean = all.w / N;
      const double var = std::max(0.0, (all.w2 / N - mean * mean) * N / std::max(1.0, N - 1.0));
      const double se = std::sqrt(var / N);
      e.pf = mean;
      e.cov = se / mean;
      e.lower = std::max(0.0, mean - kZ95 * se);
      e.upper = std::min(1.0, mean + kZ95 * se);
    }
    if (cov_met(e, options) || total + options.samples > evaluation_budget(options)) return e;
  }
}

namespace {

/// gamma of Au & Beck (2001) Eq. 29: the chains' correlation of indicator I (chain c, step t at c Ns + t).
double chain_correlation_factor(const std::vector<char>& indicator, std::uint64_t chains,
                                std::uint64_t length) {
  const double N = static_cast<double>(indicator.size());
  const double p = static_cast<double>(std::count(indicator.begin(), indicator.end(), 1)) / N;
  const double r0 = p * (1.0 - p);
  if (!(r0 > 0.0)) return 0.0;
  double gamma = 0.0;
  for (std::uint64_t k = 1; k < length; ++k) {
    double sum = 0.0;
    for (std::uint64_t c = 0; c < chains; ++c)
      for (std::uint64_t t = 0; t + k < length; ++t)
        sum += indicator[c * length + t] * indicator[c * length + t + k];
    const double rk = sum / (N - static_cast<double>(k * chains)) - p * p;
    gamma += 2.0 * (1.0 - static_cast<double>(k) / static_cast<double>(length)) * rk / r0;
  }
  return std::max(gamma, 0.0);
}

SamplingEstimate subset_once(const StandardLimitState& g, const RareEventOptions& options) {
  const std::uint64_t N = options.samples;
  const auto length = static_cast<std::uint64_t>(std::round(1.0 / options.p0));
  const std::uint64_t chains = N / length;
  const auto n = static_cast<std::size_t>(g.dimension);
  const CounterRng rng(options.seed);
  // A sample's record: u, g(u) (NaN as -infinity), 1 where g was NaN.
  const std::size_t width = n + 2;
  std::vector<double> states(N * n), values(N);  // state j at states[j n ..]
  const std::vector<double> first =
      unit_records(options, N, width, "subset", [&](std::uint64_t j, double* out) {
        const std::vector<double> u = standard_normal_point(rng, j, g.dimension, 0);
        std::copy(u.begin(), u.end(), out);
        out[n] = failing_nan(counted(g, u, out[n + 1]));
      });
  std::uint64_t nan = 0;
  for (std::uint64_t j = 0; j < N; ++j) {
    const double* r = first.data() + j * width;
    std::copy(r, r + n, states.begin() + static_cast<std::ptrdiff_t>(j * n));
    values[j] = r[n];
    nan += static_cast<std::uint64_t>(r[n + 1]);
  }
  SamplingEstimate e;
  e.evaluations = N;
  e.model_failures = nan;
  double product = 1.0, cov2 = 0.0;
  std::vector<std::uint64_t> order(N);
  for (int level = 0;; ++level) {
    std::iota(order.begin(), order.end(), std::uint64_t{0});
    std::sort(order.begin(), order.end(), [&](std::uint64_t a, std::uint64_t b) {
      return values[a] < values[b] || (values[a] == values[b] && a < b);
    });
    const double b = 0.5 * (values[order[chains - 1]] + values[order[chains]]);
    const bool last = !(b > 0.0);
    const double threshold = last ? 0.0 : b;
    std::vector<char> indicator(N);
    for (std::uint64_t j = 0; j < N; ++j) indicator[j] = values[j] <= threshold ? 1 : 0;
    const auto hits = static_cast<std::uint64_t>(std::count(indicator.begin(), indicator.end(), 1));
    e.levels = level + 1;
    if (last && level == 0) {
      SamplingEstimate mc = binomial_estimate(hits, N);
      mc.model_failures = nan;
      return mc;
    }
    const double p = static_cast<double>(hits) / static_cast<double>(N);
    const double gamma = level == 0 ? 0.0 : chain_correlation_factor(indicator, chains, length);
    if (last) {
      e.failures = hits;
      if (hits == 0) {  // cannot happen: b <= 0 means at least `chains` values <= b <= 0
        e.status = SamplingStatus::kBelowResolution;
        return e;
      }
      product *= p;
      cov2 += (1.0 - p) / (static_cast<double>(N) * p) * (1.0 + gamma);
      const double s = std::sqrt(std::log1p(cov2));
      e.pf = product;
      e.cov = std::sqrt(cov2);
      e.lower = product * std::exp(-kZ95 * s);
      e.upper = std::min(1.0, product * std::exp(kZ95 * s));
      return e;
    }
    if (level + 1 == options.max_levels) {
      e.status = SamplingStatus::kBelowResolution;
      return e;
    }
    e.thresholds.push_back(threshold);
    product *= p;
    cov2 += (1.0 - p) / (static_cast<double>(N) * p) * (1.0 + gamma);
    // The seeds (the `chains` smallest values), each grown into a chain by modified Metropolis.
    // A chain's record: its `length` states and values, then its evaluations and NaN values.
    const std::size_t chain_width = length * (n + 1) + 2;
    const std::vector<double> grown =
        unit_records(options, chains, chain_width, "subset", [&](std::uint64_t c, double* out) {
          const auto seed = states.begin() + static_cast<std::ptrdiff_t>(order[c] * n);
          std::vector<double> u(seed, seed + static_cast<std::ptrdiff_t>(n)), candidate(n);
          double gu = values[order[c]];
          for (std::uint64_t t = 0; t < length; ++t) {
            if (t > 0) {
              const std::uint64_t index =
                  (static_cast<std::uint64_t>(level + 1) << kLevelShift) + c * length + t;
              bool moved = false;
              for (std::size_t k = 0; k < n; ++k) {
                const double xi = u[k] + normal_quantile(rng.uniform(index, static_cast<std::uint32_t>(k)));
                const double ratio = std::exp(-0.5 * (xi * xi - u[k] * u[k]));
                const bool accept = rng.uniform(index, static_cast<std::uint32_t>(n + k)) < ratio;
                candidate[k] = accept ? xi : u[k];
                moved = moved || accept;
              }
              if (moved) {
                const double gc = failing_nan(counted(g, candidate, out[chain_width - 1]));
                out[chain_width - 2] += 1.0;
                if (gc <= threshold) {
                  u = candidate;
                  gu = gc;
                }
              }
            }
            double* state = out + t * (n + 1);
            std::copy(u.begin(), u.end(), state);
            state[n] = gu;
          }
        });
    for (std::uint64_t c = 0; c < chains; ++c) {
      const double* r = grown.data() + c * chain_width;
      for (std::uint64_t t = 0; t < length; ++t) {
        const double* state = r + t * (n + 1);
        std::copy(state, state + n, states.begin() + static_cast<std::ptrdiff_t>((c * length + t) * n));
        values[c * length + t] = state[n];
      }
      e.evaluations += static_cast<std::uint64_t>(r[chain_width - 2]);
      e.model_failures += static_cast<std::uint64_t>(r[chain_width - 1]);
    }
  }
}

}  // namespace

SamplingEstimate subset_simulation(const StandardLimitState& g, const RareEventOptions& options) {
  options.validate(true);
  RareEventOptions run = options;
  std::uint64_t spent = 0, nan = 0;
  for (;;) {
    SamplingEstimate e = subset_once(g, run);
    spent += e.evaluations;
    nan += e.model_failures;
    e.evaluations = spent;
    e.model_failures = nan;
    if (cov_met(e, options) ||
        spent + 2 * run.samples * static_cast<std::uint64_t>(e.levels) > evaluation_budget(options))
      return e;
    run.samples *= 2;
  }
}

}  // namespace liftdyn::numerics
