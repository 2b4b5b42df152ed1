#include "bench/sim/simulated_world.hpp"

#include <gtest/gtest.h>

#include <string>

#include "env/core/input_error.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::TempScenario;

TEST(SimulatedWorld, LoadsShapesAndTrueFreeVolume) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EXPECT_EQ(world.world.shapes.size(), 2u);
  // Bounds 20 x 20 x 8 m; the wall occupies x in [9.6, 10.4] (0.8 x 20 x 8 inside the
  // bounds) and the ground the bottom 0.05 m. At 0.5 m cells the wall covers the two cell
  // columns whose centres are 9.75 and 10.25, and the ground no cell centre.
  EXPECT_DOUBLE_EQ(world.true_free_volume_m3, 20.0 * 20.0 * 8.0 - 1.0 * 20.0 * 8.0);
}

TEST(SimulatedWorld, ConnectedFreeVolumeLeavesOutSpaceBehindWalls) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EXPECT_NE(world.flight_reach, nullptr);
  // The 40 m wall cuts the bounds in two; the start side has cell centres x = -4.75 .. 9.25
  // (29 columns) of 40 x 16 cells of 0.125 m^3, the far side (9 columns) is not connected.
  EXPECT_DOUBLE_EQ(world.connected_free_volume_m3, 29 * 40 * 16 * 0.125);
  // Plus the wall's near cell column (centre x = 9.75), which bounds it.
  EXPECT_DOUBLE_EQ(world.observable_volume_m3, 30 * 40 * 16 * 0.125);
}

TEST(SimulatedWorld, GoalBehindAWallIsAnInputError) {
  const TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.goal_region.min = {11, -5, 0};
  scenario.goal_region.max = {15, 5, 8};
  try {
    loadSimulatedWorld(scenario);
    FAIL() << "expected an InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "goal_region");
    EXPECT_EQ(e.file(), scenario.file);
    EXPECT_NE(std::string(e.what()).find("reached"), std::string::npos) << e.what();
  }
  // A flight volume that stops short of the goal also makes it unreachable.
  scenario = env::loadScenario(file.path());
  env::Aabb low;
  low.min = {-5, -10, 1};
  low.max = {9, 5, 8};
  scenario.flight_volume = {low};
  EXPECT_THROW(loadSimulatedWorld(scenario), env::InputError);
}

TEST(SimulatedWorld, PaperMazeGoalIsTheEndOfTheMazePathNotTheOuterGap) {
  // The gap in the outer wall at x = 45 opens only onto the middle hall, which the wall w14
  // at x = -30 closes off from the maze path: a goal past that gap cannot be reached.
  env::Scenario scenario =
      env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios/paper_maze.yaml");
  const SimulatedWorld maze = loadSimulatedWorld(scenario);
  EXPECT_NE(maze.flight_reach, nullptr);
  // The middle hall (75 x 30 x 8 m less its walls) is not part of the connected free volume.
  EXPECT_LT(maze.connected_free_volume_m3, maze.true_free_volume_m3 - 17000.0);
  EXPECT_GT(maze.connected_free_volume_m3, 40000.0);

  env::Aabb corridor;
  corridor.min = {45, -15, 1};
  corridor.max = {60, 15, 8};
  scenario.flight_volume.push_back(corridor);
  scenario.goal_region = corridor;
  try {
    loadSimulatedWorld(scenario);
    FAIL() << "expected the outer gap to be unreachable";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "goal_region");
  }
}

TEST(SimulatedWorld, StartInsideAnObstacleIsAnInputError) {
  const TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.start_position = {10, 0, 0.5};
  try {
    loadSimulatedWorld(scenario);
    FAIL() << "expected an InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "start.position");
    EXPECT_NE(std::string(e.what()).find("wall"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace peacock::bench
