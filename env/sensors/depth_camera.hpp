#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "env/map/occupancy_map.hpp"
#include "env/sensor_params/depth_camera_params.hpp"
#include "env/sensors/embree_scene.hpp"

namespace peacock::env {

/// One captured frame: the decimated z-depth image and its points for the occupancy map.
struct DepthFrame {
  int width = 0;   // decimated columns
  int height = 0;  // decimated rows
  /// Row-major, row 0 at the top of the image, column 0 at its left; z-depth in metres,
  /// NaN where there was no hit, or the hit was outside [min_range, max_range].
  std::vector<float> depth;
  /// World-frame points: hits with z-depth in range, and free-ray ends beyond max range for
  /// misses and too-far returns; scan.axis is the optical axis. Pixels closer than min_range
  /// contribute nothing. Whether a hit marks its cell occupied is the map's range model's
  /// call (MapParams::range_model): by Euclidean distance, corner hits can fall beyond it.
  ScanFrame scan;

  float at(int row, int col) const {
    return depth[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(col)];
  }
};

/// Pinhole depth camera ray-cast against an EmbreeScene, single-threaded and deterministic:
/// identical inputs give bit-identical frames (with noise: the same seed and the same
/// sequence of captures). The scene must outlive the camera.
class DepthCamera {
 public:
  /// Validates params (InputError) and precomputes the per-pixel ray directions.
  DepthCamera(const DepthCameraParams& params, const EmbreeScene& scene);

  const DepthCameraParams& params() const { return params_; }

  /// Captures a frame with the body at `position` with orientation `body_rotation` (body to
  /// world). Reuses out's buffers, so steady-state capture allocates nothing.
  void capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation,
               DepthFrame& out);
  DepthFrame capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation);

  /// Camera-frame direction of decimated pixel (row, col), scaled so its x (optical axis)
  /// component is 1: the ray parameter along it is the z-depth.
  Eigen::Vector3d pixelDirection(int row, int col) const;

  /// Restarts the noise sequence.
  void reseed(std::uint64_t seed) { rng_.seed(seed); }

 private:
  DepthCameraParams params_;
  const EmbreeScene* scene_;
  // Directions in the camera frame, ordered by 4x4 tiles so each packet is a coherent block;
  // tile_pixel_ maps packet slot to image index (-1 for slots outside the image).
  std::vector<float> dir_x_, dir_y_, dir_z_;
  std::vector<int> tile_pixel_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace peacock::env
