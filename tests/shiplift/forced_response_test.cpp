#include "liftdyn/shiplift/forced_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "liftdyn/numerics/rk45.hpp"
#include "liftdyn/shiplift/synthetic_accelerogram.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

StateSpaceModel lift_model(const LiftParameters& p, double a, LoadInput input) {
  return state_space(p, a, {input}, every_response_output());
}

/// u(t) of the record with first-order hold (linear between samples).
double hold(const LoadRecord& r, double t) {
  const auto upper = std::upper_bound(r.t.begin(), r.t.end(), t);
  if (upper == r.t.begin()) return r.value.front();
  if (upper == r.t.end()) return r.value.back();
  const std::size_t k = static_cast<std::size_t>(upper - r.t.begin());
  const double s = (t - r.t[k - 1]) / (r.t[k] - r.t[k - 1]);
  return r.value[k - 1] + s * (r.value[k] - r.value[k - 1]);
}

/// The largest |y_jk - reference_jk| over the samples, each output scaled by the largest |C_j| |x_k| +
/// |D_j u_k| of the reference states x_k (rows of `states`): the size of the output without the
/// cancellation that makes some outputs 0 by symmetry (hoist-rotation-1 + hoist-rotation-2 under a
/// chamber moment), whose own largest value is rounding noise.
double relative_difference(const StateSpaceModel& m, const Eigen::MatrixXd& y,
                           const Eigen::MatrixXd& reference, const Eigen::MatrixXd& states,
                           const LoadRecord& record) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    double scale = 0.0;
    for (Eigen::Index k = 0; k < states.rows(); ++k)
      scale = std::max(scale, m.C.row(j).norm() * states.row(k).norm() +
                                  std::abs(m.D(j, 0) * record.value[static_cast<std::size_t>(k)]));
    worst = std::max(worst, (y.col(j) - reference.col(j)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

TEST(ForcedResponse, AgreesWithAnIndependentRk45IntegrationOfTheSyntheticAccelerogram) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = lift_model(p, p.a0, LoadInput::kGroundAcceleration);
  SyntheticAccelerogramOptions options;
  options.duration = 15.0;
  const LoadRecord record = synthetic_accelerogram(options);
  const ForcedResponse r = forced_response(m, 0, record);
  ASSERT_EQ(r.summary.status, numerics::IntegrationStatus::kSuccess) << r.summary.message;
  ASSERT_EQ(r.t, record.t);
  ASSERT_EQ(r.y.rows(), static_cast<Eigen::Index>(record.t.size()));

  // x' = A x + b u(t) by Dormand-Prince at a tight tolerance, one run per record step (u is linear
  // there, so the integrator never straddles a kink), y = C x + D u at the samples.
  Eigen::MatrixXd reference(r.y.rows(), r.y.cols()), states(r.y.rows(), kNumStates);
  StateVector x = StateVector::Zero();
  numerics::Rk45Options tight;
  tight.rtol = 1e-11;
  tight.atol = 1e-18;
  const StateVector b = m.B.col(0);
  for (std::size_t k = 0; k < record.t.size(); ++k) {
    if (k > 0) {
      auto rhs = [&](double t, const StateVector& z, StateVector& dz) { dz = m.A * z + b * hold(record, t); };
      const auto s = numerics::rk45_integrate(rhs, record.t[k - 1], record.t[k], x, tight);
      ASSERT_FALSE(s.failed()) << s.message;
    }
    states.row(static_cast<Eigen::Index>(k)) = x.transpose();
    reference.row(static_cast<Eigen::Index>(k)) = (m.C * x + m.D.col(0) * record.value[k]).transpose();
  }
  EXPECT_LT(relative_difference(m, r.y, reference, states, record), 1e-8);
}

TEST(ForcedResponse, ConstantLoadsReachTheStaticResponse) {
  // Exact propagation takes steps of any length: 200 steps of 5000 s outlast the slowest decay
  // (8.1e-5 1/s, the sloshing mode of GouPitan2 at a0) by e^-81.
  const LiftParameters p = test::goupitan();
  for (LoadInput input : every_load_input()) {
    const StateSpaceModel m = lift_model(p, p.a0, input);
    LoadRecord record;
    for (int k = 0; k <= 200; ++k) {
      record.t.push_back(5000.0 * k);
      record.value.push_back(1.0);
    }
    const ForcedResponse r = forced_response(m, 0, record);
    const StateVector static_state = -m.A.fullPivLu().solve(m.B.col(0));
    const Eigen::VectorXd expected = m.C * static_state + m.D.col(0);
    const Eigen::VectorXd last = r.y.bottomRows(1).transpose();
    for (Eigen::Index j = 0; j < expected.size(); ++j) {
      // Outputs 0 by symmetry: on the scale |C_j| |x| of the output without the cancellation.
      const double scale = std::max(std::abs(expected(j)), 1e-2 * (m.C.row(j).norm() * static_state.norm()));
      EXPECT_NEAR(last(j), expected(j), 1e-8 * scale) << enum_name(input) << " " << j;
    }
  }
}

TEST(ForcedResponse, ALinearRampIsExactUnderFirstOrderHoldWhateverTheStep) {
  // x(t) = c [A^-2 (exp(A t) - I) - A^-1 t] b for u = c t from rest.
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = lift_model(p, p.a0, LoadInput::kChamberMoment);
  const double c = 2.0e6;  // N m/s
  const StateMatrix Ainv = m.A.inverse();
  for (double step : {0.01, 0.5, 5.0}) {
    LoadRecord record;
    for (int k = 0; k * step <= 20.0 + 1e-12; ++k) {
      record.t.push_back(k * step);
      record.value.push_back(c * k * step);
    }
    const ForcedResponse r = forced_response(m, 0, record);
    Eigen::MatrixXd closed(r.y.rows(), r.y.cols()), states(r.y.rows(), kNumStates);
    for (std::size_t k = 0; k < record.t.size(); ++k) {
      const double t = record.t[k];
      const StateMatrix E = (m.A * t).exp();
      const StateVector x = c * (Ainv * Ainv * (E - StateMatrix::Identity()) - Ainv * t) * m.B.col(0);
      states.row(static_cast<Eigen::Index>(k)) = x.transpose();
      closed.row(static_cast<Eigen::Index>(k)) = (m.C * x + m.D.col(0) * record.value[k]).transpose();
    }
    EXPECT_LT(relative_difference(m, r.y, closed, states, record), 1e-9) << "step " << step;
  }
}

TEST(ForcedResponse, UnevenStepsAreHonouredAndPeaksAreTheLargestMagnitudes) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = lift_model(p, p.a0, LoadInput::kHoistTorque1);
  // A half-sine torque pulse sampled unevenly (steps 0.01 .. 0.05 s): the response at the shared
  // times equals that of the even 0.01 s sampling of the same piecewise-linear load.
  LoadRecord fine, uneven;
  const auto load = [](double t) { return t < 2.0 ? 1e6 * std::sin(0.5 * 3.141592653589793 * t) : 0.0; };
  for (int k = 0; k <= 600; ++k) {
    fine.t.push_back(0.01 * k);
    if (k % 5 == 0 || k < 100) {
      uneven.t.push_back(0.01 * k);
    }
  }
  for (double t : uneven.t) uneven.value.push_back(load(t));
  for (double t : fine.t) fine.value.push_back(hold(uneven, t));
  const ForcedResponse a = forced_response(m, 0, fine), b = forced_response(m, 0, uneven);
  Eigen::MatrixXd a_at_b(b.y.rows(), b.y.cols());
  for (std::size_t k = 0; k < uneven.t.size(); ++k) {
    const auto at = std::find(fine.t.begin(), fine.t.end(), uneven.t[k]) - fine.t.begin();
    a_at_b.row(static_cast<Eigen::Index>(k)) = a.y.row(at);
  }
  for (Eigen::Index j = 0; j < b.y.cols(); ++j)  // an unsymmetric load: no output is 0 by symmetry
    EXPECT_LT((b.y.col(j) - a_at_b.col(j)).cwiseAbs().maxCoeff(), 1e-9 * a_at_b.col(j).cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < b.y.cols(); ++j) {
    Eigen::Index at = 0;
    const double largest = b.y.col(j).cwiseAbs().maxCoeff(&at);
    const OutputPeak& peak = b.peaks[static_cast<std::size_t>(j)];
    EXPECT_EQ(peak.peak, largest);
    EXPECT_EQ(peak.value, b.y(at, j));
    EXPECT_EQ(peak.time, uneven.t[static_cast<std::size_t>(at)]);
  }
}

TEST(ForcedResponse, ADivergingModelStopsAtTheLastFiniteSample) {
  const LiftParameters p = test::bundled_lifts().find("ShuiKou").parameters;
  const StateSpaceModel m = lift_model(p, 10.0, LoadInput::kChamberMoment);  // unstable: 0.287 1/s
  LoadRecord record;
  for (int k = 0; k <= 1000; ++k) {
    record.t.push_back(10.0 * k);
    record.value.push_back(1.0);
  }
  const ForcedResponse r = forced_response(m, 0, record);
  EXPECT_EQ(r.summary.status, numerics::IntegrationStatus::kOverflow);
  EXPECT_TRUE(r.y.allFinite());
  EXPECT_GT(r.t.size(), 100u);
  EXPECT_LT(r.t.size(), record.t.size());
  EXPECT_EQ(r.summary.t_final, r.t.back());
}

TEST(ForcedResponse, BadRecordsAreRefusedNamingTheSample) {
  const StateSpaceModel m = lift_model(test::goupitan(), 36.2, LoadInput::kGroundAcceleration);
  const auto refused = [&](const LoadRecord& r, const std::string& fragment) {
    try {
      forced_response(m, 0, r);
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  refused({{0.0, 0.1, 0.1}, {0, 0, 0}}, "record sample 2: t must increase, got 0.1 after 0.1");
  refused({{0.0, 0.2, 0.1}, {0, 0, 0}}, "record sample 2: t must increase");
  refused({{0.0, 0.1, 0.2}, {0, inf, 0}}, "record sample 1: value must be finite");
  refused({{0.0, std::nan(""), 0.2}, {0, 0, 0}}, "record sample 1: t must be finite");
  refused({{0.0}, {0.0}}, "need at least 2 samples");
  refused({{0.0, 0.1}, {0.0}}, "one entry per sample");
  refused({{0.0, 0.1, 0.2, 0.3, 1.4}, {0, 0, 0, 0, 0}}, "record sample 4: gap");
  EXPECT_FALSE(record_problem({{0.0, 0.1, 0.2, 0.3, 1.2}, {0, 0, 0, 0, 0}}));  // 9 x the median: kept
  EXPECT_THROW(forced_response(m, 1, {{0.0, 1.0}, {0.0, 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
