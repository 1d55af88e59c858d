#include "liftdyn/shiplift/ground_spectrum.hpp"

#include <cmath>

#include "internal/argument_checks.hpp"
#include "liftdyn/constants.hpp"

namespace liftdyn {

void GroundSpectrum::validate() const {
  detail::require_non_negative("S0", S0);
  if (kind == SpectrumKind::kWhite) return;
  detail::require_positive("omega_g", omega_g);
  detail::require_positive("zeta_g", zeta_g);
  if (kind == SpectrumKind::kKanaiTajimi) return;
  detail::require_positive("omega_f", omega_f);
  detail::require_positive("zeta_f", zeta_f);
}

double GroundSpectrum::density(double omega) const {
  const double w2 = omega * omega;
  double s = S0;
  if (kind == SpectrumKind::kWhite) return s;
  const double g2 = omega_g * omega_g, cg = 4.0 * zeta_g * zeta_g * g2 * w2;
  s *= (g2 * g2 + cg) / ((g2 - w2) * (g2 - w2) + cg);
  if (kind == SpectrumKind::kKanaiTajimi) return s;
  const double f2 = omega_f * omega_f;
  return s * w2 * w2 / ((f2 - w2) * (f2 - w2) + 4.0 * zeta_f * zeta_f * f2 * w2);
}

SpectrumFilter spectrum_filter(const GroundSpectrum& spectrum) {
  spectrum.validate();
  SpectrumFilter f;
  f.intensity = 2.0 * kPi * spectrum.S0;
  if (spectrum.kind == SpectrumKind::kWhite) {
    f.F.resize(0, 0);
    f.G.resize(0);
    f.H.resize(0);
    f.J = 1.0;
    return f;
  }
  const double kg = spectrum.omega_g * spectrum.omega_g, cg = 2.0 * spectrum.zeta_g * spectrum.omega_g;
  const Eigen::Index n = spectrum.kind == SpectrumKind::kKanaiTajimi ? 2 : 4;
  f.F = Eigen::MatrixXd::Zero(n, n);
  f.G = Eigen::VectorXd::Zero(n);
  f.H = Eigen::RowVectorXd::Zero(n);
  // xf'' = -kg xf - cg xf' - w; u_KT = -(cg xf' + kg xf).
  f.F(0, 1) = 1.0;
  f.F(1, 0) = -kg;
  f.F(1, 1) = -cg;
  f.G(1) = -1.0;
  Eigen::RowVectorXd kanai_tajimi = Eigen::RowVectorXd::Zero(n);
  kanai_tajimi(0) = -kg;
  kanai_tajimi(1) = -cg;
  if (n == 2) {
    f.H = kanai_tajimi;
    return f;
  }
  // x2'' = u_KT - kf x2 - cf x2', u = x2''.
  const double kf = spectrum.omega_f * spectrum.omega_f, cf = 2.0 * spectrum.zeta_f * spectrum.omega_f;
  f.F(2, 3) = 1.0;
  f.F.row(3) = kanai_tajimi;
  f.F(3, 2) = -kf;
  f.F(3, 3) = -cf;
  f.H = f.F.row(3);
  return f;
}

}  // namespace liftdyn
