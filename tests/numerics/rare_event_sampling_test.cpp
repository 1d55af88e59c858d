#include "liftdyn/numerics/rare_event_sampling.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "liftdyn/numerics/binomial.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "support/standard_limit_states.hpp"

namespace liftdyn::numerics {
namespace {

using testing::linear_limit_state;

RareEventOptions options(std::uint64_t samples, std::uint64_t seed, int threads = 1) {
  RareEventOptions o;
  o.samples = samples;
  o.seed = seed;
  o.threads = threads;
  return o;
}

bool covers(const SamplingEstimate& e, double exact) {
  return e.lower && e.upper && *e.lower <= exact && exact <= *e.upper;
}

/// The fewest covering runs of `runs` consistent with coverage 0.95: the 0.1 % quantile of
/// Binomial(runs, 0.95) (a band test that fails 1 time in 1000 for a correct interval).
std::uint64_t least_covering(std::uint64_t runs) {
  std::uint64_t k = 0;
  while (binomial_cdf(k, runs, 0.95) < 1e-3) ++k;
  return k;
}

TEST(RareEventSampling, EachMethodAgreesWithAnExactPfOfAbout1e3) {
  const StandardLimitState g = linear_limit_state(3.0, {1.0, 1.0, -0.5});
  const double exact = normal_cdf(-3.0);
  const SamplingEstimate mc = monte_carlo(g, options(400000, 1));
  ASSERT_TRUE(mc.pf);
  EXPECT_TRUE(covers(mc, exact)) << *mc.pf;
  EXPECT_NEAR(*mc.cov, std::sqrt((1 - exact) / (400000 * exact)), 0.1 * *mc.cov);
  const auto point = form(g).points[0].u;
  const SamplingEstimate is = importance_sampling(g, {point}, options(2000, 1));
  EXPECT_TRUE(covers(is, exact)) << *is.pf;
  EXPECT_LT(*is.cov, 0.05);  // centred at the design point: ~1.3 / sqrt(N) for a half-space
  const SamplingEstimate ss = subset_simulation(g, options(2000, 1));
  EXPECT_TRUE(covers(ss, exact)) << *ss.pf;
  EXPECT_GE(ss.levels, 3);
  EXPECT_EQ(ss.thresholds.size(), static_cast<std::size_t>(ss.levels - 1));
}

TEST(RareEventSampling, SubsetAndImportanceResolveAnExactPfOf1e6) {
  const StandardLimitState g = linear_limit_state(4.753424, {2.0, -1.0, 1.0, 0.5});
  const double exact = normal_cdf(-4.753424);  // 1.0e-6
  const SamplingEstimate ss = subset_simulation(g, options(5000, 3));
  ASSERT_TRUE(ss.pf);
  EXPECT_TRUE(covers(ss, exact)) << *ss.pf << " [" << *ss.lower << ", " << *ss.upper << "]";
  EXPECT_LT(*ss.cov, 0.3);
  const SamplingEstimate is = importance_sampling(g, {form(g).points[0].u}, options(5000, 3));
  EXPECT_TRUE(covers(is, exact));
}

TEST(RareEventSampling, IntervalsCoverAtTheirNominalRateOver200Seeds) {
  const StandardLimitState g = linear_limit_state(2.5, {1.0, -1.0});
  const double exact = normal_cdf(-2.5);  // 6.2e-3
  const auto point = form(g).points[0].u;
  const std::uint64_t runs = 200, least = least_covering(runs);
  std::uint64_t mc = 0, is = 0, ss = 0;
  for (std::uint64_t seed = 0; seed < runs; ++seed) {
    mc += covers(monte_carlo(g, options(4000, seed)), exact);
    is += covers(importance_sampling(g, {point}, options(200, seed)), exact);
    ss += covers(subset_simulation(g, options(500, seed)), exact);
  }
  std::printf("coverage over %llu seeds (least consistent with 95 %%: %llu): MC %llu, IS %llu, subset %llu\n",
              static_cast<unsigned long long>(runs), static_cast<unsigned long long>(least),
              static_cast<unsigned long long>(mc), static_cast<unsigned long long>(is),
              static_cast<unsigned long long>(ss));
  EXPECT_GE(mc, least);
  EXPECT_GE(is, least);
  EXPECT_GE(ss, least);
}

TEST(RareEventSampling, ResultsAreBitIdenticalForAnyThreadCount) {
  const StandardLimitState g = linear_limit_state(3.0, {1.0, 2.0});
  const auto point = form(g).points[0].u;
  for (int threads : {2, 3}) {
    const SamplingEstimate a = monte_carlo(g, options(3000, 9, 1)),
                           b = monte_carlo(g, options(3000, 9, threads));
    EXPECT_EQ(a.failures, b.failures);
    const SamplingEstimate c = importance_sampling(g, {point}, options(3000, 9, 1));
    const SamplingEstimate d = importance_sampling(g, {point}, options(3000, 9, threads));
    EXPECT_EQ(*c.pf, *d.pf);
    EXPECT_EQ(*c.cov, *d.cov);
    const SamplingEstimate e = subset_simulation(g, options(1000, 9, 1));
    const SamplingEstimate f = subset_simulation(g, options(1000, 9, threads));
    EXPECT_EQ(*e.pf, *f.pf);
    EXPECT_EQ(*e.cov, *f.cov);
    EXPECT_EQ(e.evaluations, f.evaluations);
  }
}

/// `size` processes played by threads: a rendezvous all-gather, each process's range its share of the
/// units (as the program's MPI ranks split them).
class FakeWorld {
 public:
  explicit FakeWorld(int size) : size_(size), parts_(static_cast<std::size_t>(size)) {}
  WorkSharing sharing(int rank) {
    WorkSharing w;
    w.range = [this, rank](std::uint64_t count) {
      const auto r = static_cast<std::uint64_t>(rank), n = static_cast<std::uint64_t>(size_);
      return std::pair<std::uint64_t, std::uint64_t>{count * r / n, count * (r + 1) / n};
    };
    w.all_gather = [this, rank](const std::vector<double>& mine) {
      std::unique_lock<std::mutex> lock(mutex_);
      const std::uint64_t round = round_;
      parts_[static_cast<std::size_t>(rank)] = mine;
      if (++arrived_ == size_) {
        result_.clear();
        for (const auto& p : parts_) result_.insert(result_.end(), p.begin(), p.end());
        arrived_ = 0;
        ++round_;
        ready_.notify_all();
      } else {
        ready_.wait(lock, [&] { return round_ != round; });
      }
      return result_;  // copied under the lock, before the next round can start
    };
    return w;
  }

 private:
  int size_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::vector<double>> parts_;
  std::vector<double> result_;
  int arrived_ = 0;
  std::uint64_t round_ = 0;
};

TEST(RareEventSampling, SharedOverProcessesEachComputesItsPartAndAllHoldTheSameBits) {
  // Counting g's calls per process: each of two processes evaluates about half the samples, and both
  // return the one-process estimate bit for bit (for the rounds of --target-cov too).
  std::atomic<std::uint64_t> calls[2] = {{0}, {0}};
  auto counted_g = [&](int rank) {
    StandardLimitState g = linear_limit_state(2.7, {1.0, 2.0, -0.5});
    StandardLimitState c = g;
    c.value = [g, &calls, rank](const std::vector<double>& u) {
      ++calls[rank];
      return g.value(u);
    };
    return c;
  };
  const StandardLimitState g = linear_limit_state(2.7, {1.0, 2.0, -0.5});
  const auto point = form(g).points[0].u;
  RareEventOptions mc = options(4000, 3, 1), is = options(3000, 3, 2), ss = options(1000, 3, 1);
  mc.target_cov = 0.1;
  const SamplingEstimate mc1 = monte_carlo(g, mc), is1 = importance_sampling(g, {point}, is),
                         ss1 = subset_simulation(g, ss);
  FakeWorld world(2);
  SamplingEstimate mc2[2], is2[2], ss2[2];
  std::thread processes[2];
  for (int rank = 0; rank < 2; ++rank) {
    processes[rank] = std::thread([&, rank] {
      const StandardLimitState mine = counted_g(rank);
      RareEventOptions m = mc, i = is, s = ss;
      m.sharing = i.sharing = s.sharing = world.sharing(rank);
      mc2[rank] = monte_carlo(mine, m);
      is2[rank] = importance_sampling(mine, {point}, i);
      ss2[rank] = subset_simulation(mine, s);
    });
  }
  for (std::thread& p : processes) p.join();
  for (int rank = 0; rank < 2; ++rank) {
    EXPECT_EQ(*mc2[rank].pf, *mc1.pf);
    EXPECT_EQ(*mc2[rank].cov, *mc1.cov);
    EXPECT_EQ(mc2[rank].evaluations, mc1.evaluations);
    EXPECT_EQ(*is2[rank].pf, *is1.pf);
    EXPECT_EQ(*is2[rank].cov, *is1.cov);
    EXPECT_EQ(*ss2[rank].pf, *ss1.pf);
    EXPECT_EQ(*ss2[rank].cov, *ss1.cov);
    EXPECT_EQ(ss2[rank].evaluations, ss1.evaluations);
    EXPECT_EQ(ss2[rank].thresholds, ss1.thresholds);
  }
  const std::uint64_t total = mc1.evaluations + is1.evaluations + ss1.evaluations;
  EXPECT_EQ(calls[0] + calls[1], total);
  for (int rank = 0; rank < 2; ++rank) {
    EXPECT_GT(calls[rank], 0.4 * static_cast<double>(total)) << rank;
    EXPECT_LT(calls[rank], 0.6 * static_cast<double>(total)) << rank;
  }
}

TEST(RareEventSampling, NoFailingSampleIsBelowResolutionNeverZero) {
  const StandardLimitState g = linear_limit_state(10.0, {1.0});
  const SamplingEstimate mc = monte_carlo(g, options(1000, 1));
  EXPECT_EQ(mc.status, SamplingStatus::kBelowResolution);
  EXPECT_FALSE(mc.pf);
  ASSERT_TRUE(mc.upper);
  EXPECT_NEAR(*mc.upper, 1.0 - std::pow(0.025, 1.0 / 1000), 1e-9);  // Clopper-Pearson, k = 0
  RareEventOptions few = options(100, 1);
  few.max_levels = 3;
  const SamplingEstimate ss = subset_simulation(g, few);
  EXPECT_EQ(ss.status, SamplingStatus::kBelowResolution);
  EXPECT_FALSE(ss.pf);
  EXPECT_EQ(ss.levels, 3);
}

TEST(RareEventSampling, EverySampleFailing) {
  const StandardLimitState g = linear_limit_state(-40.0, {1.0});
  const SamplingEstimate mc = monte_carlo(g, options(100, 1));
  EXPECT_EQ(mc.status, SamplingStatus::kAllFail);
  EXPECT_EQ(*mc.pf, 1.0);
  const SamplingEstimate ss = subset_simulation(g, options(100, 1));
  EXPECT_EQ(ss.status, SamplingStatus::kAllFail);
  EXPECT_EQ(ss.levels, 1);
}

TEST(RareEventSampling, TargetCovAddsRoundsUntilMet) {
  const StandardLimitState g = linear_limit_state(2.0, {1.0});
  RareEventOptions o = options(1000, 4);
  o.target_cov = 0.02;
  const SamplingEstimate mc = monte_carlo(g, o);
  EXPECT_LE(*mc.cov, 0.02);
  EXPECT_GT(mc.evaluations, 1000u);
  EXPECT_EQ(mc.evaluations % 1000, 0u);
  o.target_cov = 0.05;
  const SamplingEstimate ss = subset_simulation(g, o);
  EXPECT_LE(*ss.cov, 0.05);
  o.target_cov = 1e-6;  // unreachable within the budget: stops there
  o.max_samples = 5000;
  EXPECT_LE(monte_carlo(g, o).evaluations, 5000u);
}

TEST(RareEventSampling, BadOptionsNameTheField) {
  const StandardLimitState g = linear_limit_state(2.0, {1.0});
  try {
    subset_simulation(g, options(105, 1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multiple of 10"), std::string::npos) << e.what();
  }
  RareEventOptions o = options(100, 1);
  o.target_cov = -1;
  EXPECT_THROW(monte_carlo(g, o), std::invalid_argument);
  EXPECT_THROW(monte_carlo(g, options(0, 1)), std::invalid_argument);
  EXPECT_THROW(importance_sampling(g, {}, options(10, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::numerics
