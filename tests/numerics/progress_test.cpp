// Tests of the progress reports of parallel loops (include/liftdyn/numerics/progress.hpp) and of
// parallel_for() with a reporter.
#include "liftdyn/numerics/progress.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "liftdyn/numerics/parallel_for.hpp"

namespace liftdyn::numerics {
namespace {

using Calls = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

/// A callback that records its calls and checks they come from the calling thread.
Progress recording(Calls& calls, std::chrono::nanoseconds interval) {
  Progress p;
  p.interval = interval;
  const std::thread::id caller = std::this_thread::get_id();
  p.report = [&calls, caller](std::uint64_t done, std::uint64_t total) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    calls.emplace_back(done, total);
  };
  return p;
}

TEST(Progress, ReportsFromTheCallerMonotoneFromZeroToTheTotal) {
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    Calls calls;
    ProgressReporter reporter(recording(calls, std::chrono::nanoseconds(0)), 1000);
    std::vector<int> hits(1000, 0);
    parallel_for(
        hits.size(), threads,
        [&](std::size_t i) {
          ++hits[i];
          reporter.advance(1);
        },
        reporter);
    for (const int h : hits) ASSERT_EQ(h, 1);
    ASSERT_GE(calls.size(), 2u);
    EXPECT_EQ(calls.front(), std::make_pair(std::uint64_t{0}, std::uint64_t{1000}));
    EXPECT_EQ(calls.back(), std::make_pair(std::uint64_t{1000}, std::uint64_t{1000}));
    for (std::size_t k = 1; k < calls.size(); ++k) {
      EXPECT_GE(calls[k].first, calls[k - 1].first);
      EXPECT_EQ(calls[k].second, 1000u);
    }
  }
}

TEST(Progress, TheIntervalBoundsTheReportsToTheFirstAndTheLast) {
  Calls calls;
  ProgressReporter reporter(recording(calls, std::chrono::hours(1)), 500);
  parallel_for(
      500, 2, [&](std::size_t) { reporter.advance(1); }, reporter);
  EXPECT_EQ(calls, (Calls{{0, 500}, {500, 500}}));
}

TEST(Progress, WithoutACallbackNothingIsCalledAndTheLoopIsUnchanged) {
  ProgressReporter reporter(Progress{}, 100);
  EXPECT_FALSE(reporter.active());
  std::vector<int> hits(100, 0);
  parallel_for(
      hits.size(), 2,
      [&](std::size_t i) {
        ++hits[i];
        reporter.advance(1);
      },
      reporter);
  for (const int h : hits) EXPECT_EQ(h, 1);
  EXPECT_FALSE(reporter.stopped());
}

struct Stop {};

TEST(Progress, ACallbackThatThrowsStopsEveryWorkerAndItsExceptionArrives) {
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    Progress p;
    p.interval = std::chrono::nanoseconds(0);
    int calls = 0;
    p.report = [&](std::uint64_t, std::uint64_t) {
      if (++calls == 3) throw Stop{};
    };
    ProgressReporter reporter(p, 1'000'000);
    std::atomic<std::size_t> evaluated{0};
    EXPECT_THROW(parallel_for(
                     1'000'000, threads,
                     [&](std::size_t) {
                       ++evaluated;
                       reporter.advance(1);
                     },
                     reporter),
                 Stop);
    EXPECT_EQ(calls, 3);
    EXPECT_TRUE(reporter.stopped());
    EXPECT_LT(evaluated.load(), 1'000'000u);  // stopped long before the end
  }
}

TEST(Progress, TheCallerReportsAndCancelsWhileItWaitsForTheOtherThreads) {
  // The caller's items take 1 ms each and do not advance; an item on the other thread runs until it
  // is stopped. Only the caller's waiting loop can report, so the stop proves it reports while it
  // waits.
  Progress p;
  p.interval = std::chrono::milliseconds(5);
  int calls = 0;
  p.report = [&](std::uint64_t, std::uint64_t) {
    if (++calls == 4) throw std::runtime_error("stop");
  };
  ProgressReporter reporter(p, 100);
  const std::thread::id caller = std::this_thread::get_id();
  const auto start = std::chrono::steady_clock::now();
  try {
    parallel_for(
        100, 2,
        [&](std::size_t) {
          if (std::this_thread::get_id() == caller) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            return;
          }
          for (;;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            reporter.advance(0);
          }
        },
        reporter);
    FAIL() << "expected the callback's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "stop");
  }
  EXPECT_EQ(calls, 4);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(Progress, ABlockErrorIsRethrownAndNoFinalReportIsMade) {
  Calls calls;
  ProgressReporter reporter(recording(calls, std::chrono::hours(1)), 10);
  EXPECT_THROW(parallel_for(
                   10, 2,
                   [&](std::size_t i) {
                     if (i == 7) throw std::invalid_argument("item 7");
                     reporter.advance(1);
                   },
                   reporter),
               std::invalid_argument);
  EXPECT_EQ(calls, (Calls{{0, 10}}));
}

TEST(Progress, AStartReportThatThrowsPropagatesFromTheConstructor) {
  Progress p;
  p.report = [](std::uint64_t, std::uint64_t) { throw Stop{}; };
  EXPECT_THROW(ProgressReporter(p, 3), Stop);
}

}  // namespace
}  // namespace liftdyn::numerics
