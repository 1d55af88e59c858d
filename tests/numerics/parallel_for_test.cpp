// Tests of the deterministic parallel loop (include/liftdyn/numerics/parallel_for.hpp).
#include "liftdyn/numerics/parallel_for.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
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

TEST(ParallelFor, BlocksAreContiguousAndFixed) {
  // Block k of 3 over 10 items is [10 k / 3, 10 (k + 1) / 3): the thread that runs an index is fixed.
  std::vector<std::thread::id> owner(10);
  parallel_for(owner.size(), 3, [&](std::size_t i) { owner[i] = std::this_thread::get_id(); });
  EXPECT_EQ(owner[0], owner[2]);
  EXPECT_NE(owner[2], owner[3]);
  EXPECT_EQ(owner[3], owner[5]);
  EXPECT_NE(owner[5], owner[6]);
  EXPECT_EQ(owner[6], owner[9]);
  EXPECT_EQ(owner[0], std::this_thread::get_id());  // the caller runs block 0
}

TEST(ParallelFor, ExceptionOfTheLowestBlockIsRethrown) {
  try {
    parallel_for(100, 4, [](std::size_t i) {
      if (i == 10 || i == 90) throw std::runtime_error("failed at " + std::to_string(i));
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "failed at 10");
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
