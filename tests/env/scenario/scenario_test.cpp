#include "env/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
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

// Issue 27 item 3: a 12 MB scenario of 300,000 flight_volume boxes took 1.7 GB and 22 s.
TEST(Scenario, FlightVolumeBoxesAndTheFileSizeAreBounded) {
  std::string boxes = "flight_volume:\n";
  for (int i = 0; i < 1001; ++i) boxes += "  - {min: [-45, -45, 1], max: [45, 45, 7]}\n";
  EXPECT_NE(errorOf(boxes).find("field 'flight_volume': expected at most 1000 boxes, got 1001"),
            std::string::npos)
      << errorOf(boxes);
  const std::string padding = "# " + std::string(1 << 20, 'x') + "\n";
  EXPECT_NE(errorOf(padding).find("expected a YAML file of at most 1 MiB"), std::string::npos);
}

// Issue 27 item 12: messages that named the wrong thing.
TEST(Scenario, DeepYamlAndAStartBesideTheFlightVolumeAreNamedAsSuch) {
  const std::string deep =
      errorOf("extra: " + std::string(3000, '[') + std::string(3000, ']') + "\n");
  EXPECT_NE(deep.find("expected YAML nested less deeply"), std::string::npos) << deep;
  const std::string beside =
      errorOf("flight_volume:\n  - {min: [-45, -45, 1], max: [-40, 45, 7]}\n");
  EXPECT_NE(beside.find(":4: field 'start.position': the start (x, y) lies outside every "
                        "flight_volume box"),
            std::string::npos)
      << beside;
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

TEST(Scenario, SurfaceOffsetIsReadAndChecked) {
  EXPECT_EQ(loadScenario(kPaperMaze).map.surface_offset, 0.0);  // OctoMap's own insertion
  const ScenarioFile file(kMinimal + "map: {surface_offset: 0.001}\n");
  EXPECT_EQ(loadScenario(file.path()).map.surface_offset, 0.001);
  const std::string message = errorOf("map: {surface_offset: 0.3}\n");
  EXPECT_NE(message.find("field 'map.surface_offset': expected a number in [0, resolution / 2"),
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
  for (const char* bad : {"0", "-0.5", "3.2", ".nan"}) {
    EXPECT_NE(errorOf(std::string("controller: {max_yaw_error: ") + bad + "}\n")
                  .find("field 'controller.max_yaw_error'"),
              std::string::npos)
        << bad;
  }
  const ScenarioFile file(kMinimal + "controller: {max_yaw_error: 0.5}\n");
  EXPECT_EQ(loadScenario(file.path()).controller.max_yaw_error, 0.5);
}

TEST(Scenario, HoverPointOutsideFlightVolumeIsRejected) {
  EXPECT_NE(errorOf("takeoff_altitude: 20\n").find("field 'takeoff_altitude'"), std::string::npos);
}

// Issue 14: sizes that drive memory or time are refused with the file, the field and the
// limit, before anything is allocated (these used to end in std::bad_alloc, a hang or an
// Embree assertion).
// The InputError message of the minimal scenario with other map bounds (the flight volume
// stays the maze's), or "".
std::string errorWithMapBounds(const std::string& bounds, const std::string& extra) {
  std::string text = kMinimal;
  const std::string maze_bounds = "{min: [-45, -45, 0], max: [45, 45, 8]}";
  text.replace(text.find(maze_bounds), maze_bounds.size(), bounds);
  const ScenarioFile file(text + "flight_volume: [" + maze_bounds + "]\n" + extra);
  try {
    loadScenario(file.path());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLimits, MapCellsBeyondTheLimitNameTheResolution) {
  const std::string fine = errorOf("map: {resolution: 1.0e-9}\n");
  EXPECT_NE(fine.find(".yaml:"), std::string::npos) << fine;
  EXPECT_NE(fine.find("field 'map.resolution'"), std::string::npos) << fine;
  EXPECT_NE(fine.find("2^30"), std::string::npos) << fine;
  const std::string huge =
      errorWithMapBounds("{min: [-1e300, -1e300, 0], max: [1e300, 1e300, 8]}", "");
  EXPECT_NE(huge.find("field 'map.resolution'"), std::string::npos) << huge;
  EXPECT_NE(huge.find("map_bounds ("), std::string::npos) << huge;
}

TEST(ScenarioLimits, MapBoundsBeyondOctomapRangeAreRefused) {
  // 1 m cells over 40 km: few enough cells, but OctoMap only addresses +-32768 cells.
  const std::string message =
      errorWithMapBounds("{min: [-40000, 0, 0], max: [-39990, 10, 8]}", "map: {resolution: 1.0}\n");
  EXPECT_NE(message.find("field 'map_bounds'"), std::string::npos) << message;
  EXPECT_EQ(
      errorWithMapBounds("{min: [-30000, 0, 0], max: [-29990, 10, 8]}", "map: {resolution: 1.0}\n"),
      "");
}

TEST(ScenarioLimits, ResolutionLargerThanTheBoundsIsBlamedOnMapResolutionInTheFile) {
  const std::string message = errorOf("map: {resolution: 20}\n");
  EXPECT_NE(message.find(".yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("field 'map.resolution'"), std::string::npos) << message;
  EXPECT_EQ(message.find("<input>"), std::string::npos) << message;
}

TEST(ScenarioLimits, TinyPhysicsStepIsRefused) {
  const std::string message = errorOf("vehicle: {physics_step: 1.0e-9}\n");
  EXPECT_NE(message.find("field 'vehicle.physics_step'"), std::string::npos) << message;
  EXPECT_NE(message.find("at least 1e-05"), std::string::npos) << message;
}

TEST(ScenarioLimits, UnstablePhysicsStepIsAVehicleFieldOfTheFile) {
  const std::string message = errorOf("vehicle: {physics_step: 0.5}\n");
  EXPECT_NE(message.find(".yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("field 'vehicle.physics_step'"), std::string::npos) << message;
  EXPECT_NE(message.find("RK4"), std::string::npos) << message;
}

TEST(ScenarioLimits, ExtremeGainIsBlamedOnTheGainNotThePhysicsStep) {
  const std::string message = errorOf("controller: {kx: [1e9, 1e9, 1e9]}\n");
  EXPECT_NE(message.find("field 'controller.kx'"), std::string::npos) << message;
  EXPECT_EQ(message.find("physics_step'"), std::string::npos) << message;
}

TEST(ScenarioLimits, TakeoffLongerThanTheTimeLimitIsRefused) {
  // A map 2 km tall, so the climb to 1000 m is inside map_bounds and only its length binds.
  const ScenarioFile tall(
      "world: /tmp/none.world\nmap_bounds: {min: [-45, -45, 0], max: [45, 45, 2000]}\n"
      "goal_region: {min: [45, -15, 0], max: [60, 15, 8]}\nstart: {position: [-37.5, -37.5, 0.5]}\n"
      "takeoff_altitude: 1000\ntime_limit: 1\n");
  std::string message;
  try {
    loadScenario(tall.path());
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("field 'takeoff_altitude'"), std::string::npos) << message;
  EXPECT_NE(message.find("take-off climb"), std::string::npos) << message;
  // A short episode still takes off to the usual 2 m (3.3 s of climb).
  EXPECT_EQ(errorOf("time_limit: 1\n"), "");
}

// Issue 27 item 17: finite but absurd values were accepted (max_speed 1e308 flew an episode,
// takeoff_altitude 1e308 ended in an internal trajectory error, reference_time 1e308 printed
// 309 digits).
TEST(ScenarioLimits, AbsurdButFiniteValuesAreRefusedWithTheLimit) {
  EXPECT_NE(errorOf("vehicle: {max_speed: 1e308}\n")
                .find("field 'vehicle.max_speed': expected a "
                      "number in (0, 100] m/s, got 1e+308"),
            std::string::npos);
  EXPECT_NE(errorOf("vehicle: {radius: 1e9}\n").find("field 'vehicle.radius'"), std::string::npos);
  EXPECT_NE(errorOf("vehicle: {max_acceleration: 1e5}\n").find("field 'vehicle.max_acceleration'"),
            std::string::npos);
  EXPECT_NE(errorOf("vehicle: {max_yaw_rate_deg: 1e9}\n").find("field 'vehicle.max_yaw_rate_deg'"),
            std::string::npos);
  EXPECT_NE(errorOf("takeoff_altitude: 1e308\n")
                .find("field 'takeoff_altitude': expected at most the top of map_bounds (8 m)"),
            std::string::npos);
  EXPECT_NE(errorOf("reference_time: 1e308\n").find("got 1e+308"), std::string::npos);
  EXPECT_NE(errorOf("camera: {rate_hz: 1e308}\n").find("got 1e+308"), std::string::npos);
}

TEST(ScenarioLimits, TimeLimitAndStepCountAreBounded) {
  EXPECT_NE(errorOf("time_limit: 1e6\n").find("field 'time_limit'"), std::string::npos);
  const std::string steps = errorOf("time_limit: 80000\nvehicle: {physics_step: 0.0001}\n");
  EXPECT_NE(steps.find("field 'vehicle.physics_step'"), std::string::npos) << steps;
  EXPECT_NE(steps.find("1e8"), std::string::npos) << steps;
}

TEST(ScenarioLimits, CameraMountFarFromTheBodyIsRefused) {
  for (const char* offset : {"1e20", "1e6", "11"}) {
    const std::string message =
        errorOf(std::string("camera: {mount_translation: [") + offset + ", 0, 0]}\n");
    EXPECT_NE(message.find("field 'camera.mount_translation'"), std::string::npos) << message;
  }
  EXPECT_EQ(errorOf("camera: {mount_translation: [0.2, 0, 0.1]}\n"), "");
}

TEST(ScenarioLimits, AbsurdCameraSizesAreRefused) {
  EXPECT_NE(errorOf("camera: {width: 100000, height: 480}\n").find("field 'camera.width'"),
            std::string::npos);
  // 16000 x 16000 at stride 1 and 10 Hz: 2.56e9 rays per second.
  const std::string rays = errorOf("camera: {width: 16000, height: 16000, pixel_stride: 1}\n");
  EXPECT_NE(rays.find("rays per second"), std::string::npos) << rays;
  EXPECT_NE(errorOf("camera: {rate_hz: 1e6}\n").find("field 'camera.rate_hz'"), std::string::npos);
  // Full resolution of the paper's camera is fine.
  EXPECT_EQ(errorOf("camera: {pixel_stride: 1}\n"), "");
}

TEST(ScenarioLimits, EmptyPathIsAnInputError) { EXPECT_THROW(loadScenario(""), InputError); }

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
