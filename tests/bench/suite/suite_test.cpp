#include "bench/suite/suite.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/sim/waypoint_path.hpp"
#include "env/core/input_error.hpp"
#include "planners/scripted_planner.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

TEST(Suite, RunsEveryModeAndSeedAndWritesTheTables) {
  const testing::TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.start_jitter_position = 0.5;
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  const env::Trajectory path = waypointTrajectory({{0, 0, 2}, {3, -3, 2}}, 2.0);
  SuiteSpec spec;
  spec.modes = {env::VehicleMode::kinematic, env::VehicleMode::dynamic};
  spec.seeds = {4, 5};
  int made = 0;
  spec.make_planner = [&] {
    ++made;
    return std::make_unique<planners::ScriptedPlanner>(path);
  };
  const std::filesystem::path out = file.dir() / "suite";
  const auto records = runSuite(world, spec, out);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(made, 5);  // one to check the setup, then a fresh planner per episode
  EXPECT_EQ(records[0].mode, "kinematic");
  EXPECT_EQ(records[0].seed, 4u);
  EXPECT_EQ(records[3].mode, "dynamic");
  EXPECT_EQ(records[3].seed, 5u);
  EXPECT_NE(records[0].start_position, records[1].start_position);  // the seeds' jitter
  EXPECT_TRUE(std::filesystem::exists(out / "kinematic" / "seed_4" / "episode.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "dynamic" / "seed_5" / "map.bt"));
  std::ifstream md(out / "suite.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("| scripted, kinematic | 2 |"), std::string::npos) << text.str();
  EXPECT_TRUE(std::filesystem::exists(out / "suite.csv"));
}

TEST(Suite, ABadSeedFailsBeforeAnyFlight) {
  const testing::TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.start_position.x() = 9.0;  // 0.6 m from the wall at x = 9.6
  scenario.start_jitter_position = 1.5;
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  SuiteSpec spec;
  spec.modes = {env::VehicleMode::kinematic};
  for (std::uint64_t seed = 0; seed < 8; ++seed) spec.seeds.push_back(seed);
  spec.make_planner = [] {
    return std::make_unique<planners::ScriptedPlanner>(
        waypointTrajectory({{9, 0, 2}, {8, 0, 2}}, 1.0));
  };
  const std::filesystem::path out = file.dir() / "suite";
  EXPECT_THROW(runSuite(world, spec, out), env::InputError);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace peacock::bench
