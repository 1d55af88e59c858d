#pragma once
/// \file ground_spectrum.hpp
/// Stationary random loads as filtered white noise: white noise of two-sided power spectral density S0
/// [unit^2 s/rad] (intensity 2 pi S0: E[w(t) w(s)] = 2 pi S0 delta(t - s)), the Kanai-Tajimi ground
/// acceleration (Kanai 1957, Tajimi 1960) and its Clough-Penzien correction (Clough & Penzien, Dynamics
/// of Structures, 1975, Sec. 21), each with its density S(omega) and a state-space filter
/// z' = F z + G w, u = H z + J w whose output u has exactly that density (docs/model.md, "Random
/// response").
///
///   Kanai-Tajimi:    xf'' + 2 zeta_g omega_g xf' + omega_g^2 xf = -w,
///                    u = -(2 zeta_g omega_g xf' + omega_g^2 xf) (the absolute acceleration of the soil),
///                    S(omega) = S0 (omega_g^4 + 4 zeta_g^2 omega_g^2 omega^2) /
///                               ((omega_g^2 - omega^2)^2 + 4 zeta_g^2 omega_g^2 omega^2);
///   Clough-Penzien:  x2'' + 2 zeta_f omega_f x2' + omega_f^2 x2 = u_KT, u = x2'' (a high-pass filter),
///                    S(omega) = S_KT(omega) omega^4 / ((omega_f^2 - omega^2)^2 + 4 zeta_f^2 omega_f^2
///                    omega^2).

#include <Eigen/Core>
#include <string>

#include "liftdyn/enum_names.hpp"

namespace liftdyn {

/// The shape of a random load's spectrum.
enum class SpectrumKind { kWhite, kKanaiTajimi, kCloughPenzien };

/// A stationary random load. S0 [unit^2 s/rad] is the two-sided density of the white noise (of the
/// load itself for kWhite, of the bedrock excitation w of the filters otherwise).
struct GroundSpectrum {
  SpectrumKind kind = SpectrumKind::kWhite;
  double S0 = 0.0;
  double omega_g = 0.0;  ///< Kanai-Tajimi soil frequency [rad/s], > 0 (filters only).
  double zeta_g = 0.0;   ///< Kanai-Tajimi soil damping ratio [-], > 0 (filters only).
  double omega_f = 0.0;  ///< Clough-Penzien high-pass frequency [rad/s], > 0 (kCloughPenzien only).
  double zeta_f = 0.0;   ///< Clough-Penzien damping ratio [-], > 0 (kCloughPenzien only).

  /// Throws std::invalid_argument naming the first field that is not finite and > 0 (S0 >= 0).
  void validate() const;
  /// S(omega) [unit^2 s/rad] at omega [rad/s] (even in omega).
  double density(double omega) const;
};

/// The filter z' = F z + G w, u = H z + J w of a spectrum: 0 states for kWhite (u = w, J = 1), 2 for
/// Kanai-Tajimi (z = [xf, xf']), 4 for Clough-Penzien (z = [xf, xf', x2, x2']); J = 0 for the filters.
struct SpectrumFilter {
  Eigen::MatrixXd F;
  Eigen::VectorXd G;
  Eigen::RowVectorXd H;
  double J = 0.0;
  double intensity = 0.0;  ///< 2 pi S0: E[w(t) w(s)] = intensity delta(t - s).
};

/// The filter of `spectrum` (validated).
SpectrumFilter spectrum_filter(const GroundSpectrum& spectrum);

}  // namespace liftdyn

namespace liftdyn {

/// Names of SpectrumKind (enum_names.hpp): the values of `--spectrum`.
template <>
struct EnumNames<SpectrumKind> {
  static constexpr const char* kWhat = "spectrum";
  static constexpr std::array kEntries{std::pair{SpectrumKind::kWhite, "white"},
                                       std::pair{SpectrumKind::kKanaiTajimi, "kanai-tajimi"},
                                       std::pair{SpectrumKind::kCloughPenzien, "clough-penzien"}};
};

}  // namespace liftdyn
