#include "liftdyn/numerics/moment_bootstrap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "internal/percentile.hpp"

namespace liftdyn::numerics {
namespace {

struct Pivots {
  double mean = 0.0, sd = 0.0, mean_se = 0.0, log_sd_se = 0.0;
  bool ok = false;  ///< n >= 2 and s > 0
};

Pivots pivots(const MomentSums& s) {
  Pivots p;
  const double n = s.count;
  if (n < 2.0) return p;
  const double mu = s.s1 / n;
  const double m2 = std::max(0.0, s.s2 / n - mu * mu);
  const double m4 = s.s4 / n - 4.0 * mu * s.s3 / n + 6.0 * mu * mu * s.s2 / n - 3.0 * mu * mu * mu * mu;
  p.mean = mu;
  p.sd = std::sqrt(m2 * n / (n - 1.0));
  if (!(m2 > 0.0)) return p;
  // kappa >= 1 for any sample, so kappa - (n - 3) / (n - 1) >= 2 / (n - 1); the max guards rounding.
  const double excess = std::max(m4 / (m2 * m2) - (n - 3.0) / (n - 1.0), 2.0 / (n - 1.0));
  p.mean_se = p.sd / std::sqrt(n);
  p.log_sd_se = 0.5 * std::sqrt(excess / n);
  p.ok = true;
  return p;
}

}  // namespace

void MomentSums::add(double d) {
  const double d2 = d * d;
  count += 1.0;
  s1 += d;
  s2 += d2;
  s3 += d2 * d;
  s4 += d2 * d2;
}

void MomentSums::add(const MomentSums& o) {
  count += o.count;
  s1 += o.s1;
  s2 += o.s2;
  s3 += o.s3;
  s4 += o.s4;
}

MomentIntervals moment_intervals(const std::vector<MomentSums>& blocks, double reference,
                                 const CounterRng& rng, std::uint32_t stream, int replicates) {
  if (replicates < 100)
    throw std::invalid_argument(fmt::format("bootstrap replicates must be >= 100, got {}", replicates));
  MomentSums all;
  for (const MomentSums& b : blocks) all.add(b);
  MomentIntervals r;
  const Pivots point = pivots(all);
  if (all.count >= 1.0) r.mean.value = reference + point.mean;
  if (all.count >= 2.0) r.sd.value = point.sd;
  if (all.count < kMinimumBootstrapValues) {
    r.status = fmt::format("too few samples: the intervals need >= {:.0f}, got {:.0f}",
                           kMinimumBootstrapValues, all.count);
    return r;
  }
  if (!point.ok) {
    r.status = "no spread: every value is equal";
    return r;
  }
  const auto nb = static_cast<std::uint64_t>(blocks.size());
  std::vector<double> t_mean, t_sd;
  for (int rep = 0; rep < replicates; ++rep) {
    MomentSums resample;
    for (std::uint64_t d = 0; d < nb; ++d) {
      const double u = rng.uniform(static_cast<std::uint64_t>(rep) * nb + d, stream);
      resample.add(blocks[std::min(nb - 1, static_cast<std::uint64_t>(u * static_cast<double>(nb)))]);
    }
    const Pivots e = pivots(resample);
    if (!e.ok) continue;  // a replicate without spread has no pivot
    t_mean.push_back((e.mean - point.mean) / e.mean_se);
    t_sd.push_back((std::log(e.sd) - std::log(point.sd)) / e.log_sd_se);
  }
  if (2 * t_mean.size() < static_cast<std::size_t>(replicates)) {
    r.status = "no spread in most bootstrap replicates";
    return r;
  }
  std::sort(t_mean.begin(), t_mean.end());
  std::sort(t_sd.begin(), t_sd.end());
  r.mean.lower = reference + point.mean - ::liftdyn::detail::percentile(t_mean, 0.975) * point.mean_se;
  r.mean.upper = reference + point.mean - ::liftdyn::detail::percentile(t_mean, 0.025) * point.mean_se;
  r.sd.lower = point.sd * std::exp(-::liftdyn::detail::percentile(t_sd, 0.975) * point.log_sd_se);
  r.sd.upper = point.sd * std::exp(-::liftdyn::detail::percentile(t_sd, 0.025) * point.log_sd_se);
  r.status = "ok";
  return r;
}

}  // namespace liftdyn::numerics
