#include "liftdyn/numerics/sobol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "internal/percentile.hpp"
#include "liftdyn/numerics/counter_rng.hpp"

namespace liftdyn::numerics {
namespace {

constexpr std::uint64_t kMaxBlocks = 256;

struct Indices {
  std::vector<double> first, total;
  double mean = 0.0, variance = 0.0;
  bool ok = false;
};

Indices estimate(const SobolBlockSums& s, double reference, double resolution) {
  Indices r;
  const double n = s.rows;
  if (n < 2.0) return r;
  const double mean = (s.sum_a + s.sum_b) / (2.0 * n);
  r.variance = (s.sum_a2 + s.sum_b2) / (2.0 * n) - mean * mean;
  r.mean = reference + mean;
  if (!(r.variance > 0.0) || !(std::sqrt(r.variance) > 10.0 * resolution)) return r;
  r.ok = true;
  for (std::size_t i = 0; i < s.first.size(); ++i) {
    r.first.push_back(s.first[i] / n / r.variance);
    r.total.push_back(s.total[i] / (2.0 * n) / r.variance);
  }
  return r;
}

}  // namespace

std::uint64_t sobol_block_count(std::uint64_t samples) { return std::min(samples, kMaxBlocks); }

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
  const std::uint64_t begin = plan.samples * block / blocks, end = plan.samples * (block + 1) / blocks;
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
  SobolBlockSums all;
  for (const auto& b : blocks) all.add(b);
  SobolResult result;
  result.rows = static_cast<std::uint64_t>(all.rows);
  result.excluded = static_cast<std::uint64_t>(all.excluded);
  const Indices point = estimate(all, plan.reference, plan.resolution);
  result.mean = point.mean;
  result.variance = point.variance;
  result.ok = point.ok;
  if (!point.ok) {
    if (all.rows < 2.0) {
      result.status = "no variance: fewer than 2 rows with a value";
    } else if (!(point.variance > 0.0)) {
      result.status = "no variance: the model value is the same on every row";
    } else {
      result.status = fmt::format(
          "variance not resolved: the sd of f, {:.3g}, is within 10 x the model's "
          "accuracy {:.3g}",
          std::sqrt(point.variance), plan.resolution);
    }
    return result;
  }
  result.status = "ok";
  const auto k = static_cast<std::size_t>(plan.dimensions);
  const auto nb = static_cast<std::uint64_t>(blocks.size());
  // Replicate r draws block floor(u nb) for draw d with u = u(seed, r nb + d, 2k): a stream the
  // sampling does not use.
  const CounterRng rng(plan.seed);
  std::vector<std::vector<double>> first(k), total(k);
  for (int r = 0; r < plan.bootstrap; ++r) {
    SobolBlockSums resample;
    for (std::uint64_t d = 0; d < nb; ++d) {
      const double u = rng.uniform(static_cast<std::uint64_t>(r) * nb + d, static_cast<std::uint32_t>(2 * k));
      resample.add(
          blocks[std::min<std::uint64_t>(nb - 1, static_cast<std::uint64_t>(u * static_cast<double>(nb)))]);
    }
    const Indices e = estimate(resample, plan.reference, plan.resolution);
    if (!e.ok) continue;
    for (std::size_t i = 0; i < k; ++i) {
      first[i].push_back(e.first[i]);
      total[i].push_back(e.total[i]);
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    std::sort(first[i].begin(), first[i].end());
    std::sort(total[i].begin(), total[i].end());
    const bool any = !first[i].empty();
    result.first.push_back({point.first[i],
                            any ? ::liftdyn::detail::percentile(first[i], 0.025) : point.first[i],
                            any ? ::liftdyn::detail::percentile(first[i], 0.975) : point.first[i]});
    result.total.push_back({point.total[i],
                            any ? ::liftdyn::detail::percentile(total[i], 0.025) : point.total[i],
                            any ? ::liftdyn::detail::percentile(total[i], 0.975) : point.total[i]});
  }
  return result;
}

}  // namespace liftdyn::numerics
