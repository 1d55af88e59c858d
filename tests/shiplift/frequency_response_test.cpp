#include "liftdyn/shiplift/frequency_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// Seven decoupled oscillators q'' + 2 zeta_k w_k q' + w_k^2 q = u, the input on oscillator `driven`,
/// the output its position: H = 1 / (w^2 - omega^2 + 2 i zeta w omega) in closed form.
StateSpaceModel oscillators(int driven, double zeta) {
  StateSpaceModel m;
  m.A.setZero();
  for (int k = 0; k < kNumDof; ++k) {
    const double w = 0.5 + k;
    m.A(2 * k, 2 * k) = -2.0 * zeta * w;
    m.A(2 * k, 2 * k + 1) = -w * w;
    m.A(2 * k + 1, 2 * k) = 1.0;
  }
  m.B.setZero(kNumStates, 1);
  m.B(2 * driven, 0) = 1.0;
  m.C.setZero(1, kNumStates);
  m.C(0, 2 * driven + 1) = 1.0;
  m.D.setZero(1, 1);
  return m;
}

TEST(FrequencyResponse, OscillatorGainAndNormAreTheClosedForms) {
  for (int driven : {0, 3, 6}) {
    for (double zeta : {0.01, 0.05, 0.3}) {
      const StateSpaceModel m = oscillators(driven, zeta);
      const double w = 0.5 + driven;
      for (double omega : {0.0, 0.3, w, 2.0 * w}) {
        const std::complex<double> expected =
            1.0 / std::complex<double>(w * w - omega * omega, 2.0 * zeta * w * omega);
        EXPECT_LT(std::abs(transfer_gain(m, 0, 0, omega) - expected), 1e-13 * std::abs(expected));
      }
      // Peak of a damped oscillator: at w sqrt(1 - 2 zeta^2), 1 / (2 zeta w^2 sqrt(1 - zeta^2)).
      const HinfNorm norm = hinf_norm(m, 0, 0);
      ASSERT_EQ(norm.status, HinfStatus::kOk) << norm.message;
      EXPECT_TRUE(test::RelNear(norm.norm, 1.0 / (2.0 * zeta * w * w * std::sqrt(1.0 - zeta * zeta)),
                                2.0 * kHinfRelativeTolerance + 1e-12));
      EXPECT_TRUE(test::RelNear(norm.omega, w * std::sqrt(1.0 - 2.0 * zeta * zeta), 1e-3));
    }
  }
}

/// H(i omega) by the modal sum sum_k (C v_k)(w_k B) / (i omega - lambda_k) + D, with V the eigenvectors
/// and W = V^-1: a second route to transfer_gain()'s linear solve.
std::complex<double> modal_gain(const StateSpaceModel& m, Eigen::Index out, Eigen::Index in, double omega) {
  const Eigen::EigenSolver<StateMatrix> eig(m.A);
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> V = eig.eigenvectors();
  const Eigen::Matrix<std::complex<double>, kNumStates, kNumStates> W = V.inverse();
  std::complex<double> sum = m.D(out, in);
  for (int k = 0; k < kNumStates; ++k) {
    const std::complex<double> cv = (m.C.row(out).cast<std::complex<double>>() * V.col(k))(0, 0);
    const std::complex<double> wb = (W.row(k) * m.B.col(in).cast<std::complex<double>>())(0, 0);
    sum += cv * wb / (std::complex<double>(0.0, omega) - eig.eigenvalues()(k));
  }
  return sum;
}

TEST(FrequencyResponse, ShipLiftGainIsTheModalSumAndTheStaticResponseAtZero) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = state_space(p, p.a0, every_load_input(), every_response_output());
  for (Eigen::Index in = 0; in < m.B.cols(); ++in) {
    const StateVector static_state = -m.A.fullPivLu().solve(m.B.col(in));
    for (Eigen::Index out = 0; out < m.C.rows(); ++out) {
      // Some outputs are 0 by symmetry: compare on the scale of the row times a typical response.
      const double floor = 1e-12 * m.C.row(out).norm() * static_state.norm();
      const std::complex<double> h0 = transfer_gain(m, out, in, 0.0);
      EXPECT_NEAR(h0.real(), (m.C.row(out) * static_state)(0, 0) + m.D(out, in),
                  1e-12 * std::abs(h0) + floor);
      for (double omega : {0.2, 0.7, 3.0, 11.0}) {
        const std::complex<double> h = transfer_gain(m, out, in, omega);
        EXPECT_LT(std::abs(h - modal_gain(m, out, in, omega)), 1e-7 * std::abs(h) + floor)
            << "output " << out << " input " << in << " omega " << omega;
      }
    }
  }
}

// The Hamiltonian bisection against a brute-force scan: 20 000 points up to twice the largest natural
// frequency, 4000 more across every resonance band (Im lambda -/+ 10 |Re lambda|: the sloshing mode's
// peak is 1e-4 rad/s wide), then a golden-section refinement of the best point.
TEST(FrequencyResponse, HinfNormOfTheShipLiftIsTheRefinedScanMaximum) {
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = state_space(p, p.a0, every_load_input(), every_response_output());
  const ComplexStateVector poles = analyze_stability(m.A).eigenvalues;
  std::vector<double> grid;
  constexpr int kScan = 20000, kBand = 4000;
  const double top = 2.0 * poles.cwiseAbs().maxCoeff();
  for (int k = 0; k <= kScan; ++k) grid.push_back(top * k / kScan);
  for (const std::complex<double>& pole : poles) {
    if (pole.imag() <= 0.0) continue;
    const double half = 10.0 * std::abs(pole.real());
    for (int k = 0; k <= kBand; ++k)
      grid.push_back(std::max(0.0, pole.imag() - half + 2.0 * half * k / kBand));
  }
  const std::vector<Eigen::Index> outputs{0, 2, 10};
  for (Eigen::Index in : {0, 1, 2}) {
    // One solve per frequency gives every output's gain.
    std::vector<double> best(outputs.size(), 0.0), best_omega(outputs.size(), 0.0);
    for (double omega : grid) {
      const Eigen::Matrix<std::complex<double>, kNumStates, 1> x =
          (std::complex<double>(0.0, omega) * StateMatrix::Identity() - m.A)
              .partialPivLu()
              .solve(m.B.col(in).cast<std::complex<double>>());
      for (std::size_t k = 0; k < outputs.size(); ++k) {
        const double g =
            std::abs((m.C.row(outputs[k]).cast<std::complex<double>>() * x)(0, 0) + m.D(outputs[k], in));
        if (g > best[k]) best[k] = g, best_omega[k] = omega;
      }
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      const Eigen::Index out = outputs[k];
      auto gain = [&](double omega) { return std::abs(transfer_gain(m, out, in, omega)); };
      double lo = std::max(0.0, best_omega[k] - top / kScan), hi = best_omega[k] + top / kScan;
      for (int step = 0; step < 200; ++step) {
        const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
        (gain(m1) < gain(m2) ? lo : hi) = gain(m1) < gain(m2) ? m1 : m2;
      }
      const double scan_max = std::max(best[k], gain(0.5 * (lo + hi)));
      const HinfNorm norm = hinf_norm(m, out, in);
      ASSERT_EQ(norm.status, HinfStatus::kOk) << norm.message;
      EXPECT_GE(norm.norm, scan_max * (1.0 - 1e-12)) << "output " << out << " input " << in;
      EXPECT_TRUE(test::RelNear(norm.norm, scan_max, 1e-8)) << "output " << out << " input " << in;
    }
  }
}

TEST(FrequencyResponse, UnstableModelHasNoNormAndGridIsAsAsked) {
  const LiftParameters p = test::goupitan();
  const double a_cr = a_cr_static(p).a_cr;
  const StateSpaceModel unstable =
      state_space(p, 0.8 * a_cr, {LoadInput::kChamberMoment}, {ResponseOutput::kChamberPitch});
  const FrequencyResponse r = frequency_response(unstable, 0, 0, 0.0, 2.0, 5);
  EXPECT_EQ(r.hinf.status, HinfStatus::kUnstable);
  EXPECT_TRUE(std::isnan(r.hinf.norm));
  EXPECT_NE(r.hinf.message.find("not certainly stable"), std::string::npos) << r.hinf.message;
  ASSERT_EQ(r.omega.size(), 5u);
  EXPECT_EQ(r.omega.front(), 0.0);
  EXPECT_EQ(r.omega.back(), 2.0);
  EXPECT_EQ(r.omega[2], 1.0);
  for (std::size_t k = 0; k < r.omega.size(); ++k) {
    EXPECT_EQ(r.magnitude[k], std::abs(transfer_gain(unstable, 0, 0, r.omega[k])));
    EXPECT_LE(r.magnitude[k], r.peak_magnitude);
  }
}

TEST(FrequencyResponse, RefusesBadGridsAndPairs) {
  const StateSpaceModel m = oscillators(0, 0.1);
  EXPECT_THROW(frequency_response(m, 0, 0, -1.0, 2.0, 10), std::invalid_argument);
  EXPECT_THROW(frequency_response(m, 0, 0, 1.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(frequency_response(m, 0, 0, 0.0, std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(frequency_response(m, 0, 0, 0.0, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(frequency_response(m, 1, 0, 0.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(transfer_gain(m, 0, 1, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
