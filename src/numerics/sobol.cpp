#include "liftdyn/numerics/sobol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "internal/percentile.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/numerics/pareto_tail.hpp"

namespace liftdyn::numerics {
namespace {

constexpr std::uint64_t kMaxBlocks = 256;

/// The indices of a set of blocks (all of them, or a bootstrap draw) with their delta-method
/// standard errors. Each index is a ratio X / D of sums over the blocks, D = n V = Q/2 - S^2/(4n)
/// (S, Q the sums of f and f^2 over A and B, n the rows): X = sum f(B) (f(A_B) - f(A)) for S1 and
/// half the sum of (f(A) - f(A_B))^2 for ST. Its linearisation in the block sums gives block b the
/// influence L_b = (X_b - theta W_b) / D with W_b = sum over the block's rows of ((f(A) - m)^2 +
/// (f(B) - m)^2) / 2, m = S / (2n), and the standard error sqrt(sum_b L_b^2) (the L_b sum to 0).
struct Fit {
  std::vector<double> first, total, first_se, total_se;
  std::vector<std::vector<double>> first_influence, total_influence;  ///< L_b, when asked for.
  double mean = 0.0, variance = 0.0;
  bool ok = false;
};

Fit fit(const std::vector<const SobolBlockSums*>& draw, double reference, double resolution, std::size_t k,
        bool keep_influence) {
  SobolBlockSums s;
  for (const SobolBlockSums* b : draw) s.add(*b);
  Fit r;
  const double n = s.rows;
  if (n < 2.0) return r;
  const double m = (s.sum_a + s.sum_b) / (2.0 * n);
  r.variance = (s.sum_a2 + s.sum_b2) / (2.0 * n) - m * m;
  r.mean = reference + m;
  if (!(r.variance > 0.0) || !(std::sqrt(r.variance) > 10.0 * resolution)) return r;
  r.ok = true;
  const double d = n * r.variance;
  for (std::size_t i = 0; i < k; ++i) {
    r.first.push_back(s.first[i] / d);
    r.total.push_back(0.5 * s.total[i] / d);
  }
  r.first_se.assign(k, 0.0);
  r.total_se.assign(k, 0.0);
  if (keep_influence) {
    r.first_influence.assign(k, {});
    r.total_influence.assign(k, {});
  }
  for (const SobolBlockSums* b : draw) {
    const double w = 0.5 * (b->sum_a2 + b->sum_b2) - m * (b->sum_a + b->sum_b) + m * m * b->rows;
    for (std::size_t i = 0; i < k; ++i) {
      const double lf = (b->first[i] - r.first[i] * w) / d, lt = (0.5 * b->total[i] - r.total[i] * w) / d;
      r.first_se[i] += lf * lf;
      r.total_se[i] += lt * lt;
      if (keep_influence) {
        r.first_influence[i].push_back(lf);
        r.total_influence[i].push_back(lt);
      }
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    r.first_se[i] = std::sqrt(r.first_se[i]);
    r.total_se[i] = std::sqrt(r.total_se[i]);
  }
  return r;
}

/// One index's interval from its point estimate, standard error, block influences and bootstrap
/// pivots t = (theta* - theta) / se* (see sobol.hpp).
SobolIndex interval(double estimate, double se, const std::vector<double>& influence,
                    std::vector<double> pivots, int replicates, std::uint64_t rows) {
  SobolIndex r;
  r.estimate = estimate;
  if (se == 0.0) {  // every block's influence is 0: the index is the same on every row (e.g. 0)
    r.lower = r.upper = estimate;
    return r;
  }
  if (influence.size() < kMinimumParetoValues) {
    r.status = fmt::format("too few rows for an interval: needs >= {}, got {}", kMinimumParetoValues,
                           influence.size());
    return r;
  }
  r.tail_shape = pareto_tail_shape_both(influence);
  const double limit = pareto_shape_threshold(static_cast<double>(influence.size()));
  if (r.tail_shape > limit) {
    r.status = fmt::format(
        "tail too heavy for an interval from {} rows: Pareto k of the rows' influence {:.2f} > {:.2f}", rows,
        r.tail_shape, limit);
    return r;
  }
  if (2 * pivots.size() < static_cast<std::size_t>(replicates)) {
    r.status = "no spread in most bootstrap replicates";
    return r;
  }
  std::sort(pivots.begin(), pivots.end());
  r.lower = estimate - ::liftdyn::detail::percentile(pivots, 0.975) * se;
  r.upper = estimate - ::liftdyn::detail::percentile(pivots, 0.025) * se;
  return r;
}

}  // namespace

std::uint64_t sobol_block_count(std::uint64_t samples) { return std::min(samples, kMaxBlocks); }

std::uint64_t sobol_block_first_row(std::uint64_t samples, std::uint64_t block) {
  return samples * block / sobol_block_count(samples);
}

void SobolBlockSums::add(const SobolBlockSums& o) {
  rows += o.rows;
  excluded += o.excluded;
  sum_a += o.sum_a;
  sum_a2 += o.sum_a2;
  sum_b += o.sum_b;
  sum_b2 += o.sum_b2;
  if (first.empty()) {
    first.assign(o.first.size(), 0.0);
    total.assign(o.total.size(), 0.0);
  }
  for (std::size_t i = 0; i < o.first.size(); ++i) {
    first[i] += o.first[i];
    total[i] += o.total[i];
  }
}

SobolBlockSums sobol_block(const SobolPlan& plan, const SobolModel& model, std::uint64_t block,
                           ProgressReporter* progress) {
  const std::uint64_t blocks = sobol_block_count(plan.samples);
  if (plan.samples < 2 || plan.dimensions < 1 || block >= blocks) {
    throw std::invalid_argument("sobol: needs samples >= 2, dimensions >= 1 and a block in range");
  }
  const auto k = static_cast<std::size_t>(plan.dimensions);
  const CounterRng rng(plan.seed);
  SobolBlockSums s;
  s.first.assign(k, 0.0);
  s.total.assign(k, 0.0);
  std::vector<double> ua(k), ub(k), uab(k), fab(k);
  const std::uint64_t begin = sobol_block_first_row(plan.samples, block),
                      end = sobol_block_first_row(plan.samples, block + 1);
  for (std::uint64_t j = begin; j < end; ++j) {
    for (std::size_t i = 0; i < k; ++i) {
      ua[i] = rng.uniform(j, static_cast<std::uint32_t>(i));
      ub[i] = rng.uniform(j, static_cast<std::uint32_t>(k + i));
    }
    double fa = 0.0, fb = 0.0;
    bool ok = model(ua, fa) && model(ub, fb);
    for (std::size_t i = 0; ok && i < k; ++i) {
      uab = ua;
      uab[i] = ub[i];
      ok = model(uab, fab[i]);
    }
    if (progress != nullptr) progress->advance(1);
    if (!ok) {
      s.excluded += 1.0;
      continue;
    }
    fa -= plan.reference;
    fb -= plan.reference;
    s.rows += 1.0;
    s.sum_a += fa;
    s.sum_a2 += fa * fa;
    s.sum_b += fb;
    s.sum_b2 += fb * fb;
    for (std::size_t i = 0; i < k; ++i) {
      const double fi = fab[i] - plan.reference;
      s.first[i] += fb * (fi - fa);
      s.total[i] += (fa - fi) * (fa - fi);
    }
  }
  return s;
}

SobolResult sobol_indices(const SobolPlan& plan, const std::vector<SobolBlockSums>& blocks) {
  if (blocks.size() != sobol_block_count(plan.samples) || plan.bootstrap < 10) {
    throw std::invalid_argument("sobol: every block is needed and bootstrap must be >= 10, got " +
                                std::to_string(plan.bootstrap));
  }
  const auto k = static_cast<std::size_t>(plan.dimensions);
  std::vector<const SobolBlockSums*> all;
  for (const auto& b : blocks) all.push_back(&b);
  SobolResult result;
  for (const SobolBlockSums* b : all) {
    result.rows += static_cast<std::uint64_t>(b->rows);
    result.excluded += static_cast<std::uint64_t>(b->excluded);
  }
  const Fit point = fit(all, plan.reference, plan.resolution, k, true);
  result.mean = point.mean;
  result.variance = point.variance;
  if (!point.ok) {
    if (result.rows < 2) {
      result.status = SobolStatus::kTooFewRows;
      result.message = "no variance: fewer than 2 rows with a value";
    } else if (!(point.variance > 0.0)) {
      result.status = SobolStatus::kNoVariance;
      result.message = "no variance: the model value is the same on every row";
    } else {
      result.status = SobolStatus::kVarianceNotResolved;
      result.message = fmt::format(
          "variance not resolved: the sd of f, {:.3g}, is within 10 x the model's "
          "accuracy {:.3g}",
          std::sqrt(point.variance), plan.resolution);
    }
    return result;
  }
  result.status = SobolStatus::kOk;
  result.message = "ok";
  const auto nb = static_cast<std::uint64_t>(blocks.size());
  // Replicate r draws block floor(u nb) for draw d with u = u(seed, r nb + d, 2k): a stream the
  // sampling does not use.
  const CounterRng rng(plan.seed);
  std::vector<std::vector<double>> first(k), total(k);
  std::vector<const SobolBlockSums*> draw(nb);
  for (int r = 0; r < plan.bootstrap; ++r) {
    for (std::uint64_t d = 0; d < nb; ++d) {
      const double u = rng.uniform(static_cast<std::uint64_t>(r) * nb + d, static_cast<std::uint32_t>(2 * k));
      draw[d] = all[std::min<std::uint64_t>(nb - 1, static_cast<std::uint64_t>(u * static_cast<double>(nb)))];
    }
    const Fit e = fit(draw, plan.reference, plan.resolution, k, false);
    if (!e.ok) continue;
    for (std::size_t i = 0; i < k; ++i) {
      if (e.first_se[i] > 0.0) first[i].push_back((e.first[i] - point.first[i]) / e.first_se[i]);
      if (e.total_se[i] > 0.0) total[i].push_back((e.total[i] - point.total[i]) / e.total_se[i]);
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    result.first.push_back(interval(point.first[i], point.first_se[i], point.first_influence[i],
                                    std::move(first[i]), plan.bootstrap, result.rows));
    result.total.push_back(interval(point.total[i], point.total_se[i], point.total_influence[i],
                                    std::move(total[i]), plan.bootstrap, result.rows));
  }
  return result;
}

std::vector<double> sobol_block_numbers(const std::vector<SobolBlockSums>& blocks) {
  std::vector<double> numbers;
  for (const SobolBlockSums& b : blocks) {
    numbers.insert(numbers.end(), {b.rows, b.excluded, b.sum_a, b.sum_a2, b.sum_b, b.sum_b2});
    numbers.insert(numbers.end(), b.first.begin(), b.first.end());
    numbers.insert(numbers.end(), b.total.begin(), b.total.end());
  }
  return numbers;
}

std::vector<SobolBlockSums> sobol_blocks_from_numbers(const std::vector<double>& numbers, std::size_t k) {
  const std::size_t stride = 6 + 2 * k;
  if (numbers.size() % stride != 0)
    throw std::invalid_argument(
        fmt::format("sobol: {} numbers are no whole blocks of {}", numbers.size(), stride));
  std::vector<SobolBlockSums> blocks;
  for (auto at = numbers.begin(); at != numbers.end(); at += static_cast<std::ptrdiff_t>(stride)) {
    SobolBlockSums b;
    b.rows = at[0];
    b.excluded = at[1];
    b.sum_a = at[2];
    b.sum_a2 = at[3];
    b.sum_b = at[4];
    b.sum_b2 = at[5];
    b.first.assign(at + 6, at + 6 + static_cast<std::ptrdiff_t>(k));
    b.total.assign(at + 6 + static_cast<std::ptrdiff_t>(k), at + static_cast<std::ptrdiff_t>(stride));
    blocks.push_back(std::move(b));
  }
  return blocks;
}

}  // namespace liftdyn::numerics
