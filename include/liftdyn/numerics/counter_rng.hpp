#pragma once
/// \file counter_rng.hpp
/// Counter-based random numbers: Philox4x32-10 (Salmon, Moraes, Dror & Shaw, "Parallel random numbers:
/// as easy as 1, 2, 3", SC 2011). A number is a pure function of (seed, sample index, stream), so a
/// sample's inputs never depend on threads, ranks or the batch a sample falls in.

#include <array>
#include <cstdint>

namespace liftdyn::numerics {

namespace detail {

inline constexpr std::uint32_t kMultiplier0 = 0xD2511F53u, kMultiplier1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;

inline std::uint32_t high_word(std::uint64_t x) { return static_cast<std::uint32_t>(x >> 32); }
inline std::uint32_t low_word(std::uint64_t x) { return static_cast<std::uint32_t>(x); }

/// The top 52 of 64 random bits to (k + 1/2) 2^-52: exact in double, strictly inside (0, 1).
inline double to_open_unit(std::uint32_t hi, std::uint32_t lo) {
  const std::uint64_t bits = ((static_cast<std::uint64_t>(hi) << 32) | lo) >> 12;
  return (static_cast<double>(bits) + 0.5) * 0x1p-52;
}

}  // namespace detail

/// One Philox4x32-10 block: 10 rounds of the bijection keyed by `key` applied to `counter` (inline: the
/// Monte Carlo draws five blocks per sample).
inline std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> c,
                                                  std::array<std::uint32_t, 2> key) {
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] += detail::kWeyl0;
      key[1] += detail::kWeyl1;
    }
    const std::uint64_t p0 = static_cast<std::uint64_t>(detail::kMultiplier0) * c[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(detail::kMultiplier1) * c[2];
    c = {detail::high_word(p1) ^ c[1] ^ key[0], detail::low_word(p1), detail::high_word(p0) ^ c[3] ^ key[1],
         detail::low_word(p0)};
  }
  return c;
}

/// Uniform numbers in (0, 1) keyed by a 64-bit seed.
class CounterRng {
 public:
  explicit CounterRng(std::uint64_t seed) : seed_(seed) {}

  /// Two independent uniforms in (0, 1) for (index, block): counter = (index, block), key = seed.
  /// Each is (k + 1/2) 2^-52 with k the top 52 bits of 64 random bits, so never 0 or 1.
  std::array<double, 2> uniform_pair(std::uint64_t index, std::uint32_t block) const {
    const auto r = philox4x32_10({detail::low_word(index), detail::high_word(index), block, 0u},
                                 {detail::low_word(seed_), detail::high_word(seed_)});
    return {detail::to_open_unit(r[0], r[1]), detail::to_open_unit(r[2], r[3])};
  }

  /// The uniform number `stream` of sample `index`: half of uniform_pair(index, stream / 2).
  double uniform(std::uint64_t index, std::uint32_t stream) const {
    return uniform_pair(index, stream / 2)[stream % 2];
  }

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
};

}  // namespace liftdyn::numerics
