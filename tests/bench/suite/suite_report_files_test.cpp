#include "bench/suite/suite_report_files.hpp"

#include <gtest/gtest.h>

#include "tests/skip_unless_ci.hpp"

#include <fstream>
#include <sstream>

#include "bench/sim/episode_files.hpp"
#include "bench/sim/episode_runner.hpp"
#include "env/core/input_error.hpp"
#include "env/trajectory/waypoint_path.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/report/suite_episode.hpp"
#include "planners/scripted_planner.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

// Two scripted episodes written as a suite would (episode files + suite_episode.json).
void writeEpisodes(const testing::TempScenario& file, const std::filesystem::path& dir) {
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.time_limit = 3.0;
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  for (const std::uint64_t seed : {0, 1}) {
    planners::ScriptedPlanner planner(env::waypointTrajectory({{0, 0, 2}, {3, -3, 2}}, 2.0));
    EpisodeOptions options;
    options.seed = seed;
    const EpisodeOutput output = runEpisode(world, planner, options);
    const auto episode = dir / "episodes" / ("ep" + std::to_string(seed));
    writeEpisodeFiles(episode, output);
    metrics::writeFileAtomically(
        episode / "suite_episode.json",
        metrics::suiteEpisodeMetaJson(
            {"rep", "h", "wall_test", "scripted", "scripted", "", "kinematic", seed}));
  }
}

TEST(SuiteReportFiles, WritesTablesOmplLogsAndBuildInfoFromTheFolders) {
  const testing::TempScenario file;
  const auto dir = file.dir() / "suite";
  writeEpisodes(file, dir);
  std::ostringstream out, err;
  EXPECT_EQ(writeSuiteReport(dir, false, out, err), 2u);
  EXPECT_EQ(err.str(), "");
  for (const char* name : {"table.md", "table.csv", "timing.md", "build.txt",
                           "ompl_benchmark.wall_test.kinematic.log"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  std::ifstream md(dir / "table.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_EQ(text.str().rfind("# Suite rep\n\n2 episodes", 0), 0u) << text.str();
  EXPECT_NE(text.str().find("| wall_test | scripted | - | kinematic | 2 |"), std::string::npos);
}

// Issue 14 item 3: a corrupt episode folder is refused by name, not left out of the averages.
TEST(SuiteReportFiles, ACorruptEpisodeRefusesTheReportAndWritesNothing) {
  const testing::TempScenario file;
  const auto dir = file.dir() / "suite";
  writeEpisodes(file, dir);
  std::ofstream(dir / "episodes" / "ep1" / "timing.json", std::ios::trunc) << "{\"wall_time_s\": ";
  std::ostringstream out, err;
  EXPECT_THROW(writeSuiteReport(dir, false, out, err), env::InputError);
  EXPECT_NE(err.str().find("ep1/timing.json"), std::string::npos) << err.str();
  EXPECT_FALSE(std::filesystem::exists(dir / "table.md"));
}

TEST(SuiteReportFiles, ACorruptMapIsRefusedBeforeAnythingIsWritten) {
  const testing::TempScenario file;
  const auto dir = file.dir() / "suite";
  writeEpisodes(file, dir);
  for (const char* episode : {"ep0", "ep1"}) {
    const auto map = dir / "episodes" / episode / "map.bt";
    std::stringstream bytes;
    bytes << std::ifstream(map, std::ios::binary).rdbuf();
    std::ofstream(map, std::ios::binary | std::ios::trunc)
        << bytes.str().substr(0, bytes.str().size() - 1);  // truncated
  }
  std::ostringstream out, err;
  try {
    writeSuiteReport(dir, true, out, err);
    ADD_FAILURE() << "the report was written over a truncated map.bt";
  } catch (const env::InputError& e) {
    EXPECT_NE(e.file().find("map.bt"), std::string::npos) << e.what();
    EXPECT_EQ(e.field(), "data");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "table.md"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots"));
}

TEST(SuiteReportFiles, PlotsEveryFigureWhenMatplotlibIsInstalled) {
  if (plottingPython().empty()) PEACOCK_SKIP_UNLESS_CI("python3-matplotlib not installed");
  const testing::TempScenario file;
  const auto dir = file.dir() / "suite";
  writeEpisodes(file, dir);
  std::ostringstream out, err;
  ASSERT_EQ(writeSuiteReport(dir, true, out, err), 2u);
  EXPECT_EQ(err.str(), "");
  for (const char* name : {"volume_vs_time", "map_wall_test_kinematic", "planning_cpu", "outcomes"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_TRUE(std::filesystem::exists(dir / "plots" / (std::string(name) + ext)))
          << name << ext;
  std::ifstream index(dir / "plots" / "data" / "median_episodes.csv");
  std::stringstream text;
  text << index.rdbuf();
  EXPECT_NE(text.str().find("wall_test,scripted,,kinematic,0,"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace peacock::bench
