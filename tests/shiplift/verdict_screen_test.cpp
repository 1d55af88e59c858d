// Tests of the verdict screen (include/liftdyn/shiplift/verdict_screen.hpp): wherever it decides, its
// verdict is that of the full bounded_spectrum() (the path without the screen), over random designs
// (every field of GouPitan2 times a factor in [0.3, 3], some gammas 0, several distances a) and designs at
// the boundary of stability, where it must leave the case to bounded_spectrum(). A disagreement in any
// certified verdict fails.
#include "liftdyn/shiplift/verdict_screen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "support/random_designs.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// The verdict without the screen: bounded_spectrum() and its bounds.
Verdict full_verdict(const StateMatrix& A) {
  const BoundedSpectrum s = bounded_spectrum(A);
  return spectral_verdict(s.eigenvalues, s.error_bounds);
}

struct Tally {
  int screened = 0, total = 0;
};

/// Compares the screen and spectral_verdict(A) with the full verdict on the state matrix of p at a.
void expect_same_verdict(const LiftParameters& p, double a, Tally& tally, const std::string& label) {
  const StateMatrix A = state_matrix(p, a);
  const Verdict full = full_verdict(A);
  const std::optional<Verdict> screened = screened_verdict(A);
  ++tally.total;
  if (screened) {
    ++tally.screened;
    EXPECT_NE(*screened, Verdict::kMarginal) << label;
    EXPECT_EQ(*screened, full) << label << " at a = " << a;
  }
  EXPECT_EQ(spectral_verdict(A), full) << label << " at a = " << a;
}

using test::random_design;

TEST(VerdictScreen, AgreesWithTheFullVerdictOnRandomDesignsAtManyDistances) {
  std::mt19937_64 rng(2024);
  Tally damped, partly, undamped;
  for (int k = 0; k < 400; ++k) {
    const LiftParameters p = random_design(rng);
    const LiftParameters q = test::partly_damped(p, k);
    const std::string label = "random " + std::to_string(k);
    for (double a : {p.a0, 0.2 * p.a0, 0.5 * p.a0, 2.0 * p.a0}) {
      expect_same_verdict(p, a, damped, label);
      expect_same_verdict(q, a, partly, label + " partly damped");
    }
    if (k % 20 == 0) expect_same_verdict(p.undamped(), p.a0, undamped, label + " undamped");
  }
  // The screen decides the damped designs (its purpose) and never an undamped one (marginal: it can
  // only leave those to the full path).
  EXPECT_GE(damped.screened, 0.95 * damped.total) << damped.screened << " of " << damped.total;
  EXPECT_GT(partly.screened, 0) << partly.screened << " of " << partly.total;
  EXPECT_EQ(undamped.screened, 0);
}

TEST(VerdictScreen, LeavesTheBoundaryOfStabilityToTheFullVerdict) {
  // At the static root a_cr (det S = 0) a real eigenvalue is 0 to rounding; at a_cr_eigen the certified
  // abscissa max(Re + bound) crosses 0. There the screen must not decide; a relative 1e-12 and 1e-6 away
  // (where it may) the verdicts must agree.
  std::mt19937_64 rng(77);
  Tally boundary, near;
  for (int k = 0; k < 40; ++k) {
    const LiftParameters p = random_design(rng);
    const std::string label = "random " + std::to_string(k);
    for (const CriticalDistance& c : {a_cr_static(p), a_cr_eigen(p)}) {
      if (c.status != CriticalStatus::kFound) continue;
      expect_same_verdict(p, c.a_cr, boundary, label);
      for (double d : {-1e-6, -1e-12, 1e-12, 1e-6}) expect_same_verdict(p, c.a_cr * (1.0 + d), near, label);
    }
  }
  ASSERT_GT(boundary.total, 60);
  EXPECT_EQ(boundary.screened, 0) << boundary.screened << " of " << boundary.total;
  EXPECT_GT(near.screened, 0);
}

TEST(VerdictScreen, TheBundledLiftsAndTheirVariantsKeepTheirVerdicts) {
  Tally t;
  for (const LiftRecord& r : test::bundled_lifts().lifts) {
    const LiftParameters& p = r.parameters;
    for (double a : {p.a0, 0.5 * p.a0, 0.1 * p.a0}) {
      expect_same_verdict(p, a, t, p.name);
      expect_same_verdict(p.undamped(), a, t, p.name + " undamped");
    }
    for (const char* field : {"K", "C", "Cs"}) {
      for (int e = -6; e <= 6; e += 2) {
        LiftParameters q = p;
        set_parameter_value(q, field, parameter_value(q, field) * std::pow(10.0, e));
        expect_same_verdict(q, q.a0, t, p.name + " " + field + " x 1e" + std::to_string(e));
      }
    }
  }
  for (const LiftRecord& r : test::partly_damped_designs().lifts)
    expect_same_verdict(r.parameters, r.parameters.a0, t, r.parameters.name);
}

TEST(VerdictScreen, NonFiniteMatrixIsLeftToTheFullPath) {
  StateMatrix A = state_matrix(test::goupitan(), 36.2);
  A(3, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(screened_verdict(A).has_value());
  EXPECT_THROW(spectral_verdict(A), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
