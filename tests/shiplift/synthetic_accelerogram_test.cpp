#include "liftdyn/shiplift/synthetic_accelerogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "liftdyn/constants.hpp"

namespace liftdyn {
namespace {

/// A stationary record: no build-up, no decay.
SyntheticAccelerogramOptions stationary(double duration, double rate, std::uint64_t seed) {
  SyntheticAccelerogramOptions o;
  o.duration = duration;
  o.sample_rate = rate;
  o.seed = seed;
  o.envelope = {0.0, duration, 0.0};
  return o;
}

TEST(SyntheticAccelerogram, TheBundledDefaultsAre4001SamplesAt100HzAndASeedGivesOneRecord) {
  const SyntheticAccelerogramOptions options;
  const LoadRecord a = synthetic_accelerogram(options), b = synthetic_accelerogram(options);
  ASSERT_EQ(a.t.size(), 4001u);
  EXPECT_EQ(a.t.back(), 40.0);
  EXPECT_EQ(a.t[7], 0.07);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.value.front(), 0.0);  // the envelope starts at 0: the lift starts at rest
  SyntheticAccelerogramOptions other = options;
  other.seed = 2027;
  EXPECT_NE(synthetic_accelerogram(other).value, a.value);
  EXPECT_FALSE(record_problem(a));
}

TEST(SyntheticAccelerogram, TheEnvelopeMultipliesTheStationarySampleExactly) {
  const SyntheticAccelerogramOptions options;
  const LoadRecord shaped = synthetic_accelerogram(options);
  const LoadRecord plain =
      synthetic_accelerogram(stationary(options.duration, options.sample_rate, options.seed));
  const JenningsEnvelope& e = options.envelope;
  for (std::size_t k = 0; k < shaped.t.size(); ++k)
    ASSERT_EQ(shaped.value[k], e(shaped.t[k]) * plain.value[k]) << k;
  // The envelope of Jennings, Housner & Tsai: quadratic, flat, exponential, continuous.
  EXPECT_DOUBLE_EQ(e(0.5 * e.rise), 0.25);
  EXPECT_EQ(e(e.rise), 1.0);
  EXPECT_EQ(e(e.strong_end), 1.0);
  EXPECT_DOUBLE_EQ(e(e.strong_end + 4.0), std::exp(-4.0 * e.decay));
}

/// Mean and standard error of the variance of x by batch means (40 batches).
std::pair<double, double> variance_with_error(const std::vector<double>& x) {
  constexpr int kBatches = 40;
  const std::size_t per = x.size() / kBatches;
  std::vector<double> batch(kBatches, 0.0);
  for (int b = 0; b < kBatches; ++b) {
    for (std::size_t k = 0; k < per; ++k) batch[b] += x[b * per + k] * x[b * per + k] / per;
  }
  double mean = 0.0, spread = 0.0;
  for (double v : batch) mean += v / kBatches;
  for (double v : batch) spread += (v - mean) * (v - mean) / (kBatches - 1);
  return {mean, std::sqrt(spread / kBatches)};
}

TEST(SyntheticAccelerogram, TheStationaryVarianceIsTheKanaiTajimiVariance) {
  for (std::uint64_t seed : {1u, 2u}) {
    const SyntheticAccelerogramOptions o = stationary(4000.0, 50.0, seed);
    const auto [variance, error] = variance_with_error(synthetic_accelerogram(o).value);
    const double expected = kanai_tajimi_variance(o.spectrum);
    EXPECT_LT(error, 0.02 * expected);  // the test can tell a 10 % error
    EXPECT_LT(std::abs(variance - expected), 4.0 * error) << variance << " vs " << expected;
  }
}

TEST(SyntheticAccelerogram, TheWelchSpectrumIsTheKanaiTajimiDensity) {
  // Two-sided density estimate dt / (2 pi sum w^2) |sum_k w_k x_k exp(-i omega t_k)|^2, Hann window,
  // averaged over the segments of a long stationary record and five neighbouring Fourier frequencies:
  // relative standard error about 1 / sqrt(5 * segments) = 3 %.
  const SyntheticAccelerogramOptions o = stationary(8000.0, 50.0, 7);
  const std::vector<double> x = synthetic_accelerogram(o).value;
  constexpr std::size_t kSegment = 2048;
  const std::size_t segments = x.size() / kSegment;
  const double dt = 1.0 / o.sample_rate, T = kSegment * dt, dw = 2.0 * kPi / T;
  std::vector<double> window(kSegment);
  double w2 = 0.0;
  for (std::size_t k = 0; k < kSegment; ++k) {
    window[k] = 0.5 - 0.5 * std::cos(2.0 * kPi * k / kSegment);
    w2 += window[k] * window[k];
  }
  const double wg = o.spectrum.omega_g;
  for (double omega : {0.3 * wg, wg, 3.0 * wg}) {
    const long centre = std::lround(omega / dw);
    double estimate = 0.0, expected = 0.0;
    int count = 0;
    for (long f = centre - 2; f <= centre + 2; ++f) {
      const double w = f * dw;
      for (std::size_t s = 0; s < segments; ++s) {
        std::complex<double> sum = 0.0;
        for (std::size_t k = 0; k < kSegment; ++k)
          sum += window[k] * x[s * kSegment + k] * std::polar(1.0, -w * k * dt);
        estimate += dt / (2.0 * kPi * w2) * std::norm(sum);
        ++count;
      }
      // The samples' density is the continuous one folded at the Nyquist frequency (aliasing).
      for (int m = -3; m <= 3; ++m) expected += o.spectrum.density(w + m * 2.0 * kPi / dt) * segments;
    }
    estimate /= count;
    expected /= count;
    EXPECT_LT(std::abs(estimate / expected - 1.0), 4.0 / std::sqrt(count)) << "omega " << omega;
  }
}

TEST(SyntheticAccelerogram, BadOptionsNameTheField) {
  SyntheticAccelerogramOptions o;
  o.sample_rate = 0.0;
  EXPECT_THROW(synthetic_accelerogram(o), std::invalid_argument);
  o = {};
  o.envelope.strong_end = 1.0;
  try {
    synthetic_accelerogram(o);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("strong_end"), std::string::npos);
  }
  o = {};
  o.spectrum.kind = SpectrumKind::kWhite;
  EXPECT_THROW(synthetic_accelerogram(o), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
