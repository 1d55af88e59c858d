// Tests of the optimal solution of paper 2 (optimal.hpp): Tables 1-2, closed form and exact propagator.
#include "liftdyn/crane/optimal.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "crane/crane_test_support.hpp"
#include "crane/paper2_tables.hpp"
#include "liftdyn/numerics/rk45.hpp"

namespace liftdyn::crane {
namespace {

using test::expect_throws_with;
using test::kExactTolerance;
using test::kResidualTolerance;
using test::kTableRelativeTolerance;
using test::pendulum;

// ---- optimal: Tables 1 and 2 -----------------------------------------------------------------

double largest_table_deviation(const double (&table)[3][6][3], double T_factor, Task task) {
  double worst = 0.0;
  int compared = 0;
  for (int l = 0; l < 3; ++l) {
    const Pendulum p = pendulum(paper2::kLengths[l]);
    for (int v = 0; v < 3; ++v) {
      const double V = paper2::kSpeeds[v];
      const IntegrationConstants C = integration_constants(p, task, V, T_factor * p.period());
      for (int i = 0; i < 6; ++i) {
        // Acceleration (Eq. 6): the map psi -> -psi, u -> -u, v -> V - v turns the braking solution into
        // the accelerating one, so C1..C5 change sign and C6 becomes V - C6 (the paper says all six
        // change sign; that holds for C1..C5 only, see docs/crane.md).
        const double published =
            task == Task::kBrake ? table[l][i][v] : (i < 5 ? -table[l][i][v] : V - table[l][i][v]);
        worst = std::max(worst, std::abs(C[i] - published) / std::abs(published));
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 54);
  return worst;
}

TEST(OptimalClosedForm, Table1Reproduced) {
  const double worst = largest_table_deviation(paper2::kTable1, 1.0, Task::kBrake);
  RecordProperty("largest_relative_deviation_table1", std::to_string(worst));
  std::printf("Table 1: largest relative deviation %.3e\n", worst);
  EXPECT_LT(worst, kTableRelativeTolerance);
}

TEST(OptimalClosedForm, Table2Reproduced) {
  const double worst = largest_table_deviation(paper2::kTable2, 0.75, Task::kBrake);
  RecordProperty("largest_relative_deviation_table2", std::to_string(worst));
  std::printf("Table 2: largest relative deviation %.3e\n", worst);
  EXPECT_LT(worst, kTableRelativeTolerance);
}

TEST(OptimalClosedForm, AccelerationConstantsMirrorBraking) {
  EXPECT_LT(largest_table_deviation(paper2::kTable1, 1.0, Task::kAccelerate), kTableRelativeTolerance);
  EXPECT_LT(largest_table_deviation(paper2::kTable2, 0.75, Task::kAccelerate), kTableRelativeTolerance);
}

TEST(OptimalClosedForm, CorrectedEigenvalues) {
  // a, b are the real and imaginary parts of the eigenvalues of A (13): check against Eigen.
  const Pendulum p = pendulum(7.0);
  const ClosedFormCoefficients cf = closed_form_coefficients(p);
  const Eigen::Matrix<std::complex<double>, 6, 1> lambda = state_costate_matrix(p).eigenvalues();
  double best = INFINITY;
  for (int i = 0; i < 6; ++i) best = std::min(best, std::abs(lambda[i] - std::complex<double>(cf.a, cf.b)));
  EXPECT_LT(best, 1e-10);
  // The printed a, b (without the inner square root) would be (1 + g^2)^(1/4) = 3.14 times larger.
  EXPECT_NEAR(std::hypot(cf.a, cf.b), std::pow(std::sqrt(1.0 + p.g * p.g) / p.L, 0.5), kExactTolerance);
}

TEST(OptimalClosedForm, AgreesWithExactPropagator) {
  const Pendulum p = pendulum(7.0);
  for (const Task task : {Task::kBrake, Task::kAccelerate}) {
    const double T = 0.75 * p.period();
    const OptimalSolution exact = solve_optimal_exact(p, task, 1.05, T);
    ASSERT_TRUE(exact.well_conditioned());
    const IntegrationConstants C = integration_constants(p, task, 1.05, T);
    const ClosedFormCoefficients cf = closed_form_coefficients(p);
    for (int i = 0; i <= 20; ++i) {
      const double t = T * i / 20.0;
      const CostateVector X = optimal_state_at(exact, t);
      const Eigen::Vector4d closed = closed_form_basis(p, cf, t) * C;
      EXPECT_NEAR(closed[0], X[0], kExactTolerance);
      EXPECT_NEAR(closed[1], X[1], kExactTolerance);
      EXPECT_NEAR(closed[2], X[2], kExactTolerance);
      EXPECT_NEAR(closed[3], control_row(p) * X, kExactTolerance);
    }
  }
}

TEST(OptimalExact, ResidualAndCost) {
  for (const double L : paper2::kLengths) {
    const Pendulum p = pendulum(L);
    for (const double factor : {1.0, 0.75}) {
      const OptimalSolution s = solve_optimal_exact(p, Task::kBrake, 1.05, factor * p.period());
      const CostateVector end = optimal_state_at(s, s.T);
      EXPECT_LT(std::abs(end[0]), kResidualTolerance);
      EXPECT_LT(std::abs(end[1]), kResidualTolerance);
      EXPECT_LT(std::abs(end[2]), kResidualTolerance);
      // Van Loan cost against composite Simpson on the exact trajectory (2000 intervals, error < 1e-12).
      const int n = 2000;
      double sum = 0.0;
      const ControlRow c = control_row(p);
      for (int i = 0; i <= n; ++i) {
        const CostateVector X = optimal_state_at(s, s.T * i / n);
        const double u = c * X;
        sum += 0.5 * (X[0] * X[0] + X[1] * X[1] + u * u) * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
      }
      EXPECT_NEAR(optimal_cost(s), sum * s.T / (3.0 * n), 1e-11);
    }
  }
}

TEST(OptimalExact, IllConditionedShortAndLongTimes) {
  const Pendulum p = pendulum(7.0);
  EXPECT_TRUE(solve_optimal_exact(p, Task::kBrake, 1.0, 0.5).well_conditioned());
  const OptimalSolution s = solve_optimal_exact(p, Task::kBrake, 1.0, 0.05);
  EXPECT_FALSE(s.well_conditioned());
  EXPECT_GT(s.condition_number, kMaxBoundaryConditionNumber);
  EXPECT_EQ(s.conditioning, BoundaryConditioning::kIllConditioned);
  EXPECT_NE(s.message.find("T = 0.05 s is too short for L = 7 m"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("ill-conditioned"), std::string::npos) << s.message;
  EXPECT_EQ(solve_optimal_exact(p, Task::kBrake, 1.0, 0.5).message, "");
  EXPECT_TRUE(solve_optimal_exact(p, Task::kBrake, 1.0, 200.0).well_conditioned());
  EXPECT_FALSE(solve_optimal_exact(p, Task::kBrake, 1.0, 300.0).well_conditioned());  // exp(2 a T) growth
  expect_throws_with([&] { solve_optimal_exact(p, Task::kBrake, 1.0, 0.0); },
                     "T must be finite and > 0, got 0");
}

}  // namespace
}  // namespace liftdyn::crane
