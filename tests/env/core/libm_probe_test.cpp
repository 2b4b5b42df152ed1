#include "env/core/libm_probe.hpp"

#include <gtest/gtest.h>

namespace peacock::env {
namespace {

TEST(LibmProbe, TheTestExecutablesLibmIsPinned) { EXPECT_TRUE(libmIsPinned()); }

TEST(LibmProbe, HashesAreRepeatableAndTellTheImplementationsApart) {
  const std::uint64_t process = libmProbeHash(LibmSource::process);
  const std::uint64_t glibc = libmProbeHash(LibmSource::glibc);
  EXPECT_EQ(libmProbeHash(LibmSource::process), process);
  EXPECT_EQ(libmProbeHash(LibmSource::glibc), glibc);
  // SLEEF and glibc round differently somewhere in 2.4 million results.
  EXPECT_NE(process, glibc);
}

}  // namespace
}  // namespace peacock::env
