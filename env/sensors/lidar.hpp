#pragma once

#include <Eigen/Core>
#include <vector>

#include "env/map/occupancy_map.hpp"
#include "env/sensor_params/lidar_params.hpp"
#include "env/sensors/embree_scene.hpp"

namespace peacock::env {

/// A full 360 deg scan cast against an EmbreeScene in one instant (no motion distortion),
/// single-threaded and deterministic. Produces the same ScanFrame the depth camera produces,
/// so it goes through the same OccupancyMap::insert (use RangeModel::euclidean: a LiDAR has
/// no optical axis). The scene must outlive the sensor.
class Lidar {
 public:
  /// Validates params (InputError) and precomputes the unit ray directions in the body frame.
  Lidar(const LidarParams& params, const EmbreeScene& scene);

  const LidarParams& params() const { return params_; }

  /// Unit direction (sensor frame = body frame) of beam b, column c.
  Eigen::Vector3d rayDirection(int beam, int column) const;

  /// Scans with the body at `position` and orientation `body_rotation` (body to world).
  /// Reuses out's buffers. out.axis is body +x in the world (unused by the euclidean model).
  void capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation,
               ScanFrame& out) const;
  ScanFrame capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation) const;

  /// Ranges (m, Euclidean) of the latest capture() in beam-major order (beam * columns + col);
  /// +infinity for no return within [min_range, max_range].
  const std::vector<float>& ranges() const { return ranges_; }

 private:
  LidarParams params_;
  const EmbreeScene* scene_;
  std::vector<float> dir_x_, dir_y_, dir_z_;  // beam-major, unit length
  mutable std::vector<float> ranges_;
};

}  // namespace peacock::env
