#include "bench/sim/planner_context.hpp"

#include <gtest/gtest.h>

#include <string>

#include "env/core/input_error.hpp"
#include "planners/peacock/peacock_planner.hpp"

namespace peacock::bench {
namespace {

TEST(PlannerContext, CarriesTheScenarioLimitsAndBounds) {
  const env::Scenario maze =
      env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios/paper_maze.yaml");
  const planners::PlannerContext c = plannerContext(maze, 77);
  EXPECT_EQ(c.map_bounds.min, maze.map_bounds.min);
  EXPECT_EQ(c.map_bounds.max, maze.map_bounds.max);
  ASSERT_EQ(c.flight_volume.size(), maze.flight_volume.size());
  EXPECT_EQ(c.flight_volume[0].min, maze.flight_volume[0].min);
  EXPECT_EQ(c.goal_region.max, maze.goal_region.max);
  EXPECT_EQ(c.vehicle_radius, 0.35);
  EXPECT_EQ(c.max_speed, 5.0);
  EXPECT_EQ(c.max_acceleration, 10.0);
  EXPECT_EQ(c.map_resolution, 0.5);
  EXPECT_EQ(c.seed, 77u);
  EXPECT_EQ(c.max_yaw_rate, maze.yaw.max_yaw_rate);
  EXPECT_EQ(c.camera.hfov_deg, 60.0);  // the sensor model for visibility gains
  EXPECT_EQ(c.camera.vfov_deg, 45.0);
  EXPECT_EQ(c.camera.max_range, 15.0);
  EXPECT_EQ(c.sensor, env::SensorKind::camera);
}

TEST(PlannerContext, CarriesTheScenarioSensorAndLidar) {
  const env::Scenario mbp =
      env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios/paper_maze_mbp.yaml");
  const planners::PlannerContext c = plannerContext(mbp, 1);
  EXPECT_EQ(c.sensor, env::SensorKind::lidar);
  EXPECT_EQ(c.lidar.max_range, 20.0);
  EXPECT_EQ(c.lidar.beams, 16);
  EXPECT_EQ(c.lidar.azimuth_step_deg, mbp.lidar.azimuth_step_deg);
  EXPECT_EQ(c.max_speed, 2.5);
}

// Issue 14: a planner's setup cannot know the parameter file; its errors named "<input>".
TEST(PlannerContext, SetupErrorsNameTheParameterFile) {
  const env::Scenario maze =
      env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios/paper_maze.yaml");
  planners::PeacockParams fast;
  fast.speed = 2.0 * maze.max_speed;
  planners::PeacockPlanner planner(fast);
  try {
    checkPlannerSetup(planner, maze, "params.yaml");
    ADD_FAILURE() << "a speed above vehicle.max_speed was accepted";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), "params.yaml");
    EXPECT_EQ(e.field(), "speed");
  }
  planners::PeacockPlanner fine{planners::PeacockParams{}};
  EXPECT_NO_THROW(checkPlannerSetup(fine, maze, "params.yaml"));
}

}  // namespace
}  // namespace peacock::bench
