#include "metrics/atomic_file.hpp"

#include <gtest/gtest.h>

#include "tests/unique_temp_path.hpp"

#include <fstream>
#include <sstream>

namespace peacock::metrics {
namespace {

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  const auto dir = testing::uniqueTempPath("peacock_atomic_file_test");
  std::filesystem::create_directories(dir);
  const auto file = dir / "result.json";
  writeFileAtomically(file, "first");
  writeFileAtomically(file, "second\n");
  EXPECT_EQ(readAll(file), "second\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "result.json.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryThrowsAndWritesNothing) {
  const auto file = std::filesystem::path("/nonexistent_peacock_dir/result.json");
  EXPECT_THROW(writeFileAtomically(file, "x"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace peacock::metrics
