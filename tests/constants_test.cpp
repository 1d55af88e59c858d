// Tests of the shared constants (include/liftdyn/constants.hpp).
#include "liftdyn/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace liftdyn {
namespace {

TEST(Constants, PiGravityAndDegree) {
  EXPECT_EQ(kPi, std::acos(-1.0));       // the double nearest to pi both ways
  EXPECT_EQ(kStandardGravity, 9.80665);  // exact by definition (CGPM 1901)
  EXPECT_DOUBLE_EQ(180.0 * kRadiansPerDegree, kPi);
}

}  // namespace
}  // namespace liftdyn
