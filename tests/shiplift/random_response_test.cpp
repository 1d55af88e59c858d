#include "liftdyn/shiplift/random_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "liftdyn/constants.hpp"
#include "liftdyn/numerics/white_noise_lti.hpp"
#include "liftdyn/shiplift/frequency_response.hpp"
#include "support/lti_test_systems.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

const GroundSpectrum kKanaiTajimi{SpectrumKind::kKanaiTajimi, 1e-3, 15.6, 0.6, 0.0, 0.0};
const GroundSpectrum kCloughPenzien{SpectrumKind::kCloughPenzien, 1e-3, 15.6, 0.6, 1.5, 0.6};

TEST(RandomResponse, WhiteNoiseOnAnOscillatorIsTheClosedForm) {
  // q'' + 2 zeta w q' + w^2 q = u, u white of intensity 2 pi S0: sigma_q^2 = pi S0 / (2 zeta w^3),
  // sigma_q'^2 = pi S0 / (2 zeta w), nu0 = w / (2 pi).
  StateSpaceModel m;
  m.A = test::oscillator_matrix();
  m.A(4, 4) = -2.0 * 0.05 * test::kOmega[2];  // the undamped oscillator damped: A stable
  const int driven = 3;
  m.B.setZero(kNumStates, 1);
  m.B(2 * driven, 0) = 1.0;
  m.C.setZero(1, kNumStates);
  m.C(0, 2 * driven + 1) = 1.0;
  m.D.setZero(1, 1);
  const double w = test::kOmega[driven], zeta = test::kZeta[driven], S0 = 0.7;
  const RandomResponse r = random_response(m, 0, {SpectrumKind::kWhite, S0, 0, 0, 0, 0}, 100.0);
  ASSERT_EQ(r.status, RandomResponseStatus::kOk) << r.message;
  const OutputStatistics& o = r.outputs[0];
  EXPECT_TRUE(test::RelNear(*o.rms, std::sqrt(kPi * S0 / (2.0 * zeta * w * w * w)), 1e-12));
  EXPECT_TRUE(test::RelNear(*o.rms_rate, std::sqrt(kPi * S0 / (2.0 * zeta * w)), 1e-12));
  EXPECT_TRUE(test::RelNear(*o.upcrossing_rate, w / (2.0 * kPi), 1e-12));
  const double N = 2.0 * w / (2.0 * kPi) * 100.0;
  EXPECT_TRUE(test::RelNear(*o.peak_factor,
                            std::sqrt(2 * std::log(N)) + kEulerGamma / std::sqrt(2 * std::log(N)), 1e-12));
  EXPECT_EQ(*o.expected_peak, *o.peak_factor * *o.rms);
}

/// 2 int_0^inf |H(i omega)|^2 S(omega) d omega by adaptive Simpson, split at each resonance (Im lambda
/// -/+ k |Re lambda|) and with the tail [W, inf) mapped to omega = W / t.
double spectral_variance(const StateSpaceModel& m, Eigen::Index out, const GroundSpectrum& s) {
  const auto f = [&](double omega) { return std::norm(transfer_gain(m, out, 0, omega)) * s.density(omega); };
  // Adaptive Simpson to an absolute tolerance that halves with each split.
  std::function<double(double, double, double, double, double, double, double, int)> simpson =
      [&](double a, double b, double fa, double fm, double fb, double whole, double tol, int depth) {
        const double m1 = 0.5 * (a + b), l = 0.5 * (a + m1), r = 0.5 * (m1 + b);
        const double fl = f(l), fr = f(r);
        const double left = (m1 - a) / 6 * (fa + 4 * fl + fm), right = (b - m1) / 6 * (fm + 4 * fr + fb);
        if (depth >= 30 || std::abs(left + right - whole) <= 15.0 * tol)
          return left + right + (left + right - whole) / 15;
        return simpson(a, m1, fa, fl, fm, left, 0.5 * tol, depth + 1) +
               simpson(m1, b, fm, fr, fb, right, 0.5 * tol, depth + 1);
      };
  const auto integrate = [&](double a, double b, double tol) {
    const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
    return simpson(a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), tol, 0);
  };
  const Eigen::EigenSolver<StateMatrix> eig(m.A);
  std::vector<double> cuts{0.0};
  double largest = 0.0;
  for (const auto& lambda : eig.eigenvalues()) {
    largest = std::max(largest, std::abs(lambda));
    if (lambda.imag() <= 0.0) continue;
    for (double k : {0.0, 1.0, 3.0, 10.0, 30.0, 100.0})
      for (double sign : {-1.0, 1.0})
        cuts.push_back(std::max(0.0, lambda.imag() + sign * k * std::abs(lambda.real())));
  }
  const double W = 20.0 * (largest + s.omega_g);
  cuts.push_back(W);
  std::sort(cuts.begin(), cuts.end());
  // A composite Simpson pass (64 panels a segment) sets the scale, the adaptive pass integrates to
  // 1e-10 of it.
  double rough = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    for (int i = 0; i < 64; ++i) {
      const double x0 = cuts[k] + (cuts[k + 1] - cuts[k]) * i / 64,
                   x1 = cuts[k] + (cuts[k + 1] - cuts[k]) * (i + 1) / 64;
      rough += (x1 - x0) / 6 * (f(x0) + 4 * f(0.5 * (x0 + x1)) + f(x1));
    }
  }
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
    if (cuts[k + 1] > cuts[k]) sum += integrate(cuts[k], cuts[k + 1], 1e-10 * rough / cuts.size());
  // Tail: int_W^inf f = int_0^1 f(W / t) W / t^2 dt, by Simpson's rule on [1e-6, 1].
  double tail = 0.0;
  constexpr int N = 2000;
  for (int i = 0; i <= N; ++i) {
    const double t = 1e-6 + (1.0 - 1e-6) * i / N, w = (i == 0 || i == N) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    tail += w * (1.0 - 1e-6) / (3.0 * N) * f(W / t) * W / (t * t);
  }
  return 2.0 * (sum + tail);
}

TEST(RandomResponse, LyapunovVarianceIsTheFrequencyDomainIntegral) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = state_space(p, p.a0, {LoadInput::kGroundAcceleration}, every_response_output());
  for (const GroundSpectrum& s : {kKanaiTajimi, kCloughPenzien}) {
    const RandomResponse r = random_response(m, 0, s);
    ASSERT_EQ(r.status, RandomResponseStatus::kOk) << r.message;
    for (Eigen::Index out : {0, 2, 6, 10}) {  // chamber-pitch, rope-force-1, shaft-torque, sloshing-moment
      const double rms = *r.outputs[static_cast<std::size_t>(out)].rms;
      EXPECT_TRUE(test::RelNear(rms * rms, spectral_variance(m, out, s), 1e-6))
          << enum_name(s.kind) << " " << enum_name(m.outputs[static_cast<std::size_t>(out)]);
    }
  }
}

TEST(RandomResponse, LyapunovVarianceIsTheMonteCarloVarianceOfTheFilteredWhiteNoise) {
  // The lift's matrices with every eigenvalue moved left by 0.1 1/s (its sloshing mode alone decays in
  // 1e4 s, too slow for a test-sized run), the Kanai-Tajimi filter built here, the pair stepped by its
  // exact discretisation (Van Loan) with seeded normal numbers over 4e4 s: the sample variance of each
  // output, with its batch-means standard error, against the Lyapunov variance.
  const LiftParameters p = test::goupitan();
  StateSpaceModel m = state_space(p, p.a0, {LoadInput::kGroundAcceleration},
                                  {ResponseOutput::kChamberPitch, ResponseOutput::kRopeForce1});
  m.A -= 0.1 * StateMatrix::Identity();
  const RandomResponse r = random_response(m, 0, kKanaiTajimi);
  const double wg = kKanaiTajimi.omega_g, zg = kKanaiTajimi.zeta_g;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(16, 16);
  F.topLeftCorner(14, 14) = m.A;
  F(14, 15) = 1.0;
  F(15, 14) = -wg * wg;
  F(15, 15) = -2.0 * zg * wg;
  Eigen::RowVectorXd ground = Eigen::RowVectorXd::Zero(16);  // u_g = -(2 zeta w xf' + w^2 xf)
  ground(14) = -wg * wg;
  ground(15) = -2.0 * zg * wg;
  F.topRows(14) += m.B.col(0) * ground;
  Eigen::VectorXd G = Eigen::VectorXd::Zero(16);
  G(15) = -1.0;
  const numerics::WhiteNoiseStep step =
      numerics::white_noise_step(F, 2.0 * kPi * kKanaiTajimi.S0 * G * G.transpose(), 0.05);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(step.covariance);
  const Eigen::MatrixXd L = ldlt.transpositionsP().transpose() * Eigen::MatrixXd(ldlt.matrixL()) *
                            ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::mt19937_64 rng(26);
  std::normal_distribution<double> normal;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(16), e(16);
  constexpr int kBatches = 40, kPerBatch = 20000, kWarmUp = 2000;
  Eigen::MatrixXd batch = Eigen::MatrixXd::Zero(kBatches, 2);
  for (int k = -kWarmUp; k < kBatches * kPerBatch; ++k) {
    for (int i = 0; i < 16; ++i) e(i) = normal(rng);
    z = step.phi * z + L * e;
    if (k < 0) continue;
    for (int j = 0; j < 2; ++j) {
      Eigen::RowVectorXd H = Eigen::RowVectorXd::Zero(16);
      H.head(14) = m.C.row(j);
      H += m.D(j, 0) * ground;
      const double y = H.dot(z);
      batch(k / kPerBatch, j) += y * y / kPerBatch;
    }
  }
  for (int j = 0; j < 2; ++j) {
    const double mean = batch.col(j).mean();
    const double se = std::sqrt((batch.col(j).array() - mean).square().sum() / (kBatches - 1) / kBatches);
    const double exact = std::pow(*r.outputs[static_cast<std::size_t>(j)].rms, 2);
    EXPECT_LT(se, 0.03 * exact);  // the run can tell a 12 % error
    EXPECT_LT(std::abs(mean - exact), 4.0 * se) << j << ": " << mean << " vs " << exact;
  }
}

TEST(RandomResponse, StatusesInsteadOfNumbers) {
  const LiftParameters shuikou = test::bundled_lifts().find("ShuiKou").parameters;
  const StateSpaceModel unstable =
      state_space(shuikou, 10.0, {LoadInput::kChamberMoment}, every_response_output());
  const RandomResponse u = random_response(unstable, 0, kKanaiTajimi);
  EXPECT_EQ(u.status, RandomResponseStatus::kUnstable);
  for (const OutputStatistics& o : u.outputs) {
    EXPECT_EQ(o.status, RandomResponseStatus::kUnstable);
    EXPECT_FALSE(o.rms);
  }
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = state_space(p, p.a0, {LoadInput::kGroundAcceleration}, every_response_output());
  const RandomResponse white = random_response(m, 0, {SpectrumKind::kWhite, 1e-3, 0, 0, 0, 0}, 1e-3);
  const OutputStatistics& moment = white.outputs.back();  // sloshing-moment: D != 0
  EXPECT_EQ(moment.status, RandomResponseStatus::kInfiniteVariance);
  EXPECT_FALSE(moment.rms);
  EXPECT_EQ(white.outputs[0].status, RandomResponseStatus::kTooShort);  // 2 nu0 T = 6e-5 crossings
  EXPECT_TRUE(white.outputs[0].rms);
  EXPECT_FALSE(white.outputs[0].expected_peak);
  const RandomResponse kt = random_response(m, 0, kKanaiTajimi);
  EXPECT_EQ(kt.outputs.back().status, RandomResponseStatus::kNoRate);  // D u_g' carries white noise
  EXPECT_TRUE(kt.outputs.back().rms);
  EXPECT_THROW(random_response(m, 0, kKanaiTajimi, -1.0), std::invalid_argument);
  EXPECT_THROW(random_response(m, 1, kKanaiTajimi), std::invalid_argument);
  EXPECT_THROW(davenport_peak_factor(1.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
