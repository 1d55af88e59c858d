// Tests of root_locus.hpp: branches are the eigenvalues, continuous, the crossing of GouPitan2 is the
// static divergence at a_cr_static, thread independence and bad input.
#include "liftdyn/shiplift/root_locus.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::RelNear;

// Brent stops at relative 1e-12 in a; the two criteria meet at the same root of det S = b14 = 0.
constexpr double kCrossingTolerance = 1e-9;

RootLocusOptions range(double from, double to, int steps, int threads = 0) {
  RootLocusOptions o;
  o.from = from;
  o.to = to;
  o.steps = steps;
  o.threads = threads;
  return o;
}

TEST(RootLocus, BranchesArePermutedEigenvaluesAndContinuous) {
  const LiftParameters p = test::goupitan();
  // Above a_cr = 18.02 m, where the real pair of the pitch divergence has merged into a complex pair
  // (at the merger two branches meet and continuity in this sense cannot hold).
  const RootLocus locus = root_locus(p, range(19.0, 40.0, 85));
  ASSERT_EQ(locus.branches.size(), 85u);
  for (std::size_t k = 0; k < locus.a.size(); ++k) {
    ComplexStateVector sorted = locus.branches[k];
    std::sort(sorted.data(), sorted.data() + kNumStates, [](auto x, auto y) {
      return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
    });
    EXPECT_EQ(sorted, eigenvalues(state_matrix(p, locus.a[k])));
  }
  // Continuity: from one step to the next, no branch moves farther than the nearest other eigenvalue
  // lies from it (a jump to another branch would).
  for (std::size_t k = 1; k < locus.a.size(); ++k) {
    for (int j = 0; j < kNumStates; ++j) {
      const auto previous = locus.branches[k - 1](j);
      const double move = std::abs(locus.branches[k](j) - previous);
      double nearest_other = std::numeric_limits<double>::infinity();
      for (int i = 0; i < kNumStates; ++i) {
        if (i != j) nearest_other = std::min(nearest_other, std::abs(locus.branches[k - 1](i) - previous));
      }
      EXPECT_LE(move, nearest_other) << "step " << k << " branch " << j;
    }
  }
}

TEST(RootLocus, GouPitanCrossesAtTheStaticCriticalDistance) {
  const LiftParameters p = test::goupitan();
  const RootLocus locus = root_locus(p, range(10.0, 30.0, 41));
  ASSERT_EQ(locus.crossings.size(), 1u);
  const RootLocusCrossing& c = locus.crossings[0];
  EXPECT_EQ(c.direction, -1);
  // A real eigenvalue through zero (static divergence): Im is zero up to the eigen solver's backward error,
  // about 1e-15 of the spectral radius (~20 1/s); 1e-12 1/s leaves a margin of 50.
  EXPECT_NEAR(c.eigenvalue.imag(), 0.0, 1e-12);
  EXPECT_EQ(c.dominant_dof, Dof::kAlpha);  // of the chamber pitch
  EXPECT_TRUE(RelNear(c.a, a_cr_static(p).a_cr, kCrossingTolerance));
  EXPECT_TRUE(RelNear(c.a, a_cr_eigen(p).a_cr, kCrossingTolerance));
  EXPECT_LE(locus.a[static_cast<std::size_t>(c.step)], c.a);
  EXPECT_GE(locus.a[static_cast<std::size_t>(c.step) + 1], c.a);
  // Its row of the crossings table: the direction by name, the eigenvalue's parts, Brent's count.
  EXPECT_EQ(field_values(c),
            (std::vector<FieldValue>{std::int64_t{c.branch}, c.a, std::string("stabilising"),
                                     c.eigenvalue.real(), c.eigenvalue.imag(), std::string("alpha"),
                                     std::int64_t{c.refinement.evaluations}}));
  RootLocusCrossing up = c;
  up.direction = 1;
  EXPECT_EQ(find_field<RootLocusCrossing>("direction").get(up), FieldValue(std::string("destabilising")));
  // The points: a-major, each branch's eigenvalue at each a, flagged on the crossing branch alone.
  const std::vector<RootLocusPoint> points = root_locus_points(locus);
  ASSERT_EQ(points.size(), locus.a.size() * kNumStates);
  for (std::size_t k = 0; k < locus.a.size(); ++k) {
    for (int j = 0; j < kNumStates; ++j) {
      const RootLocusPoint& point = points[k * kNumStates + static_cast<std::size_t>(j)];
      ASSERT_EQ(point.a, locus.a[k]);
      ASSERT_EQ(point.branch, j);
      ASSERT_EQ(point.eigenvalue, locus.branches[k](j));
      ASSERT_EQ(point.crosses, j == c.branch);
    }
  }
  const RootLocusPoint& last = points.back();
  EXPECT_EQ(field_values(last),
            (std::vector<FieldValue>{last.a, std::int64_t{kNumStates - 1}, last.eigenvalue.real(),
                                     last.eigenvalue.imag(), Flag(last.crosses)}));
  // Undamped, the stable modes are neutral (on the axis): no branch crosses, it only reaches the axis.
  EXPECT_TRUE(root_locus(p.undamped(), range(20.0, 30.0, 11)).crossings.empty());
}

TEST(RootLocus, DoesNotDependOnThreads) {
  const LiftParameters p = test::goupitan();
  const RootLocus a = root_locus(p, range(5.0, 40.0, 36, 1)), b = root_locus(p, range(5.0, 40.0, 36, 3));
  for (std::size_t k = 0; k < a.a.size(); ++k) EXPECT_EQ(a.branches[k], b.branches[k]);
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  for (std::size_t k = 0; k < a.crossings.size(); ++k) EXPECT_EQ(a.crossings[k].a, b.crossings[k].a);
}

TEST(RootLocus, RejectsBadInput) {
  const LiftParameters p = test::goupitan();
  EXPECT_THROW(root_locus(p, range(30.0, 10.0, 10)), std::invalid_argument);
  EXPECT_THROW(root_locus(p, range(10.0, 10.0, 10)), std::invalid_argument);
  EXPECT_THROW(root_locus(p, range(0.0, 10.0, 10)), std::invalid_argument);
  EXPECT_THROW(root_locus(p, range(1.0, 10.0, 1)), std::invalid_argument);
  // Refused before anything is allocated (it once died in the allocator).
  EXPECT_THROW(root_locus(p, range(1.0, 10.0, 2'000'000'000)), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
