// critical_status.hpp stands alone: it is the first include here, and static_criterion.hpp reaches the
// status through it without critical_distance.hpp.
#include "liftdyn/shiplift/critical_status.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace liftdyn {
namespace {

TEST(CriticalStatus, NamesAreTheOnesTheOutputsPrint) {
  EXPECT_STREQ(enum_name(CriticalStatus::kFound), "found");
  EXPECT_STREQ(enum_name(CriticalStatus::kNoCrossing), "no-crossing");
  EXPECT_STREQ(enum_name(CriticalStatus::kUnstableAtMaximum), "unstable-at-maximum");
  EXPECT_STREQ(enum_name(CriticalStatus::kFailed), "failed");
  EXPECT_EQ(parse_enum<CriticalStatus>("unstable-at-maximum"), CriticalStatus::kUnstableAtMaximum);
  EXPECT_THROW(parse_enum<CriticalStatus>("converged"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
