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

TEST(Rk45Options, EveryBadFieldIsNamedWithItsValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(Rk45Options&)> spoil;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](Rk45Options& o) { o.rtol = -1.0; }, "rtol must be finite and >= 0, got -1"},
      {[&](Rk45Options& o) { o.rtol = nan; }, "rtol must be finite and >= 0"},
      {[](Rk45Options& o) { o.atol = 0.0; }, "atol must be finite and > 0, got 0"},
      {[&](Rk45Options& o) { o.atol = inf; }, "atol must be finite and > 0"},
      {[](Rk45Options& o) { o.max_steps = 0; }, "max_steps must be > 0, got 0"},
      {[](Rk45Options& o) { o.initial_step = -1.0; }, "initial_step must be finite and >= 0"},
      {[](Rk45Options& o) { o.min_step = -1.0; }, "min_step must be finite and >= 0"},
      {[](Rk45Options& o) { o.max_step = 0.0; }, "max_step must be > 0"},
      {[](Rk45Options& o) { o.safety = 1.0; }, "safety must be in (0, 1)"},
      {[](Rk45Options& o) { o.min_factor = 0.0; }, "min_factor must be in (0, 1)"},
      {[](Rk45Options& o) { o.max_factor = 1.0; }, "max_factor must be finite and > 1"},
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
