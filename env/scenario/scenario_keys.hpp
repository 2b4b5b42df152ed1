#pragma once

#include "env/scenario/scenario.hpp"

// The keys of the scenario file's sections, declared once. The reader (scenario.cpp) and the
// resolved record (metrics/io/scenario_yaml.cpp) and the docs' key table (scenario_key_table.hpp)
// walk these lists, so every key that is read is also recorded and documented, in the file's own
// order and units. A visitor is called as key(name, member, doc) with a double, int,
// Eigen::Vector3d, RangeModel or Degrees member and a one-line meaning.
namespace peacock::env {

/// A member kept in radians that the file spells in degrees.
struct Degrees {
  double& radians;
};

template <typename Visit>
void mapKeys(MapParams& map, Visit&& key) {
  key("resolution", map.resolution, "m, voxel edge (Table 2)");
  key("prob_hit", map.prob_hit, "hit probability (Table 2)");
  key("prob_miss", map.prob_miss, "miss probability (Table 2), < prob_hit");
  key("clamping_min", map.clamping_min, "lower clamping probability (OctoMap's default)");
  key("clamping_max", map.clamping_max, "upper clamping probability (OctoMap's default)");
  key("occupancy_threshold", map.occupancy_threshold, "probability above which a cell is occupied");
  key("max_range", map.max_range, "m, insertion range (Table 2), measured as range_model says");
  key("surface_offset", map.surface_offset,
      "m, each hit moved this far into the surface before discretising (an addition), <= "
      "resolution / 2");
  key("range_model", map.range_model,
      "euclidean (from the camera, octomap_server) or depth (along the optical axis)");
}

template <typename Visit>
void cameraKeys(DepthCameraParams& camera, Visit&& key) {
  key("width", camera.width, "pixels");
  key("height", camera.height, "pixels");
  key("hfov_deg", camera.hfov_deg, "deg, horizontal field of view (Table 2: 60)");
  key("vfov_deg", camera.vfov_deg, "deg, vertical field of view (Table 2: 45)");
  key("min_range", camera.min_range, "m, z-depth below which returns are dropped");
  key("max_range", camera.max_range, "m, z-depth beyond which returns and misses are free rays");
  key("rate_hz", camera.rate_hz, "frames per second");
  key("pixel_stride", camera.pixel_stride, "one ray per stride x stride pixel block");
  key("noise_stddev", camera.noise_stddev, "m, Gaussian noise on z-depth; 0 = exact");
  key("free_ray_margin", camera.free_ray_margin, "m beyond max_range at which a free ray ends");
  key("mount_translation", camera.mount_translation, "m, camera position in the body frame");
}

template <typename Visit>
void lidarKeys(LidarParams& lidar, Visit&& key) {
  key("beams", lidar.beams, "rows of the scan, evenly spaced in elevation");
  key("min_elevation_deg", lidar.min_elevation_deg, "deg, lowest beam");
  key("max_elevation_deg", lidar.max_elevation_deg, "deg, highest beam");
  key("azimuth_step_deg", lidar.azimuth_step_deg, "deg between columns over 360 deg");
  key("min_range", lidar.min_range, "m, returns closer are dropped");
  key("max_range", lidar.max_range, "m, Euclidean; farther returns and misses are free rays");
  key("rate_hz", lidar.rate_hz, "scans per second");
  key("free_ray_margin", lidar.free_ray_margin, "m beyond max_range at which a free ray ends");
  key("mount_translation", lidar.mount_translation, "m, LiDAR position in the body frame");
}

template <typename Visit>
void vehicleKeys(Scenario& s, Visit&& key) {
  key("radius", s.vehicle_radius, "m, the collision sphere");
  key("max_speed", s.max_speed, "m/s, every planner's speed limit");
  key("max_acceleration", s.max_acceleration,
      "m/s^2, every planner's peak reference acceleration (not in the paper)");
  key("max_yaw_rate_deg", Degrees{s.yaw.max_yaw_rate}, "deg/s, the yaw policy's rate limit");
  key("mass", s.quadrotor.mass, "kg");
  key("inertia", s.quadrotor.inertia, "kg m^2, diagonal");
  key("gravity", s.quadrotor.gravity, "m/s^2");
  key("min_thrust", s.quadrotor.min_thrust, "N");
  key("max_thrust", s.quadrotor.max_thrust, "N");
  key("max_torque", s.quadrotor.max_torque, "N m, per body axis");
  key("motor_time_constant", s.quadrotor.motor_time_constant, "s, first-order motor lag");
  key("physics_step", s.quadrotor.physics_step,
      "s, fixed integration step (>= 10 us, RK4-stable with the gains)");
}

template <typename Visit>
void controllerKeys(ControllerGains& gains, Visit&& key) {
  key("kx", gains.kx, "SE(3) position gain");
  key("kv", gains.kv, "SE(3) velocity gain");
  key("kR", gains.kR, "SE(3) attitude gain");
  key("kOmega", gains.kOmega, "SE(3) angular-rate gain");
  key("max_yaw_error", gains.max_yaw_error,
      "rad in (0, pi], the most yaw error the attitude loop is given (an addition)");
}

}  // namespace peacock::env
