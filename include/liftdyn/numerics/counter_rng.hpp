#pragma once
/// \file counter_rng.hpp
/// Counter-based random numbers: Philox4x32-10 (Salmon, Moraes, Dror & Shaw, "Parallel random numbers:
/// as easy as 1, 2, 3", SC 2011). A number is a pure function of (seed, sample index, stream), so a
/// sample's inputs never depend on threads, ranks or the batch a sample falls in.

#include <array>
#include <cstdint>

namespace liftdyn::numerics {

/// One Philox4x32-10 block: 10 rounds of the bijection keyed by `key` applied to `counter`.
std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter,
                                           std::array<std::uint32_t, 2> key);

/// Uniform numbers in (0, 1) keyed by a 64-bit seed.
class CounterRng {
 public:
  explicit CounterRng(std::uint64_t seed) : seed_(seed) {}

  /// Two independent uniforms in (0, 1) for (index, block): counter = (index, block), key = seed.
  /// Each is (k + 1/2) 2^-52 with k the top 52 bits of 64 random bits, so never 0 or 1.
  std::array<double, 2> uniform_pair(std::uint64_t index, std::uint32_t block) const;

  /// The uniform number `stream` of sample `index`: half of uniform_pair(index, stream / 2).
  double uniform(std::uint64_t index, std::uint32_t stream) const {
    return uniform_pair(index, stream / 2)[stream % 2];
  }

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
};

}  // namespace liftdyn::numerics
