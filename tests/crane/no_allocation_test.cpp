// The hot paths of the crane module allocate nothing on the heap: the residual sway of a planned
// manoeuvre (inner loop of the robustness grid) for every method, and the exact optimal solve.
// A separate program because it replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "support/allocation_counter.hpp"

namespace liftdyn::crane {
namespace {

TEST(NoAllocation, ResidualSwayOfEveryMethod) {
  for (const Method method : kAllMethods) {
    ManoeuvreRequest request;
    request.method = method;
    request.pendulum.L = 7.0;
    request.V = 1.05;
    request.T = 5.0;
    const Manoeuvre m = plan_manoeuvre(request);
    const long before = test::g_allocations.load();
    double sum = 0.0;
    for (int j = 0; j < 10; ++j) sum += residual_sway(m, -0.2 + 0.04 * j);
    EXPECT_EQ(test::g_allocations.load() - before, 0) << enum_name(method);
    EXPECT_GT(sum, 0.0);
  }
}

TEST(NoAllocation, ExactOptimalSolveAndCost) {
  const Pendulum p{7.0};
  const long before = test::g_allocations.load();
  const OptimalSolution s = solve_optimal_exact(p, Task::kBrake, 1.05, p.period());
  const double cost = optimal_cost(s);
  EXPECT_EQ(test::g_allocations.load() - before, 0);
  EXPECT_GT(cost, 0.0);
}

}  // namespace
}  // namespace liftdyn::crane
