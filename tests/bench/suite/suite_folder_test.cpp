#include "bench/suite/suite_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

namespace fs = std::filesystem;

class SuiteFolder : public ::testing::Test {
 protected:
  SuiteFolder() : dir_(testing::uniqueTempPath("peacock_suite_folder")) {
    fs::create_directories(dir_ / "episodes" / "e1");
    fs::create_directories(dir_ / "plots");
    for (const char* name :
         {"suite_name.txt", "suite.yaml", "table.md", "table.csv", "episodes.csv", "timing.md",
          "build.txt", "episode_ids.txt", "ompl_benchmark.maze.kinematic.log", "notes.txt",
          "my_suite.yaml", "ompl_benchmark.txt"})
      std::ofstream(dir_ / name) << "x\n";
  }
  ~SuiteFolder() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SuiteFolder, OnlyWhatASuiteWritesIsOwned) {
  EXPECT_TRUE(isSuiteOwnedName("episodes"));
  EXPECT_TRUE(isSuiteOwnedName("ompl_benchmark.l_corridor.dynamic.log"));
  EXPECT_FALSE(isSuiteOwnedName("ompl_benchmark.txt"));
  EXPECT_FALSE(isSuiteOwnedName("notes.txt"));
  EXPECT_FALSE(isSuiteOwnedName("suite.yaml.bak"));
  EXPECT_EQ(foreignEntries(dir_),
            (std::vector<std::string>{"my_suite.yaml", "notes.txt", "ompl_benchmark.txt"}));
  EXPECT_TRUE(foreignEntries(dir_ / "no_such").empty());
}

// Issue 27 item 4: --overwrite deleted everything in --out, the suite file and notes.txt too.
TEST_F(SuiteFolder, RemovingKeepsTheUsersFilesAndTheSuiteFile) {
  EXPECT_EQ(removeSuiteOwnedEntries(dir_, dir_ / "suite.yaml"), 10u);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir_))
    left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"my_suite.yaml", "notes.txt", "ompl_benchmark.txt",
                                            "suite.yaml"}));
}

TEST_F(SuiteFolder, EpisodeIdsRoundTripAndBadLinesAreNamed) {
  writeEpisodeIds(dir_, {"a__peacock__kinematic__seed0", "b"});
  EXPECT_EQ(readEpisodeIds(dir_), (std::set<std::string>{"a__peacock__kinematic__seed0", "b"}));
  EXPECT_TRUE(readEpisodeIds(dir_ / "episodes").empty());  // none written: every folder counts
  std::ofstream(dir_ / "episode_ids.txt") << "a\n../b\n";
  try {
    readEpisodeIds(dir_);
    ADD_FAILURE() << "read a path as an id";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "episode id");
  }
  std::ofstream(dir_ / "episode_ids.txt") << "";
  EXPECT_THROW(readEpisodeIds(dir_), env::InputError);
}

}  // namespace
}  // namespace peacock::bench
