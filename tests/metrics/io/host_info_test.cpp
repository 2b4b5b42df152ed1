#include "metrics/io/host_info.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "metrics/io/json_writer.hpp"

namespace peacock::metrics {
namespace {

TEST(HostInfo, RecordsTheCpuTheLevelAndTheForcings) {
  ::setenv("PEACOCK_EMBREE_ISA", "sse2", 1);
  ::setenv("GLIBC_TUNABLES", "glibc.cpu.hwcaps=-FMA", 1);
  const HostInfo host = currentHostInfo();
  ::unsetenv("PEACOCK_EMBREE_ISA");
  ::unsetenv("GLIBC_TUNABLES");
  EXPECT_FALSE(host.cpu_model.empty());
  EXPECT_EQ(host.isa_level.rfind("x86-64-v", 0), 0u) << host.isa_level;
  EXPECT_EQ(host.embree_isa, "sse2");
  EXPECT_EQ(host.glibc_tunables, "glibc.cpu.hwcaps=-FMA");
  EXPECT_EQ(host.libm.rfind("pinned", 0), 0u) << host.libm;
  EXPECT_EQ(currentHostInfo().embree_isa, "auto");
  const std::string line = hostSummary(host);
  EXPECT_NE(line.find("embree isa sse2"), std::string::npos) << line;
  EXPECT_NE(line.find("GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA"), std::string::npos) << line;
}

TEST(HostInfo, LevelFollowsTheCpuFlags) {
  const std::string level = x86_64Level();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("fma")) {
    EXPECT_EQ(level, "x86-64-v4");
  } else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    EXPECT_EQ(level, "x86-64-v3");
  } else {
    EXPECT_NE(level, "x86-64-v4");
  }
}

TEST(HostInfo, JsonHasEveryField) {
  JsonWriter json;
  json.beginObject();
  writeHostJson(json, HostInfo{"cpu", "x86-64-v3", "auto", "", "pinned"});
  json.endObject();
  EXPECT_NE(json.str().find("\"cpu_model\""), std::string::npos);
  EXPECT_NE(json.str().find("\"isa_level\""), std::string::npos);
  EXPECT_NE(json.str().find("\"embree_isa\""), std::string::npos);
  EXPECT_NE(json.str().find("\"glibc_tunables\""), std::string::npos);
  EXPECT_NE(json.str().find("\"libm\""), std::string::npos);
}

}  // namespace
}  // namespace peacock::metrics
