#include "env/sensors/embree_isa_probe.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "env/sensors/embree_scene.hpp"

namespace peacock::env {
namespace {

TEST(EmbreeIsaProbe, HashesAreRepeatable) {
  EXPECT_EQ(embreeNativeHitHash(), embreeNativeHitHash());
  EXPECT_EQ(exactSceneHitHash(), exactSceneHitHash());
}

// Embree's own kernels with and without FMA give other float hits, the exact scene the same.
TEST(EmbreeIsaProbe, ForcedIsasMoveEmbreesHitsButNotTheScenes) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    GTEST_SKIP() << "needs a CPU with AVX2 and FMA";
  }
  ::setenv(EmbreeScene::kIsaVariable, "sse2", 1);
  const std::uint64_t native_sse2 = embreeNativeHitHash();
  const std::uint64_t exact_sse2 = exactSceneHitHash();
  ::setenv(EmbreeScene::kIsaVariable, "avx2", 1);
  const std::uint64_t native_avx2 = embreeNativeHitHash();
  const std::uint64_t exact_avx2 = exactSceneHitHash();
  ::unsetenv(EmbreeScene::kIsaVariable);
  EXPECT_NE(native_sse2, native_avx2);
  EXPECT_EQ(exact_sse2, exact_avx2);
  EXPECT_EQ(exact_sse2, exactSceneHitHash());
}

}  // namespace
}  // namespace peacock::env
