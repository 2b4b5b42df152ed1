#include "bench/sim/writable_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::bench {
namespace {
namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("writable_folder_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The error's field and message, or "" when the folder passes.
std::string refusal(const fs::path& dir, std::size_t longest_below = 0) {
  try {
    requireWritableFolder(dir, "--out", longest_below);
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "--out");
    return e.what();
  }
  return "";
}

TEST(WritableFolder, AFolderNotYetMadeUnderAWritableOneIsAccepted) {
  const fs::path dir = freshFolder("new");
  EXPECT_EQ(refusal(dir / "a" / "b"), "");
  EXPECT_FALSE(fs::exists(dir / "a"));  // the check makes nothing that stays
  for (const auto& entry : fs::directory_iterator(dir)) ADD_FAILURE() << entry.path();
  fs::remove_all(dir);
}

TEST(WritableFolder, AFileInTheWayIsRefused) {
  const fs::path dir = freshFolder("file");
  std::ofstream(dir / "plain") << "x";
  EXPECT_NE(refusal(dir / "plain" / "out").find("is not a folder"), std::string::npos);
  fs::remove_all(dir);
}

TEST(WritableFolder, AReadOnlyFileSystemIsRefused) {
  EXPECT_NE(refusal("/proc/self/out").find("cannot write in"), std::string::npos);
}

TEST(WritableFolder, APathTooLongForTheFilesBelowItIsRefused) {
  const fs::path dir = freshFolder("long");
  const std::size_t room = PATH_MAX - fs::absolute(dir).string().size();
  EXPECT_EQ(refusal(dir, room - 10), "");
  EXPECT_NE(refusal(dir, room).find("PATH_MAX"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace peacock::bench
