#include "liftdyn/numerics/work_limits.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace liftdyn::numerics {
namespace {

std::string message(void (*f)()) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorkLimits, GridPointsWithinTheLimitPass) {
  EXPECT_NO_THROW(require_grid_points("steps", 2));
  EXPECT_NO_THROW(require_grid_points("steps", kMaxGridPoints));
}

TEST(WorkLimits, GridPointsOutsideAreRefusedWithTheirCount) {
  EXPECT_THROW(require_grid_points("steps", 1), std::invalid_argument);
  EXPECT_THROW(require_grid_points("steps", kMaxGridPoints + 1), std::invalid_argument);
  const std::string e = message([] { require_grid_points("steps", 2147483647); });
  EXPECT_NE(e.find("steps must be >= 2 and <= 1000000"), std::string::npos) << e;
  EXPECT_NE(e.find("got 2147483647"), std::string::npos) << e;
}

TEST(WorkLimits, SimulationSamplesAreCountedInDouble) {
  EXPECT_NO_THROW(require_simulation_samples(500.0, 0.1));
  EXPECT_NO_THROW(require_simulation_samples((kMaxSimulationSamples - 1) * 1.0, 1.0));
  EXPECT_THROW(require_simulation_samples(kMaxSimulationSamples * 1.0, 1.0), std::invalid_argument);
  // 1e-300: t_end / dt = 5e302 would overflow any integer type.
  const std::string e = message([] { require_simulation_samples(500.0, 1e-300); });
  EXPECT_NE(e.find("t_end = 500 s with dt = 1e-300 s would give 5e+302 output samples"), std::string::npos)
      << e;
  EXPECT_NE(message([] { require_simulation_samples(1e12, 0.1); }).find("1e+13 output samples"),
            std::string::npos);
}

TEST(WorkLimits, SamplesAboveTheLimitAreRefusedWithTheirCountAndTheWayToRaiseIt) {
  EXPECT_NO_THROW(require_samples(kDefaultMaxSamples, kDefaultMaxSamples));
  EXPECT_NO_THROW(require_samples(2 * kDefaultMaxSamples, 2 * kDefaultMaxSamples));
  std::string e;
  try {
    require_samples(1'000'000'000'000, kDefaultMaxSamples);
  } catch (const std::invalid_argument& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("samples must be <= 10000000000"), std::string::npos) << e;
  EXPECT_NE(e.find("--max-samples"), std::string::npos) << e;
  EXPECT_NE(e.find("got 1000000000000"), std::string::npos) << e;
}

}  // namespace
}  // namespace liftdyn::numerics
