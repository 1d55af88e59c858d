#include "liftdyn/numerics/dual.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace liftdyn::numerics {
namespace {

TEST(Dual, ArithmeticAndSqrtCarryExactDerivatives) {
  const auto x = Dual<2>::variable(3.0, 0), y = Dual<2>::variable(2.0, 1);
  const Dual<2> f = sqrt(x * x * y + 1.0) / (x - y) - 2.0 * y;  // sqrt(19) / 1 - 4
  const double s = std::sqrt(19.0);
  EXPECT_DOUBLE_EQ(f.v, s - 4.0);
  EXPECT_NEAR(f.d[0], (2 * 3.0 * 2.0 / (2 * s)) - s, 1e-14);
  EXPECT_NEAR(f.d[1], (9.0 / (2 * s)) + s - 2.0, 1e-14);
}

TEST(Dual, ValueOfPivotsOnTheRealPart) {
  EXPECT_EQ(value_of(std::complex<double>(2.0, 1e-30)), 2.0);
  EXPECT_EQ(value_of(Dual<3>::variable(4.0, 2)), 4.0);
  EXPECT_EQ(Dual<3>::variable(4.0, 2).d[2], 1.0);
}

TEST(Dual, IsZeroLooksAtEveryPart) {
  EXPECT_TRUE(is_zero(Dual<3>(0.0)));
  EXPECT_FALSE(is_zero(Dual<3>::variable(0.0, 1)));  // value 0, derivative 1
  EXPECT_FALSE(is_zero(Dual<3>(1e-300)));
  EXPECT_TRUE(is_zero(0.0));
  EXPECT_FALSE(is_zero(-1e-320));
  EXPECT_TRUE(is_zero(0.0L));
  EXPECT_FALSE(is_zero(std::complex<double>(0.0, 1e-30)));
  EXPECT_TRUE(is_zero(std::complex<double>(0.0, 0.0)));
}

}  // namespace
}  // namespace liftdyn::numerics
