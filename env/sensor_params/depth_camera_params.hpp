#pragma once

#include <Eigen/Core>
#include <cstdint>

// The camera's settings without the camera: planners read them (gain horizons, the view
// frustum) and link without the ray caster or the world it sees.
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

}  // namespace peacock::env
