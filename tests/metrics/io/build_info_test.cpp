#include "metrics/io/build_info.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

TEST(BuildInfo, NamesCommitCompilerAndLibraries) {
  const BuildInfo info = currentBuildInfo();
  EXPECT_FALSE(info.git_commit.empty());
  EXPECT_FALSE(info.compiler.empty());
  EXPECT_NE(info.libraries.find("ompl 1.5"), std::string::npos);
  EXPECT_NE(info.libraries.find("embree 3"), std::string::npos);
}

}  // namespace
}  // namespace peacock::metrics
