#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "env/embree_scene.hpp"
#include "env/occupancy_map.hpp"

namespace peacock::env {

/// Settings of the simulated forward-looking RGB-D depth camera; defaults are the paper's
/// Table 2 (640x480, 60 x 45 deg, 0.11-15 m) plus our decimation and noise choices.
struct DepthCameraParams {
  int width = 640;  // full sensor resolution, pixels
  int height = 480;
  double hfov_deg = 60.0;
  double vfov_deg = 45.0;
  double min_range = 0.11;  // m, z-depth; closer returns are dropped (NaN, no point)
  double max_range = 15.0;  // m, z-depth; farther returns and misses become free rays
  double rate_hz = 10.0;    // frame rate, used by the episode loop
  // Decimation: one ray per pixel_stride x pixel_stride block, through the block centre. The
  // maze fidelity test measured mapped volume against full resolution (see the README):
  // stride 4 (160 x 120) stays within 1%.
  int pixel_stride = 4;
  double noise_stddev = 0.0;  // m, Gaussian noise on z-depth; 0 = exact
  std::uint64_t seed = 0;     // seeds the noise generator
  // Free-ray ends are placed at Euclidean distance max_range + free_ray_margin along the ray.
  // It must exceed the map's discretisation (sqrt(3)/2 * resolution) so OctoMap still sees the
  // point beyond its max range; 2 * 0.5 m resolution by default.
  double free_ray_margin = 1.0;
  // Camera frame in the body frame. The camera frame has the optical axis along +x and image
  // up along +z (image right is -y), so the identity mounts the camera looking along body +x.
  Eigen::Vector3d mount_translation = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mount_rotation = Eigen::Matrix3d::Identity();

  /// Throws InputError (file "", line 0, field "camera.<name>") for FoV outside (0, 180),
  /// min_range >= max_range (or min < 0), width/height <= 0, stride < 1 or larger than the
  /// image, rate <= 0, negative noise, margin <= 0, or a non-rotation mount.
  void validate() const;

  /// Decimated image size: width / pixel_stride by height / pixel_stride (remainder columns
  /// and rows at the right and bottom edge are not sampled).
  int imageWidth() const { return width / pixel_stride; }
  int imageHeight() const { return height / pixel_stride; }
};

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
