// Tests of the deterministic parallel loop (include/liftdyn/numerics/parallel_for.hpp).
#include "liftdyn/numerics/parallel_for.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace liftdyn::numerics {
namespace {

TEST(ParallelFor, EveryIndexOnceWhateverTheThreadCount) {
  for (const int threads : {1, 2, 3, 7, 64}) {
    std::vector<int> hits(1000, 0);
    parallel_for(hits.size(), threads, [&](std::size_t i) { ++hits[i]; });
    for (int h : hits) ASSERT_EQ(h, 1) << threads << " threads";
  }
}

TEST(ParallelFor, AFreeThreadTakesTheNextItemsWhileAnotherIsBusy) {
  // Item 0 waits until every other item has run: under a fixed split into halves, items 1..49 would
  // wait behind it on its thread and the loop would stall; handed out dynamically, the other thread
  // takes them all. (The wait gives up after 10 s so that a regression fails instead of hanging.)
  constexpr std::size_t kItems = 100;
  std::atomic<std::size_t> others_done{0};
  std::atomic<bool> gave_up{false};
  parallel_for(kItems, 2, [&](std::size_t i) {
    if (i != 0) {
      ++others_done;
      return;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (others_done.load() < kItems - 1) {
      if (std::chrono::steady_clock::now() > deadline) {
        gave_up = true;
        return;
      }
      std::this_thread::yield();
    }
  });
  EXPECT_FALSE(gave_up.load());
  EXPECT_EQ(others_done.load(), kItems - 1);
}

TEST(ParallelForChunks, ConsecutiveChunksOfTheGivenSizeCoverTheRangeOnce) {
  for (const int threads : {1, 2, 5}) {
    std::vector<int> hits(103, 0);
    std::vector<std::pair<std::size_t, std::size_t>> chunks;
    std::mutex chunks_mutex;
    parallel_for_chunks(hits.size(), 10, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) ++hits[i];
      const std::lock_guard<std::mutex> lock(chunks_mutex);
      chunks.emplace_back(begin, end);
    });
    for (const int h : hits) ASSERT_EQ(h, 1) << threads << " threads";
    std::sort(chunks.begin(), chunks.end());
    ASSERT_EQ(chunks.size(), 11u);
    for (std::size_t k = 0; k < chunks.size(); ++k) {
      EXPECT_EQ(chunks[k].first, 10 * k);
      EXPECT_EQ(chunks[k].second, std::min<std::size_t>(hits.size(), 10 * (k + 1)));
    }
  }
  EXPECT_THROW(parallel_for_chunks(10, 0, 1, [](std::size_t, std::size_t) {}), std::invalid_argument);
}

TEST(ParallelFor, TheLowestFailingIndexIsRethrownAndEveryIndexBelowItRan) {
  for (const int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 20; ++repeat) {
      const int first = 10 * repeat + 300;
      std::vector<std::atomic<bool>> ran(1000);
      try {
        parallel_for(ran.size(), threads, [&](std::size_t i) {
          ran[i] = true;
          if (i == static_cast<std::size_t>(first) || i == 700) {
            throw std::runtime_error("failed at " + std::to_string(i));
          }
        });
        FAIL() << "expected an exception";
      } catch (const std::runtime_error& e) {
        EXPECT_EQ(e.what(), "failed at " + std::to_string(first)) << threads << " threads";
      }
      for (int i = 0; i < first; ++i) ASSERT_TRUE(ran[static_cast<std::size_t>(i)]) << i;
    }
  }
}

TEST(ResolveThreads, ZeroMeansAllCoresAndCoresAndCountBound) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(resolve_threads(0, 1000, "test"), std::min(cores, 1000));
  EXPECT_EQ(resolve_threads(8, 3, "test"), std::min(cores, 3));
  EXPECT_EQ(resolve_threads(8, 0, "test"), 1);
  EXPECT_EQ(resolve_threads(3000, 1'000'000, "test"), cores);  // no more threads than cores
  EXPECT_EQ(resolve_threads(1, 1000, "test"), 1);
  EXPECT_THROW(resolve_threads(-1, 10, "test"), std::invalid_argument);
}

/// The process's address space in use [bytes] (/proc/self/statm: pages).
std::size_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * 4096;
}

// A thread the system cannot start (here: an address-space limit with room for a few stacks, not for
// 199) is an error naming the thread, not std::terminate; no block has run.
TEST(ParallelForDeathTest, AThreadThatCannotStartIsAnError) {
#ifdef LIFTDYN_SANITIZE_BUILD
  // ASan reserves terabytes of shadow memory and maps a fake stack for every thread: under an
  // address-space limit the runtime itself fails first, so the limit would test it, not parallel_for.
  GTEST_SKIP() << "address-space limits are not meaningful under AddressSanitizer (Release build runs this)";
#endif
  EXPECT_EXIT(
      {
        rlimit limit{};
        getrlimit(RLIMIT_AS, &limit);
        limit.rlim_cur = address_space_in_use() + (std::size_t{64} << 20);
        setrlimit(RLIMIT_AS, &limit);
        std::atomic<int> ran{0};
        try {
          parallel_for(200, 200, [&](std::size_t) { ++ran; });
        } catch (const std::runtime_error& e) {
          const std::string what = e.what();
          std::exit(what.rfind("cannot start thread ", 0) == 0 &&
                            what.find(" of 200 (") != std::string::npos && ran == 0
                        ? 0
                        : 1);
        }
        std::exit(2);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace liftdyn::numerics
