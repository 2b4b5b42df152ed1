#include "env/core/seed_stream.hpp"

#include <gtest/gtest.h>

#include <set>

namespace peacock::env {
namespace {

// Reference values: SplitMix64 seeded with 0 yields 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4,
// 0x06C45D188009454F first (Vigna's splitmix64.c).
TEST(SeedStream, StreamsAreSplitMix64Outputs) {
  EXPECT_EQ(streamSeed(0, 0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(streamSeed(0, 1), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(streamSeed(0, 2), 0x06C45D188009454FULL);
  EXPECT_EQ(splitMix64Finalize(kGoldenGamma), streamSeed(0, 0));
}

TEST(SeedStream, NearbySeedsAndStreamsGiveDistinctSeeds) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed = 0; seed < 32; ++seed)
    for (std::uint64_t stream = 0; stream < 8; ++stream) seen.insert(streamSeed(seed, stream));
  // Seed s, stream k and seed s + gamma, stream k - 1 coincide by construction; within 32
  // seeds and 8 streams nothing collides.
  EXPECT_EQ(seen.size(), 32u * 8u);
}

}  // namespace
}  // namespace peacock::env
