#include "liftdyn/numerics/counter_rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace liftdyn::numerics {
namespace {

// Known-answer vectors of Random123's kat_vectors for philox4x32_10.
TEST(Philox, MatchesRandom123KnownAnswers) {
  using A4 = std::array<std::uint32_t, 4>;
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}), (A4{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}));
  EXPECT_EQ(philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu}),
            (A4{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}));
  EXPECT_EQ(philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u}),
            (A4{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}));
}

TEST(CounterRng, IsAPureFunctionOfSeedIndexAndStream) {
  const CounterRng a(42), b(42), c(43);
  EXPECT_EQ(a.uniform(123456789, 3), b.uniform(123456789, 3));
  EXPECT_NE(a.uniform(123456789, 3), c.uniform(123456789, 3));
  EXPECT_NE(a.uniform(123456789, 3), a.uniform(123456789, 2));
  EXPECT_NE(a.uniform(123456789, 3), a.uniform(123456790, 3));
  EXPECT_EQ(a.uniform(7, 5), a.uniform_pair(7, 2)[1]);
}

TEST(CounterRng, UniformsAreInsideTheOpenIntervalWithTheRightMoments) {
  const CounterRng rng(2026);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0, lag = 0.0, previous = 0.5;
  for (int j = 0; j < n; ++j) {
    const double u = rng.uniform(static_cast<std::uint64_t>(j), 0);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    lag += (u - 0.5) * (previous - 0.5);
    previous = u;
  }
  // Mean 1/2 and variance 1/12 within about 5 standard errors; no lag-1 correlation.
  EXPECT_NEAR(sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
  EXPECT_NEAR(lag / n, 0.0, 5.0 / 12.0 / std::sqrt(static_cast<double>(n)));
}

}  // namespace
}  // namespace liftdyn::numerics
