// Tests of the RK45 options and their validation (include/liftdyn/numerics/rk45_options.hpp).
#include "liftdyn/numerics/rk45_options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace liftdyn::numerics {
namespace {

TEST(Rk45Options, DefaultsAreValid) { EXPECT_NO_THROW(Rk45Options{}.validate()); }

// The fields of StepControl are checked by StepControl::validate() (step_control_test.cpp covers each);
// Rk45Options::validate() delegates to it: the same spoiled field gives the base's message exactly.
TEST(Rk45Options, ValidateDelegatesTheSharedFieldsToStepControl) {
  const std::vector<std::function<void(StepControl&)>> spoils = {
      [](StepControl& o) { o.rtol = -1.0; }, [](StepControl& o) { o.atol = 0.0; },
      [](StepControl& o) { o.max_steps = 0; }, [](StepControl& o) { o.max_step = 0.0; }};
  for (const auto& spoil : spoils) {
    StepControl base;
    spoil(base);
    Rk45Options options;
    spoil(options);
    std::string expected, got;
    try {
      base.validate();
    } catch (const std::invalid_argument& e) {
      expected = e.what();
    }
    try {
      options.validate();
    } catch (const std::invalid_argument& e) {
      got = e.what();
    }
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(got, expected);
  }
}

TEST(Rk45Options, EveryBadControllerFieldIsNamedWithItsValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(Rk45Options&)> spoil;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](Rk45Options& o) { o.safety = 1.0; }, "safety must be in (0, 1), got 1"},
      {[&](Rk45Options& o) { o.safety = nan; }, "safety must be in (0, 1), got nan"},
      {[](Rk45Options& o) { o.min_factor = 0.0; }, "min_factor must be in (0, 1)"},
      {[](Rk45Options& o) { o.max_factor = 1.0; }, "max_factor must be finite and > 1"},
      {[&](Rk45Options& o) { o.max_factor = inf; }, "max_factor must be finite and > 1, got inf"},
      {[](Rk45Options& o) { o.beta = 0.2; }, "beta must be in [0, 0.2)"},
  };
  for (const Case& c : cases) {
    Rk45Options options;
    c.spoil(options);
    try {
      options.validate();
      ADD_FAILURE() << "no exception, expected '" << c.expected << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace liftdyn::numerics
