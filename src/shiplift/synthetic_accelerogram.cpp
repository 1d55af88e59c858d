#include "liftdyn/shiplift/synthetic_accelerogram.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "internal/argument_checks.hpp"
#include "liftdyn/constants.hpp"
#include "liftdyn/numerics/counter_rng.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/white_noise_lti.hpp"

namespace liftdyn {
namespace {

/// The lower factor L of a symmetric positive semi-definite S = L L' (pivoted LDL', negative rounding
/// in D clipped to 0).
Eigen::MatrixXd covariance_factor(const Eigen::MatrixXd& S) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
  const Eigen::VectorXd d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  Eigen::MatrixXd L = ldlt.matrixL();
  L = ldlt.transpositionsP().transpose() * L;
  return L * d.asDiagonal();
}

}  // namespace

void JenningsEnvelope::validate() const {
  detail::require_non_negative("rise", rise);
  detail::require_non_negative("strong_end", strong_end);
  detail::require_non_negative("decay", decay);
  if (strong_end < rise)
    throw std::invalid_argument(fmt::format("strong_end must be >= rise = {} s, got {}", rise, strong_end));
}

double JenningsEnvelope::operator()(double t) const {
  if (t < rise) return (t / rise) * (t / rise);
  if (t <= strong_end) return 1.0;
  return std::exp(-decay * (t - strong_end));
}

void SyntheticAccelerogramOptions::validate() const {
  if (spectrum.kind != SpectrumKind::kKanaiTajimi)
    throw std::invalid_argument(
        fmt::format("spectrum must be kanai-tajimi, got {}", enum_name(spectrum.kind)));
  spectrum.validate();
  envelope.validate();
  detail::require_positive("duration", duration);
  detail::require_positive("sample_rate", sample_rate);
  if (sample_rate * duration < 1.0)
    throw std::invalid_argument(
        fmt::format("sample_rate must be >= 1 / duration = {} Hz, got {}", 1.0 / duration, sample_rate));
}

LoadRecord synthetic_accelerogram(const SyntheticAccelerogramOptions& options) {
  options.validate();
  const SpectrumFilter filter = spectrum_filter(options.spectrum);
  const Eigen::MatrixXd Q = filter.intensity * filter.G * filter.G.transpose();
  const numerics::WhiteNoiseStep step = numerics::white_noise_step(filter.F, Q, 1.0 / options.sample_rate);
  const Eigen::MatrixXd noise = covariance_factor(step.covariance);
  const Eigen::MatrixXd start = covariance_factor(numerics::solve_lyapunov(filter.F, Q));
  const numerics::CounterRng rng(options.seed);
  const auto normals = [&](std::uint64_t k) {
    const auto pair = rng.uniform_pair(k, 0);
    return Eigen::Vector2d(numerics::normal_quantile(pair[0]), numerics::normal_quantile(pair[1]));
  };
  const long n = numerics::time_grid_size(options.duration * options.sample_rate, 1.0);
  LoadRecord record;
  record.t.reserve(static_cast<std::size_t>(n));
  record.value.reserve(static_cast<std::size_t>(n));
  Eigen::Vector2d z = start * normals(0);
  for (long k = 0; k < n; ++k) {
    if (k > 0) z = step.phi * z + noise * normals(static_cast<std::uint64_t>(k));
    const double t = static_cast<double>(k) / options.sample_rate;
    record.t.push_back(t);
    record.value.push_back(options.envelope(t) * (filter.H * z)(0) + 0.0);  // + 0: no -0 at t = 0
  }
  return record;
}

double kanai_tajimi_variance(const GroundSpectrum& spectrum) {
  const double z = spectrum.zeta_g;
  return kPi * spectrum.S0 * spectrum.omega_g * (1.0 + 4.0 * z * z) / (2.0 * z);
}

}  // namespace liftdyn
