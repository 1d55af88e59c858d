// Tests of the evenly spaced grids (include/liftdyn/numerics/grid.hpp).
#include "liftdyn/numerics/grid.hpp"

#include <gtest/gtest.h>

namespace liftdyn::numerics {
namespace {

TEST(TimeGrid, CoversZeroToEndTime) {
  EXPECT_EQ(time_grid_size(500.0, 0.1), 5001);  // 500 / 0.1 rounds to 4999.999...; the slack keeps t_end
  EXPECT_EQ(time_grid_point(5000, 500.0, 0.1), 500.0);
  EXPECT_EQ(time_grid_size(1.05, 0.1), 11);  // t = 0 .. 1.0; t_end = 1.05 is not on the grid
  EXPECT_DOUBLE_EQ(time_grid_point(10, 1.05, 0.1), 1.0);
  EXPECT_EQ(time_grid_size(0.0, 0.1), 1);
}

TEST(ParameterGrid, PinsBothEnds) {
  // Fig. 6's rope diameters: 0.032 + (0.08 - 0.032) * 96 / 96 rounds to 0.08000000000000002, so the
  // formula alone misses the end of the range; the grid must end exactly at `to`.
  EXPECT_NE(0.032 + (0.08 - 0.032) * 96.0 / 96.0, 0.08);
  EXPECT_EQ(grid_point(0.032, 0.08, 96, 97), 0.08);
  EXPECT_EQ(grid_point(0.032, 0.08, 0, 97), 0.032);
  EXPECT_DOUBLE_EQ(grid_point(0.0, 1.0, 1, 5), 0.25);
  EXPECT_EQ(grid_point(-2.0, 2.0, 0, 1), -2.0);
}

}  // namespace
}  // namespace liftdyn::numerics
