#include "env/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "env/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::env {
namespace {

const std::filesystem::path kPaperMaze =
    std::filesystem::path(PEACOCK_SOURCE_DIR) / "env/scenarios/paper_maze.yaml";

// Writes a scenario beside the paper maze one (so its relative world path resolves) and
// removes it afterwards.
class ScenarioFile {
 public:
  explicit ScenarioFile(const std::string& text)
      : path_(testing::uniqueTempPath("peacock_scenario", ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~ScenarioFile() { std::filesystem::remove(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

const std::string kMinimal =
    "world: /tmp/none.world\n"
    "map_bounds: {min: [-45, -45, 0], max: [45, 45, 8]}\n"
    "goal_region: {min: [45, -15, 0], max: [60, 15, 8]}\n"
    "start: {position: [-37.5, -37.5, 0.5]}\n";

// The InputError message of loading text (with the minimal keys first), or "".
std::string errorOf(const std::string& extra) {
  const ScenarioFile file(kMinimal + extra);
  try {
    loadScenario(file.path());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, PaperMazeHasTable2Defaults) {
  const Scenario s = loadScenario(kPaperMaze);
  EXPECT_EQ(s.name, "paper_maze");
  EXPECT_EQ(s.world_file,
            std::filesystem::path(PEACOCK_SOURCE_DIR) / "env/worlds/peacock_maze.world");
  EXPECT_TRUE(std::filesystem::exists(s.world_file));
  EXPECT_EQ(s.map_bounds.min, Eigen::Vector3d(-45, -45, 0));
  EXPECT_EQ(s.map_bounds.max, Eigen::Vector3d(45, 45, 8));
  EXPECT_EQ(s.flight_volume.size(), 1u);
  EXPECT_EQ(s.start_position, Eigen::Vector3d(-37.5, -37.5, 0.5));
  EXPECT_EQ(s.takeoff_altitude, 2.0);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  EXPECT_EQ(s.camera.hfov_deg, 60.0);
  EXPECT_EQ(s.camera.vfov_deg, 45.0);
  EXPECT_EQ(s.camera.min_range, 0.11);
  EXPECT_EQ(s.camera.max_range, 15.0);
  EXPECT_EQ(s.map.resolution, 0.5);
  EXPECT_EQ(s.map.prob_hit, 0.65);
  EXPECT_EQ(s.map.prob_miss, 0.35);
  EXPECT_EQ(s.map.range_model, RangeModel::euclidean);
  EXPECT_EQ(s.max_speed, 5.0);
  EXPECT_EQ(s.max_acceleration, 10.0);
  EXPECT_TRUE(s.insideFlightVolume({-37.5, -37.5, 2}));
  EXPECT_FALSE(s.insideFlightVolume({50, 0, 2}));  // past the outer gap: outside the maze
  EXPECT_FALSE(s.insideFlightVolume({0, 0, 9}));
  EXPECT_FALSE(s.insideFlightVolume({0, 0, 0.5}));  // below the 1 m floor
  // The goal: the bay at the end of the maze path, behind w205 at x = -30.
  EXPECT_TRUE(s.goal_region.contains({-37.5, 37.5, 2}));
  EXPECT_FALSE(s.goal_region.contains({-29, 37.5, 2}));
}

TEST(Scenario, MinimalFileTakesDefaultsAndFlightVolumeIsTheMapBounds) {
  const ScenarioFile file(kMinimal);
  const Scenario s = loadScenario(file.path());
  EXPECT_EQ(s.flight_volume.size(), 1u);
  EXPECT_EQ(s.map.resolution, 0.5);
  EXPECT_EQ(s.vehicle_radius, 0.35);
}

TEST(Scenario, MissingFileIsAnInputError) {
  EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml"), InputError);
}

TEST(Scenario, UnknownKeyNamesLineAndField) {
  const std::string message = errorOf("map: {resolution: 0.5, resolutoin: 1}\n");
  EXPECT_NE(message.find(":5: field 'map.resolutoin': unknown key"), std::string::npos) << message;
  EXPECT_NE(errorOf("speed: 3\n").find(":5: field 'speed': unknown key"), std::string::npos);
}

TEST(Scenario, MapSearchDepthIsNotAScenarioKey) {
  // The planner's search_depth is the one that scores; a scenario key that changed nothing is
  // an unknown key rather than a silent no-op.
  const std::string message = errorOf("map: {search_depth: 10}\n");
  EXPECT_NE(message.find("field 'map.search_depth': unknown key"), std::string::npos) << message;
}

TEST(Scenario, RangeModelIsReadAndChecked) {
  const ScenarioFile file(kMinimal + "map: {range_model: depth}\n");
  EXPECT_EQ(loadScenario(file.path()).map.range_model, RangeModel::depth);
  const std::string message = errorOf("map: {range_model: radial}\n");
  EXPECT_NE(message.find("field 'map.range_model': expected euclidean or depth, got 'radial'"),
            std::string::npos)
      << message;
}

TEST(Scenario, WrongTypeNamesField) {
  EXPECT_NE(errorOf("time_limit: forever\n").find("field 'time_limit': expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("camera: {width: 64.5}\n").find("field 'camera.width': expected an integer"),
            std::string::npos);
}

TEST(Scenario, NonPositiveResolutionIsRejected) {
  const std::string message = errorOf("map:\n  resolution: 0\n");
  EXPECT_NE(message.find(":6: field 'map.resolution'"), std::string::npos) << message;
}

TEST(Scenario, NonPositiveMaxAccelerationIsRejected) {
  for (const char* value : {"0", "-3", ".inf"}) {
    const std::string message =
        errorOf(std::string("vehicle:\n  max_acceleration: ") + value + "\n");
    EXPECT_NE(message.find("field 'vehicle.max_acceleration'"), std::string::npos) << message;
  }
}

TEST(Scenario, StartJitterIsReadAndChecked) {
  const std::string head =
      "world: /tmp/none.world\n"
      "map_bounds: {min: [-45, -45, 0], max: [45, 45, 8]}\n"
      "goal_region: {min: [45, -15, 0], max: [60, 15, 8]}\n";
  const ScenarioFile good(head +
                          "start: {position: [0, 0, 0.5], jitter_position: 0.5, "
                          "jitter_yaw_deg: 90}\n");
  const Scenario s = loadScenario(good.path());
  EXPECT_EQ(s.start_jitter_position, 0.5);
  EXPECT_NEAR(s.start_jitter_yaw, std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(loadScenario(kPaperMaze).start_jitter_position, 0.0);  // the fixed start
  for (const std::string bad : {"jitter_position: -1", "jitter_yaw_deg: 200"}) {
    const ScenarioFile file(head + "start: {position: [0, 0, 0.5], " + bad + "}\n");
    try {
      loadScenario(file.path());
      FAIL() << "expected an InputError for " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "start." + bad.substr(0, bad.find(':')));
    }
  }
}

TEST(Scenario, FieldOfViewOf180IsRejected) {
  const std::string message = errorOf("camera:\n  hfov_deg: 180\n");
  EXPECT_NE(message.find(":6: field 'camera.hfov_deg'"), std::string::npos) << message;
}

TEST(Scenario, HitNotAboveMissIsRejected) {
  const std::string message = errorOf("map:\n  prob_hit: 0.3\n");
  EXPECT_NE(message.find(":6: field 'map.prob_hit'"), std::string::npos) << message;
}

TEST(Scenario, MinRangeNotBelowMaxRangeIsRejected) {
  const std::string message = errorOf("camera:\n  min_range: 20\n");
  EXPECT_NE(message.find("field 'camera.min_range'"), std::string::npos) << message;
}

TEST(Scenario, InvalidBoxAndMissingKeysAreRejected) {
  const ScenarioFile no_world("map_bounds: {min: [0, 0, 0], max: [1, 1, 1]}\n");
  try {
    loadScenario(no_world.path());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "world");
  }
  EXPECT_NE(
      errorOf("flight_volume: [{min: [0, 0, 0], max: [0, 1, 1]}]\n").find("flight_volume[0].max"),
      std::string::npos);
}

TEST(Scenario, VehicleValuesAreValidated) {
  EXPECT_NE(errorOf("vehicle: {mass: -1}\n").find("field 'vehicle.mass'"), std::string::npos);
  EXPECT_NE(errorOf("vehicle: {radius: 0}\n").find("field 'vehicle.radius'"), std::string::npos);
  EXPECT_NE(errorOf("controller: {kx: [1, 1, .nan]}\n").find("field 'controller.kx'"),
            std::string::npos);
}

TEST(Scenario, HoverPointOutsideFlightVolumeIsRejected) {
  EXPECT_NE(errorOf("takeoff_altitude: 20\n").find("field 'takeoff_altitude'"), std::string::npos);
}

}  // namespace
}  // namespace peacock::env

namespace peacock::env {
namespace {

TEST(ScenarioSensor, CameraIsTheDefaultAndLidarIsReadAndChecked) {
  EXPECT_EQ(loadScenario(kPaperMaze).sensor, SensorKind::camera);
  const ScenarioFile file(kMinimal + "sensor: lidar\nlidar: {beams: 8, max_range: 12}\n");
  const Scenario s = loadScenario(file.path());
  EXPECT_EQ(s.sensor, SensorKind::lidar);
  EXPECT_EQ(s.lidar.beams, 8);
  EXPECT_EQ(s.lidar.max_range, 12.0);
  EXPECT_EQ(s.sensorRateHz(), s.lidar.rate_hz);
  EXPECT_NE(
      errorOf("sensor: sonar\n").find("field 'sensor': expected camera or lidar, got 'sonar'"),
      std::string::npos);
  EXPECT_NE(errorOf("lidar: {beams: 0}\n").find("field 'lidar.beams'"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {max_range: 0}\n").find("field 'lidar.max_range'"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {bemas: 4}\n").find("field 'lidar.bemas': unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("sensor: lidar\nmap: {range_model: depth}\n")
                .find("field 'sensor': a lidar has no optical axis"),
            std::string::npos);
}

TEST(ScenarioSensor, PaperMazeMbpIsTheMazeWithA20mLidarAt2p5) {
  const Scenario s =
      loadScenario(std::filesystem::path(PEACOCK_SOURCE_DIR) / "env/scenarios/paper_maze_mbp.yaml");
  const Scenario maze = loadScenario(kPaperMaze);
  EXPECT_EQ(s.sensor, SensorKind::lidar);
  EXPECT_EQ(s.lidar.max_range, 20.0);
  EXPECT_EQ(s.lidar.beams, 16);
  EXPECT_EQ(s.map.max_range, 20.0);
  EXPECT_EQ(s.max_speed, 2.5);
  EXPECT_EQ(s.world_file, maze.world_file);
  EXPECT_EQ(s.goal_region.min, maze.goal_region.min);
  EXPECT_EQ(s.start_position, maze.start_position);
}

}  // namespace
}  // namespace peacock::env
