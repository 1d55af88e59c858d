#pragma once
/// \file synthetic_accelerogram.hpp
/// A synthetic longitudinal ground acceleration for `liftdyn forced-response`: a sample of the
/// stationary Kanai-Tajimi process (ground_spectrum.hpp), drawn exactly at the sample times (the
/// filter's state propagated by its exact white-noise discretisation, white_noise_lti.hpp, with
/// standard normal numbers from the counter RNG, so a seed gives the same record on every machine that
/// rounds the same), multiplied by the deterministic envelope of Jennings, Housner & Tsai (1968):
///   e(t) = (t / t1)^2 for t < t1,  1 for t1 <= t <= t2,  exp(-c (t - t2)) for t > t2.
/// The filter starts from its stationary distribution, so the record's variance at t is e(t)^2 sigma^2
/// with sigma^2 = pi S0 omega_g (1 + 4 zeta_g^2) / (2 zeta_g), the variance of the Kanai-Tajimi process.

#include <cstdint>

#include "liftdyn/shiplift/forced_response.hpp"
#include "liftdyn/shiplift/ground_spectrum.hpp"

namespace liftdyn {

/// The envelope of Jennings, Housner & Tsai (1968).
struct JenningsEnvelope {
  double rise = 2.0;         ///< t1 [s], >= 0: the end of the quadratic build-up.
  double strong_end = 12.0;  ///< t2 [s], >= t1: the end of the strong motion.
  double decay = 0.25;       ///< c [1/s], >= 0: the exponential decay after t2.

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  /// e(t) [-] at t >= 0 [s].
  double operator()(double t) const;
};

/// What to generate. The defaults are the bundled record data/synthetic_accelerogram.csv: firm soil
/// (omega_g = 15.6 rad/s, zeta_g = 0.6, Kanai-Tajimi's values), S0 = 1e-3 m^2/s^3 (sigma = 0.32 m/s^2
/// in the strong phase), 40 s at 100 Hz (4001 samples), seed 2026.
struct SyntheticAccelerogramOptions {
  GroundSpectrum spectrum{SpectrumKind::kKanaiTajimi, 1e-3, 15.6, 0.6, 0.0, 0.0};
  JenningsEnvelope envelope;
  double duration = 40.0;      ///< [s], > 0.
  double sample_rate = 100.0;  ///< [Hz], > 0 and >= 1 / duration.
  std::uint64_t seed = 2026;

  /// Throws std::invalid_argument naming the first bad field (the spectrum must be Kanai-Tajimi).
  void validate() const;
};

/// The record u(t_k) [m/s^2] at t_k = k / sample_rate (one rounding: 0.07, not 7 x 0.01), k = 0 ..
/// floor(duration sample_rate).
LoadRecord synthetic_accelerogram(const SyntheticAccelerogramOptions& options);

/// sigma^2 = pi S0 omega_g (1 + 4 zeta_g^2) / (2 zeta_g) [m^2/s^4]: the variance of the stationary
/// Kanai-Tajimi process, int S(omega) d omega over the real line.
double kanai_tajimi_variance(const GroundSpectrum& spectrum);

}  // namespace liftdyn
