#include "bench/sim/episode_files.hpp"

#include <gtest/gtest.h>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

#include <fstream>
#include <sstream>

namespace peacock::bench {
namespace {

TEST(EpisodeFiles, TraceCsvHasHeaderAndRows) {
  TraceSample s;
  s.time_s = 0.5;
  s.position = {1, 2, 3};
  s.velocity = {0.5, 0, 0};
  s.yaw = 0.25;
  s.reference_position = {1, 2, 3.5};
  EXPECT_EQ(traceCsv({s}),
            "time_s,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z\n0.5,1,2,3,0.5,0,0,0.25,1,2,3.5\n");
}

TEST(EpisodeFiles, WritesAllFiveFilesAndNoTemporaries) {
  EpisodeOutput output;
  output.record.status = "goal_reached";
  output.map = std::make_unique<env::OccupancyMap>(env::MapParams{});
  const auto dir = testing::uniqueTempPath("peacock_episode_files_test");
  std::filesystem::remove_all(dir);
  writeEpisodeFiles(dir, output);
  for (const char* name : {"episode.json", "timing.json", "volume.csv", "trace.csv", "map.bt"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 5u);
  std::ifstream json(dir / "episode.json");
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"status\": \"goal_reached\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Issue 14: with DIR/trace.csv/ a folder, run wrote three of its five files, then failed.
TEST(EpisodeFiles, AFolderInTheWayIsFoundBeforeFlightAndNothingIsWritten) {
  const auto dir = testing::uniqueTempPath("peacock_episode_files_test");
  std::filesystem::create_directories(dir / "trace.csv");
  try {
    checkEpisodeFolder(dir, "--out");
    ADD_FAILURE() << "accepted a folder named trace.csv";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "--out");
    EXPECT_NE(e.message().find("trace.csv' exists and is not a file"), std::string::npos);
  }
  // Were it written anyway, the renames fail after every file is staged: none appears.
  EpisodeOutput output;
  output.map = std::make_unique<env::OccupancyMap>(env::MapParams{});
  std::filesystem::create_directories(dir / "trace.csv" / "inside");
  EXPECT_ANY_THROW(writeEpisodeFiles(dir, output));
  EXPECT_FALSE(std::filesystem::exists(dir / "episode.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "timing.json"));
  std::filesystem::remove_all(dir);
}

TEST(EpisodeFiles, OutputFolderChecks) {
  const auto dir = testing::uniqueTempPath("peacock_episode_files_test");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const auto fieldOf = [](const std::filesystem::path& out) -> std::string {
    try {
      checkEpisodeFolder(out, "--out");
    } catch (const env::InputError& e) {
      return e.field() + ": " + e.message();
    }
    return "";
  };
  EXPECT_NE(fieldOf("").find("empty path"), std::string::npos);
  EXPECT_NE(fieldOf(dir / "file").find("is not a folder"), std::string::npos);
  EXPECT_NE(fieldOf(dir / "file" / "below").find("is not a folder"), std::string::npos);
  EXPECT_NE(fieldOf(dir / std::string(300, 'x')).find("255 bytes"), std::string::npos);
  EXPECT_EQ(fieldOf(dir / "new" / "deeper"), "");
  EXPECT_EQ(fieldOf(dir), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace peacock::bench
