// The umbrella headers compile on their own and expose both modules.
#include <gtest/gtest.h>

#include <cmath>

#include "liftdyn/liftdyn.hpp"

namespace liftdyn {
namespace {

TEST(Umbrella, ExposesShipLiftAndCraneModules) {
  EXPECT_EQ(kNumStates, 14);
  EXPECT_STREQ(enum_name(ModelVariant::kEq12), "eq12");
  EXPECT_NEAR(crane::Pendulum{7.0}.period(), 2.0 * kPi * std::sqrt(7.0 / kStandardGravity), 1e-12);
}

TEST(Umbrella, ExposesTheReportLayer) {
  EXPECT_EQ(report::fill_template("{{x}}", {{"x", "1"}}, "t"), "1");
  EXPECT_EQ(report::bundled_published_values().value("p1.sec4.a_cr_damped"), 17.18);
}

}  // namespace
}  // namespace liftdyn
