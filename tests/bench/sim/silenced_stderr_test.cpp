#include "bench/sim/silenced_stderr.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

namespace peacock::bench {
namespace {

TEST(SilencedStderr, DropsWhatIsWrittenToDescriptorTwoAndRestoresIt) {
  ::testing::internal::CaptureStderr();
  {
    const SilencedStderr quiet;
    std::fputs(" done.\n", stderr);
    std::fflush(stderr);
    (void)!write(STDERR_FILENO, "raw\n", 4);
  }
  std::fputs("after\n", stderr);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "after\n");
}

}  // namespace
}  // namespace peacock::bench
