#pragma once
// Tolerances and helpers shared by the crane module's tests (paper 2, Bugaric & Vukovic 2002).

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "liftdyn/crane/pendulum.hpp"

namespace liftdyn::crane::test {

// The tables print 7 decimals (rounding 5e-8 absolute, 6e-6 relative on the smallest entry 0.0036);
// the engine reproduces them within about 2e-5 relative (docs/reproduction.md). 1e-4 is the
// acceptance threshold of the crane module.
inline constexpr double kTableRelativeTolerance = 1e-4;
// Residual sway required of the exactly tuned methods [rad, rad/s].
inline constexpr double kResidualTolerance = 1e-9;
// Agreement of two exact evaluations of the same quantity (closed forms, matrix exponentials of
// O(1) matrices over O(1) times): a few hundred units of double rounding (2.2e-16).
inline constexpr double kExactTolerance = 1e-12;

inline Pendulum pendulum(double L) { return Pendulum{L}; }

/// f() throws std::invalid_argument whose message contains `text`.
inline void expect_throws_with(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one containing '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace liftdyn::crane::test
