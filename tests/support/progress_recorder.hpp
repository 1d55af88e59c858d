#pragma once
/// Records the reports of a numerics::Progress and checks what numerics/progress.hpp promises of one
/// loop: every call with the same total, (0, total) first, (total, total) last, done never decreasing.
/// The tests of the loops that report (uncertainty, Sobol, the design batch, sweep) share it.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include "liftdyn/numerics/progress.hpp"

namespace liftdyn::test {

class ProgressRecorder {
 public:
  explicit ProgressRecorder(std::uint64_t total) : total_(total) {}
  ProgressRecorder(const ProgressRecorder&) = delete;
  ProgressRecorder& operator=(const ProgressRecorder&) = delete;

  /// A callback that records every report (interval 0: every chance to report is taken). It refers to
  /// this recorder, which must outlive the loop.
  numerics::Progress progress() {
    numerics::Progress p;
    p.interval = std::chrono::nanoseconds(0);
    p.report = [this](std::uint64_t done, std::uint64_t total) {
      EXPECT_EQ(total, total_);
      done_.push_back(done);
    };
    return p;
  }

  /// The reports of one complete loop, as progress.hpp promises them.
  void expect_complete_run() const {
    ASSERT_GE(done_.size(), 2u);
    EXPECT_EQ(done_.front(), 0u);
    EXPECT_EQ(done_.back(), total_);
    EXPECT_TRUE(std::is_sorted(done_.begin(), done_.end()));
  }

 private:
  std::uint64_t total_;
  std::vector<std::uint64_t> done_;
};

}  // namespace liftdyn::test
