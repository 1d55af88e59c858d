// Tests of the tolerances and step limits shared by the adaptive integrators
// (include/liftdyn/numerics/step_control.hpp).
#include "liftdyn/numerics/step_control.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace liftdyn::numerics {
namespace {

TEST(StepControl, DefaultsAreValidAndNoLimitIsInfinity) {
  EXPECT_NO_THROW(StepControl{}.validate());
  EXPECT_EQ(StepControl{}.max_step, std::numeric_limits<double>::infinity());
  EXPECT_EQ(StepControl{}.initial_step, 0.0);
}

TEST(StepControl, EveryBadFieldIsNamedWithItsValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(StepControl&)> spoil;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](StepControl& o) { o.rtol = -1.0; }, "rtol must be finite and >= 0, got -1"},
      {[&](StepControl& o) { o.rtol = inf; }, "rtol must be finite and >= 0, got inf"},
      {[&](StepControl& o) { o.atol = nan; }, "atol must be finite and > 0, got nan"},
      {[](StepControl& o) { o.max_steps = 0; }, "max_steps must be > 0, got 0"},
      {[](StepControl& o) { o.initial_step = -1.0; }, "initial_step must be finite and >= 0, got -1"},
      {[&](StepControl& o) { o.min_step = inf; }, "min_step must be finite and >= 0, got inf"},
      {[](StepControl& o) { o.max_step = 0.0; }, "max_step must be > 0 (infinity: no limit), got 0"},
  };
  for (const Case& c : cases) {
    StepControl o;
    c.spoil(o);
    try {
      o.validate();
      ADD_FAILURE() << "expected std::invalid_argument: " << c.expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), c.expected);
    }
  }
}

}  // namespace
}  // namespace liftdyn::numerics
