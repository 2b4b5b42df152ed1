#include "bench/episode_files.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace peacock::bench
