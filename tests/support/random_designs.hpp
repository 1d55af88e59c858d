#pragma once
/// Seeded random ship-lift designs shared by the verdict tests: GouPitan2 with every model input
/// scaled, and the partly damped variants of a design.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "support/test_utils.hpp"

namespace liftdyn::test {

/// GouPitan2 with every field but a0 times a factor log-uniform in [0.3, 3].
inline LiftParameters random_design(std::mt19937_64& rng) {
  static const std::vector<std::string> kScaledFields{"L",  "h",  "m1",     "m2",     "J1",    "J2",
                                                      "J3", "Js", "Cs",     "K",      "C",     "R",
                                                      "t1", "t2", "gamma1", "gamma2", "gamma3"};
  std::uniform_real_distribution<double> log_factor(std::log(0.3), std::log(3.0));
  LiftParameters p = goupitan();
  for (const std::string& field : kScaledFields)
    set_parameter_value(p, field, parameter_value(p, field) * std::exp(log_factor(rng)));
  return p;
}

/// p with a non-empty proper subset of its gammas set to 0, the k-th of the six (k mod 6).
inline LiftParameters partly_damped(LiftParameters p, int k) {
  const int zeros = 1 + k % 6;
  if (zeros & 1) p.gamma1 = 0.0;
  if (zeros & 2) p.gamma2 = 0.0;
  if (zeros & 4) p.gamma3 = 0.0;
  return p;
}

}  // namespace liftdyn::test
