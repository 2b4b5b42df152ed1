#include "bench/suite/suite_folder_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <optional>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

namespace fs = std::filesystem;

// The lock is flock(2), which is per open file: a second process is what it must stop.
int exitOfAChildTakingTheLock(const fs::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      const SuiteFolderLock lock(dir, "child", true);
      _exit(0);
    } catch (const env::InputError& e) {
      const std::string message = e.what();
      _exit(message.find("is in use by pid " + std::to_string(getppid())) != std::string::npos &&
                    message.find("(suite run test.yaml)") != std::string::npos
                ? 3
                : 4);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Issue 27 item 9: two `suite run`s on one folder deleted each other's episodes.
TEST(SuiteFolderLock, ASecondProcessIsRefusedNamingTheHolderUntilItIsReleased) {
  const fs::path dir = testing::uniqueTempPath("peacock_lock");
  {
    std::optional<SuiteFolderLock> lock;
    lock.emplace(dir, "suite run test.yaml", true);
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_TRUE(fs::exists(dir / "suite.lock"));
    EXPECT_EQ(exitOfAChildTakingTheLock(dir), 3);
    lock.reset();
    EXPECT_FALSE(fs::exists(dir / "suite.lock"));
    EXPECT_EQ(exitOfAChildTakingTheLock(dir), 0);
  }
  fs::remove_all(dir);
}

TEST(SuiteFolderLock, AMissingFolderIsLeftAloneWithoutCreateAndAFileIsRefused) {
  const fs::path dir = testing::uniqueTempPath("peacock_lock_missing");
  { const SuiteFolderLock lock(dir, "suite report", false); }
  EXPECT_FALSE(fs::exists(dir));
  std::ofstream(dir) << "a file\n";
  try {
    const SuiteFolderLock lock(dir, "suite run", true);
    ADD_FAILURE() << "locked a file";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "--out");
    EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos);
  }
  fs::remove(dir);
}

}  // namespace
}  // namespace peacock::bench
