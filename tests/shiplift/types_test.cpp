#include "liftdyn/shiplift/types.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace liftdyn {
namespace {

TEST(Types, StateOrderOfEq15InterleavesVelocityAndPosition) {
  EXPECT_EQ(velocity_index(Dof::kPhi1), 0);
  EXPECT_EQ(position_index(Dof::kPhi1), 1);
  EXPECT_EQ(velocity_index(Dof::kTheta), 6);
  EXPECT_EQ(position_index(Dof::kTheta), 7);
  EXPECT_EQ(position_index(Dof::kY3), kNumStates - 1);
}

TEST(Types, DofNamesAreDistinct) {
  std::set<std::string> names;
  for (int i = 0; i < kNumDof; ++i) names.insert(enum_name(static_cast<Dof>(i)));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kNumDof));
  EXPECT_STREQ(enum_name(Dof::kAlpha), "alpha");
}

}  // namespace
}  // namespace liftdyn
