#include "metrics/io/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "env/scenario/scenario_keys.hpp"
#include "tests/bench/test_scenarios.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::metrics {
namespace {

// Every key the scenario file has, each away from its default (sections' keys must all be
// here: KeysOfEverySectionAreSetAwayFromTheirDefaults checks it). The LiDAR maps, so the
// range model stays euclidean; DepthRangeModelIsRecorded covers the other value.
std::string everyKey(const std::string& world) {
  return "name: every_key\n"
         "world: " +
         world +
         "\n"
         "model_paths: [models_a, /abs/models_b]\n"
         "map_bounds: {min: [-5, -10, 0], max: [15, 10, 8]}\n"
         "flight_volume: [{min: [-5, -10, 0], max: [15, 10, 6]}, {min: [0, 0, 0], max: [1, 1, "
         "7]}]\n"
         "goal_region: {min: [-5, 8, 0], max: [15, 10, 8]}\n"
         "start: {position: [0.25, -0.5, 0.5], yaw_deg: 30, jitter_position: 0.75, "
         "jitter_yaw_deg: 12}\n"
         "takeoff_altitude: 2.5\n"
         "time_limit: 321\n"
         "reference_time: 99.5\n"
         "planning_latency: {mode: fixed, fixed_s: {peacock: 0.01, rrt: 0.05}}\n"
         "vehicle: {radius: 0.3, max_speed: 4.5, max_acceleration: 9, max_yaw_rate_deg: 170,\n"
         "  mass: 1.6, inertia: [0.03, 0.031, 0.056], gravity: 9.8, min_thrust: 0.1,\n"
         "  max_thrust: 30, max_torque: [2.1, 2.2, 0.35], motor_time_constant: 0.01,\n"
         "  physics_step: 0.0025}\n"
         "controller: {kx: [13, 13.1, 13.2], kv: [8, 8.05, 8.2], kR: [7.4, 7.5, 1.9],\n"
         "  kOmega: [0.83, 0.84, 0.6], max_yaw_error: 0.7}\n"
         "sensor: lidar\n"
         "camera: {width: 320, height: 240, hfov_deg: 70, vfov_deg: 50, min_range: 0.2,\n"
         "  max_range: 12, rate_hz: 15, pixel_stride: 2, noise_stddev: 0.01,\n"
         "  free_ray_margin: 1.5, mount_translation: [0.1, 0, 0.05]}\n"
         "lidar: {beams: 8, min_elevation_deg: -10, max_elevation_deg: 12,\n"
         "  azimuth_step_deg: 0.5, min_range: 0.5, max_range: 18, rate_hz: 5,\n"
         "  free_ray_margin: 1.2, mount_translation: [0, 0, 0.1]}\n"
         "map: {resolution: 0.4, prob_hit: 0.7, prob_miss: 0.4, clamping_min: 0.12,\n"
         "  clamping_max: 0.97, occupancy_threshold: 0.55, max_range: 14,\n"
         "  surface_offset: 0.1, range_model: euclidean}\n";
}

// "section.key" -> the value as shortest round-trip text, for every key of the key lists.
struct KeyValues {
  std::string section;
  std::map<std::string, std::string>* out;
  static std::string text(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
  void operator()(const char* key, double v, const char* /*doc*/) {
    (*out)[section + "." + key] = text(v);
  }
  void operator()(const char* key, int v, const char* /*doc*/) {
    (*out)[section + "." + key] = std::to_string(v);
  }
  void operator()(const char* key, const Eigen::Vector3d& v, const char* /*doc*/) {
    (*out)[section + "." + key] = text(v.x()) + "," + text(v.y()) + "," + text(v.z());
  }
  void operator()(const char* key, env::Degrees d, const char* doc) {
    (*this)(key, d.radians, doc);
  }
  void operator()(const char* key, env::RangeModel m, const char* /*doc*/) {
    (*out)[section + "." + key] = env::toString(m);
  }
};

std::map<std::string, std::string> sectionValues(env::Scenario s) {
  std::map<std::string, std::string> values;
  env::vehicleKeys(s, KeyValues{"vehicle", &values});
  env::controllerKeys(s.controller, KeyValues{"controller", &values});
  env::cameraKeys(s.camera, KeyValues{"camera", &values});
  env::lidarKeys(s.lidar, KeyValues{"lidar", &values});
  env::mapKeys(s.map, KeyValues{"map", &values});
  return values;
}

class ScenarioYamlRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = peacock::testing::uniqueTempPath("scenario_yaml_test");
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  env::Scenario load(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return env::loadScenario(dir_ / name);
  }
  std::string world() const { return (bench::testing::testDataDir() / "wall.world").string(); }
  std::filesystem::path dir_;
};

TEST_F(ScenarioYamlRoundTrip, KeysOfEverySectionAreSetAwayFromTheirDefaults) {
  const auto given = sectionValues(load("every.yaml", everyKey(world())));
  const auto defaults = sectionValues(env::Scenario{});
  ASSERT_EQ(given.size(), defaults.size());
  for (const auto& [key, value] : given) {
    if (key == "map.range_model") continue;  // a LiDAR needs the default (see everyKey)
    EXPECT_NE(value, defaults.at(key)) << key << " is at its default in everyKey()";
  }
}

// The record loads back to the same values, key by key: a key the writer left out would come
// back as its default, which everyKey() never uses.
TEST_F(ScenarioYamlRoundTrip, TheRecordLoadsBackToEveryValue) {
  const env::Scenario given = load("every.yaml", everyKey(world()));
  const std::string text = scenarioYaml(given);
  const env::Scenario back = load("record.yaml", text);
  EXPECT_EQ(sectionValues(back), sectionValues(given)) << text;
  EXPECT_EQ(back.name, given.name);
  EXPECT_EQ(back.world_file, given.world_file);
  EXPECT_EQ(back.model_paths, given.model_paths);
  EXPECT_EQ(back.map_bounds.min, given.map_bounds.min);
  EXPECT_EQ(back.map_bounds.max, given.map_bounds.max);
  ASSERT_EQ(back.flight_volume.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.flight_volume[i].min, given.flight_volume[i].min);
    EXPECT_EQ(back.flight_volume[i].max, given.flight_volume[i].max);
  }
  EXPECT_EQ(back.goal_region.min, given.goal_region.min);
  EXPECT_EQ(back.goal_region.max, given.goal_region.max);
  EXPECT_EQ(back.start_position, given.start_position);
  EXPECT_DOUBLE_EQ(back.start_yaw, given.start_yaw);
  EXPECT_EQ(back.start_jitter_position, given.start_jitter_position);
  EXPECT_DOUBLE_EQ(back.start_jitter_yaw, given.start_jitter_yaw);
  EXPECT_EQ(back.takeoff_altitude, given.takeoff_altitude);
  EXPECT_EQ(back.time_limit, given.time_limit);
  EXPECT_EQ(back.reference_time, given.reference_time);
  EXPECT_EQ(back.planning_latency.mode, given.planning_latency.mode);
  EXPECT_EQ(back.planning_latency.by_planner_s, given.planning_latency.by_planner_s);
  EXPECT_EQ(back.sensor, env::SensorKind::lidar);
}

TEST_F(ScenarioYamlRoundTrip, DepthRangeModelIsRecorded) {
  const env::Scenario given =
      load("depth.yaml", "world: " + world() +
                             "\nmap_bounds: {min: [-5, -10, 0], max: [15, 10, 8]}\n"
                             "goal_region: {min: [-5, 8, 0], max: [15, 10, 8]}\n"
                             "start: {position: [0, 0, 0.5]}\nmap: {range_model: depth}\n");
  const std::string text = scenarioYaml(given);
  EXPECT_NE(text.find("  range_model: \"depth\"\n"), std::string::npos) << text;
  EXPECT_EQ(load("record.yaml", text).map.range_model, env::RangeModel::depth);
}

}  // namespace
}  // namespace peacock::metrics
