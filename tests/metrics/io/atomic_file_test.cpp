#include "metrics/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include "env/core/input_error.hpp"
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

// Issue 27: renaming over a symlink replaced it (and as root over a device node); a symlinked
// temporary would be written through. Each is refused before anything is written, and what
// the link points to is untouched.
TEST(AtomicFile, NeverReplacesOrWritesThroughALinkAFolderOrADevice) {
  const auto dir = testing::uniqueTempPath("peacock_atomic_file_links");
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir / "target.txt", "keep me");
  std::filesystem::create_symlink(dir / "target.txt", dir / "link.json");
  EXPECT_THROW(writeFileAtomically(dir / "link.json", "new"), env::InputError);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  std::filesystem::create_symlink(dir / "target.txt", dir / "out.json.tmp");
  EXPECT_THROW(writeFileAtomically(dir / "out.json", "new"), env::InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
  EXPECT_EQ(readAll(dir / "target.txt"), "keep me");
  std::filesystem::create_directories(dir / "folder.json");
  try {
    writeFileAtomically(dir / "folder.json", "x");
    ADD_FAILURE() << "a folder was accepted";
  } catch (const env::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found a folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeFileAtomically("/dev/null", "x"), env::InputError);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace peacock::metrics
