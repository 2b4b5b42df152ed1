#pragma once

#include <cstdint>

// SplitMix64 (Steele, Lea, Flood 2014; Vigna's reference constants): the one way the harness
// derives independent seeds from an episode's seed, so nearby seeds give unrelated streams.
namespace peacock::env {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

/// SplitMix64's output function: a bijection that scatters nearby inputs.
constexpr std::uint64_t splitMix64Finalize(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The (stream + 1)-th SplitMix64 output of a generator seeded with `seed`: stream 0, 1, ...
/// of one episode (or one planning cycle) are independent of each other and of the seed.
constexpr std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  return splitMix64Finalize(seed + kGoldenGamma * (stream + 1));
}

}  // namespace peacock::env
