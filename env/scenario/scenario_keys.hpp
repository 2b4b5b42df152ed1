#pragma once

#include "env/scenario/scenario.hpp"

// The keys of the scenario file's sections, declared once. The reader (scenario.cpp) and the
// resolved record (metrics/io/scenario_yaml.cpp) both walk these lists, so every key that is
// read is also recorded, in the file's own order and units. A visitor is called as
// key(name, member) with a double, int, Eigen::Vector3d, RangeModel or Degrees member.
namespace peacock::env {

/// A member kept in radians that the file spells in degrees.
struct Degrees {
  double& radians;
};

template <typename Visit>
void mapKeys(MapParams& map, Visit&& key) {
  key("resolution", map.resolution);
  key("prob_hit", map.prob_hit);
  key("prob_miss", map.prob_miss);
  key("clamping_min", map.clamping_min);
  key("clamping_max", map.clamping_max);
  key("occupancy_threshold", map.occupancy_threshold);
  key("max_range", map.max_range);
  key("surface_offset", map.surface_offset);
  key("range_model", map.range_model);
}

template <typename Visit>
void cameraKeys(DepthCameraParams& camera, Visit&& key) {
  key("width", camera.width);
  key("height", camera.height);
  key("hfov_deg", camera.hfov_deg);
  key("vfov_deg", camera.vfov_deg);
  key("min_range", camera.min_range);
  key("max_range", camera.max_range);
  key("rate_hz", camera.rate_hz);
  key("pixel_stride", camera.pixel_stride);
  key("noise_stddev", camera.noise_stddev);
  key("free_ray_margin", camera.free_ray_margin);
  key("mount_translation", camera.mount_translation);
}

template <typename Visit>
void lidarKeys(LidarParams& lidar, Visit&& key) {
  key("beams", lidar.beams);
  key("min_elevation_deg", lidar.min_elevation_deg);
  key("max_elevation_deg", lidar.max_elevation_deg);
  key("azimuth_step_deg", lidar.azimuth_step_deg);
  key("min_range", lidar.min_range);
  key("max_range", lidar.max_range);
  key("rate_hz", lidar.rate_hz);
  key("free_ray_margin", lidar.free_ray_margin);
  key("mount_translation", lidar.mount_translation);
}

template <typename Visit>
void vehicleKeys(Scenario& s, Visit&& key) {
  key("radius", s.vehicle_radius);
  key("max_speed", s.max_speed);
  key("max_acceleration", s.max_acceleration);
  key("max_yaw_rate_deg", Degrees{s.yaw.max_yaw_rate});
  key("mass", s.quadrotor.mass);
  key("inertia", s.quadrotor.inertia);
  key("gravity", s.quadrotor.gravity);
  key("min_thrust", s.quadrotor.min_thrust);
  key("max_thrust", s.quadrotor.max_thrust);
  key("max_torque", s.quadrotor.max_torque);
  key("motor_time_constant", s.quadrotor.motor_time_constant);
  key("physics_step", s.quadrotor.physics_step);
}

template <typename Visit>
void controllerKeys(ControllerGains& gains, Visit&& key) {
  key("kx", gains.kx);
  key("kv", gains.kv);
  key("kR", gains.kR);
  key("kOmega", gains.kOmega);
  key("max_yaw_error", gains.max_yaw_error);
}

}  // namespace peacock::env
