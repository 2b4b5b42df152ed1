#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/scenario/planning_latency.hpp"
#include "env/sensor_params/depth_camera_params.hpp"
#include "env/sensor_params/lidar_params.hpp"
#include "env/sensor_params/sensor_kind.hpp"
#include "env/trajectory/yaw_policy.hpp"
#include "env/vehicle/quadrotor_params.hpp"

namespace peacock::env {

/// One exploration task: the world, where mapped volume counts, where the vehicle may fly,
/// where it starts and what ends the episode, plus sensor, map and vehicle settings.
/// Defaults are the paper's (Table 2, Section 4); env/scenarios/paper_maze.yaml is the maze.
struct Scenario {
  std::string file;  // the YAML it came from ("" when built in code)
  std::string name = "unnamed";
  std::filesystem::path world_file;                // resolved against the YAML's folder
  std::vector<std::filesystem::path> model_paths;  // model:// roots, same resolution
  Aabb map_bounds;                  // mapped volume is counted here (maze: 90 x 90 x 8 m)
  std::vector<Aabb> flight_volume;  // union of boxes the vehicle may fly in (maze: open to the sky)
  Aabb goal_region;                 // reaching it ends the episode goal_reached
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();  // on the ground (vehicle centre)
  double start_yaw = 0.0;                                    // rad
  // Per-episode perturbation of the start, drawn from the episode seed: x and y uniform in
  // +-start_jitter_position m, yaw in +-start_jitter_yaw rad. 0 (the default) = the fixed start,
  // so the seed changes nothing for a deterministic planner; suites set it to spread episodes.
  double start_jitter_position = 0.0;
  double start_jitter_yaw = 0.0;
  double takeoff_altitude = 2.0;   // m, world z of the hover point (Section 4: two metres)
  double time_limit = 400.0;       // s of episode time after take-off
  double reference_time = 140.24;  // s, the paper's duration: mapped volume is also reported there
  double vehicle_radius = 0.35;    // m, collision sphere
  double max_speed = 5.0;          // m/s, the same limit for every planner (Table 2)
  // m/s^2, peak reference acceleration every planner must respect (not in the paper; see
  // docs/paper_fidelity.md): 10 = 1 g, which an Iris-class vehicle with thrust-to-weight
  // 2 tracks with thrust to spare for feedback (tilt <= 45 deg level, thrust never below zero).
  double max_acceleration = 10.0;
  // Simulated time a planning cycle costs (key planning_latency; none by default: the clock
  // stops while plan() runs).
  PlanningLatency planning_latency;
  YawPolicyParams yaw;  // the camera faces the direction of travel, rate-limited
  // The sensor that maps (key `sensor`, camera by default); the other one's settings are
  // read and validated but unused. A LiDAR needs map.range_model euclidean.
  SensorKind sensor = SensorKind::camera;
  DepthCameraParams camera;
  LidarParams lidar;
  MapParams map;
  QuadrotorParams quadrotor;
  ControllerGains controller;

  bool insideFlightVolume(const Eigen::Vector3d& p) const;
  /// Frame rate of the mapping sensor (camera.rate_hz or lidar.rate_hz).
  double sensorRateHz() const;
};

/// Throws InputError (file s.file, line 0) when the episode could not finish in bounded time:
/// time_limit over limits::kMaxTimeLimit, more than limits::kMaxPhysicsSteps physics steps in
/// the time limit, or a take-off climb longer than the time limit. loadScenario checks it;
/// call it again after overriding the time limit.
void checkEpisodeLength(const Scenario& s);

/// Loads and validates a scenario YAML. Every problem is an InputError naming the file, the
/// line and the field: unknown keys, wrong types, out-of-range values.
Scenario loadScenario(const std::filesystem::path& file);

}  // namespace peacock::env
