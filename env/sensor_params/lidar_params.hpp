#pragma once

#include <Eigen/Core>

// The LiDAR's settings without the LiDAR: planners read them and link without the ray
// caster or the world it sees.
namespace peacock::env {

/// Settings of a simulated spinning multi-beam LiDAR; the defaults are a Velodyne VLP-16 at
/// 10 Hz (16 beams evenly over -15..+15 deg, 0.2 deg azimuth step) with the 20 m range of
/// mbplanner_ros's VLP16 sensor (the paper's MBP row).
struct LidarParams {
  int beams = 16;                    // rows of the scan, evenly spaced in elevation
  double min_elevation_deg = -15.0;  // lowest beam (a single beam sits at this angle)
  double max_elevation_deg = 15.0;   // highest beam
  double azimuth_step_deg = 0.2;     // columns over the full 360 deg: 360 / step, rounded
  double min_range = 0.4;            // m, closer returns are dropped (VLP-16 datasheet: ~0.4 m)
  double max_range = 20.0;           // m, Euclidean; farther returns and misses are free rays
  double rate_hz = 10.0;             // scans per second, used by the episode loop
  // Free-ray ends at max_range + free_ray_margin (as the camera's: beyond the map's
  // discretisation, so OctoMap still sees the point beyond its max range).
  double free_ray_margin = 1.0;
  // Sensor frame in the body frame (translation only: the scan is level with the body).
  Eigen::Vector3d mount_translation = Eigen::Vector3d::Zero();

  /// Throws InputError (file "", line 0, field "lidar.<name>") for beams < 1, elevations
  /// outside [-90, 90] or min > max (or min != max with one beam), an azimuth step outside
  /// (0, 360], min_range < 0 or >= max_range, rate <= 0, margin <= 0, a non-finite mount.
  void validate() const;

  int columns() const;  // azimuth samples per scan
  int rayCount() const { return beams * columns(); }
  /// Elevation (rad) of beam b (0 = lowest).
  double beamElevation(int beam) const;
  /// Azimuth (rad) of column c: c * step, counter-clockwise from body +x.
  double columnAzimuth(int column) const;
};

}  // namespace peacock::env
