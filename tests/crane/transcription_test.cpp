// Tests of transcription.hpp: without a bound the transcription converges to the exact optimum of
// paper 2 (Eq. 8 by Van Loan) at O(h^2), and the extrapolated cost agrees to 1e-8.
#include "liftdyn/crane/transcription.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "liftdyn/crane/optimal.hpp"

namespace liftdyn::crane {
namespace {

TEST(Transcription, UnboundedConvergesToTheExactOptimum) {
  const Pendulum p{7.0};
  const double T = p.period();
  const double exact = optimal_cost(solve_optimal_exact(p, Task::kBrake, 1.05, T));
  const Transcription t =
      transcribe_optimal(p, Task::kBrake, 1.05, T, std::numeric_limits<double>::infinity(), 40);
  ASSERT_TRUE(t.solved);
  EXPECT_LT(t.max_violation, 1e-10);
  // The piecewise-constant optimum costs more; halving h quarters the excess.
  EXPECT_GT(t.cost_coarse, exact);
  EXPECT_GT(t.cost_fine, exact);
  EXPECT_NEAR((t.cost_coarse - exact) / (t.cost_fine - exact), 4.0, 0.1);
  EXPECT_NEAR(t.cost, exact, 1e-8);
}

TEST(Transcription, RejectsBadArguments) {
  const Pendulum p{7.0};
  EXPECT_THROW(transcribe_optimal(p, Task::kBrake, 1.0, 5.0, 0.0, 40), std::invalid_argument);
  EXPECT_THROW(transcribe_optimal(p, Task::kBrake, 1.0, 5.0, 1.0, 2), std::invalid_argument);
  EXPECT_THROW(transcribe_optimal(p, Task::kBrake, 1.0, -5.0, 1.0, 40), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn::crane
