#include "liftdyn/shiplift/ground_spectrum.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <complex>
#include <stdexcept>
#include <string>

namespace liftdyn {
namespace {

/// S0 |H (i omega I - F)^-1 G + J|^2: the density of the filter's output.
double filter_density(const SpectrumFilter& f, double S0, double omega) {
  using C = std::complex<double>;
  C gain = f.J;
  if (f.F.rows() > 0) {
    const Eigen::MatrixXcd shifted =
        C(0.0, omega) * Eigen::MatrixXcd::Identity(f.F.rows(), f.F.rows()) - f.F.cast<C>();
    gain += (f.H.cast<C>() * shifted.partialPivLu().solve(f.G.cast<C>()))(0);
  }
  return S0 * std::norm(gain);
}

TEST(GroundSpectrum, EachFilterHasItsDensity) {
  const GroundSpectrum spectra[] = {{SpectrumKind::kWhite, 0.3, 0, 0, 0, 0},
                                    {SpectrumKind::kKanaiTajimi, 0.3, 15.6, 0.6, 0, 0},
                                    {SpectrumKind::kCloughPenzien, 0.3, 15.6, 0.6, 1.6, 0.6}};
  for (const GroundSpectrum& s : spectra) {
    const SpectrumFilter f = spectrum_filter(s);
    EXPECT_DOUBLE_EQ(f.intensity, 2.0 * 3.141592653589793 * 0.3);
    for (double omega : {0.0, 0.5, 1.6, 7.0, 15.6, 40.0, 300.0}) {
      EXPECT_NEAR(s.density(omega), filter_density(f, s.S0, omega), 1e-12 * s.S0)
          << enum_name(s.kind) << omega;
      EXPECT_EQ(s.density(-omega), s.density(omega));
    }
  }
  // Closed-form values: S_KT(0) = S0, S_KT(omega_g) = S0 (1 + 4 zeta^2) / (4 zeta^2), S_CP(0) = 0.
  EXPECT_DOUBLE_EQ(spectra[1].density(0.0), 0.3);
  EXPECT_DOUBLE_EQ(spectra[1].density(15.6), 0.3 * (1.0 + 4 * 0.36) / (4 * 0.36));
  EXPECT_EQ(spectra[2].density(0.0), 0.0);
  EXPECT_EQ(spectra[0].density(123.0), 0.3);
}

TEST(GroundSpectrum, BadParametersNameTheField) {
  const auto message = [](const GroundSpectrum& s) {
    try {
      s.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({SpectrumKind::kWhite, -1, 0, 0, 0, 0}).find("S0"), std::string::npos);
  EXPECT_NE(message({SpectrumKind::kKanaiTajimi, 1, 0, 0.6, 0, 0}).find("omega_g"), std::string::npos);
  EXPECT_NE(message({SpectrumKind::kCloughPenzien, 1, 15, 0.6, 1, 0}).find("zeta_f"), std::string::npos);
  EXPECT_EQ(message({SpectrumKind::kKanaiTajimi, 1, 15, 0.6, 0, 0}), "");
}

}  // namespace
}  // namespace liftdyn
