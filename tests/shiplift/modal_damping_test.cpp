// Tests of modal_damping.hpp: the bundled gammas are the 2 % rule, each gamma gives its motion the
// requested damping ratio, and bad ratios are refused.
#include "liftdyn/shiplift/modal_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::RelNear;

TEST(ModalDamping, BundledGammasAreTheTwoPercentRule) {
  // data/derive_ship_lifts.py writes every gamma by the same rule in Python (shortest round-trip
  // text), so the C++ rule must agree to a few ulps on every lift.
  for (const LiftRecord& record : test::bundled_lifts().lifts) {
    const LiftParameters& p = record.parameters;
    const LiftParameters q = with_modal_damping(p, kBundledDampingRatio);
    EXPECT_TRUE(RelNear(q.gamma1, p.gamma1, 1e-15)) << p.name;
    EXPECT_TRUE(RelNear(q.gamma2, p.gamma2, 1e-15)) << p.name;
    EXPECT_TRUE(RelNear(q.gamma3, p.gamma3, 1e-15)) << p.name;
    EXPECT_EQ(q.K, p.K);
    EXPECT_EQ(q.name, p.name);
  }
}

TEST(ModalDamping, EachGammaGivesItsOscillatorTheRatio) {
  // gamma = 2 zeta sqrt(k m) is critical damping times zeta: the oscillator m x'' + gamma x' + k x = 0
  // then has damping ratio gamma / (2 sqrt(k m)) = zeta.
  const LiftParameters p = test::goupitan();
  const double zeta = 0.07;
  const LiftParameters q = with_modal_damping(p, zeta);
  EXPECT_TRUE(RelNear(q.gamma1 / (2.0 * std::sqrt(p.hoist_stiffness() * (p.J1 + p.J2))), zeta, 1e-15));
  EXPECT_TRUE(
      RelNear(q.gamma2 / (2.0 * std::sqrt(0.5 * p.K * p.a0 * p.a0 * (p.J3 + 2.0 * p.Js))), zeta, 1e-15));
  EXPECT_TRUE(RelNear(q.gamma3 / (2.0 * std::sqrt(2.0 * p.K * p.m1)), zeta, 1e-15));
  const LiftParameters none = with_modal_damping(p, 0.0);
  EXPECT_EQ(none.gamma1, 0.0);
  EXPECT_EQ(none.gamma2, 0.0);
  EXPECT_EQ(none.gamma3, 0.0);
}

TEST(ModalDamping, RejectsBadRatiosAndParameters) {
  const LiftParameters p = test::goupitan();
  for (const double zeta :
       {-0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      (void)with_modal_damping(p, zeta);
      ADD_FAILURE() << "accepted zeta = " << zeta;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("zeta"), std::string::npos) << e.what();
    }
  }
  LiftParameters bad = p;
  bad.K = -1.0;
  EXPECT_THROW((void)with_modal_damping(bad, 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
