// Tests of length_profile.hpp: the three kinds, interpolation, minimum and bad input.
#include "liftdyn/crane/length_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace liftdyn::crane {
namespace {

TEST(LengthProfile, ConstantAndConstantSpeed) {
  const LengthProfile c = LengthProfile::constant(7.0);
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(c.length(3.0), 7.0);
  const LengthProfile s = LengthProfile::constant_speed(7.0, -0.5);
  EXPECT_FALSE(s.is_constant());
  EXPECT_DOUBLE_EQ(s.length(2.0), 6.0);
  EXPECT_EQ(s.rate(2.0), -0.5);
  EXPECT_DOUBLE_EQ(s.min_length(4.0), 5.0);
}

TEST(LengthProfile, TableInterpolatesAndHolds) {
  const LengthProfile p = LengthProfile::table({0.0, 2.0, 4.0}, {7.0, 5.0, 6.0});
  EXPECT_DOUBLE_EQ(p.length(1.0), 6.0);
  EXPECT_DOUBLE_EQ(p.rate(1.0), -1.0);
  EXPECT_DOUBLE_EQ(p.rate(3.0), 0.5);
  EXPECT_EQ(p.length(9.0), 6.0);
  EXPECT_EQ(p.rate(9.0), 0.0);
  EXPECT_DOUBLE_EQ(p.min_length(3.0), 5.0);
  EXPECT_DOUBLE_EQ(p.min_length(1.0), 6.0);
}

TEST(LengthProfile, CoversOnlyTheTableSpan) {
  const LengthProfile late = LengthProfile::table({100.0, 200.0}, {7.0, 6.0});
  EXPECT_FALSE(late.covers(5.0));  // starts after t = 0
  EXPECT_DOUBLE_EQ(late.first_time(), 100.0);
  EXPECT_DOUBLE_EQ(late.last_time(), 200.0);
  const LengthProfile short_one = LengthProfile::table({0.0, 0.1}, {7.0, 6.0});
  EXPECT_TRUE(short_one.covers(0.1));
  EXPECT_FALSE(short_one.covers(0.10000001));  // ends before T
  EXPECT_TRUE(LengthProfile::table({-1.0, 10.0}, {7.0, 6.0}).covers(10.0));
  EXPECT_TRUE(LengthProfile::constant(7.0).covers(1e9));
  EXPECT_TRUE(LengthProfile::constant_speed(7.0, -0.1).covers(50.0));
}

TEST(LengthProfile, RejectsBadInput) {
  EXPECT_THROW(LengthProfile::constant(0.0), std::invalid_argument);
  EXPECT_THROW(LengthProfile::constant_speed(7.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(LengthProfile::table({0.0}, {7.0}), std::invalid_argument);
  EXPECT_THROW(LengthProfile::table({0.0, 0.0}, {7.0, 6.0}), std::invalid_argument);
  EXPECT_THROW(LengthProfile::table({0.0, 1.0}, {7.0, -6.0}), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::crane
