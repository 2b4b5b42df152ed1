#include "env/sensors/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace {

double tanHalf(double fov_deg) { return std::tan(0.5 * fov_deg * std::numbers::pi / 180.0); }

}  // namespace

DepthCamera::DepthCamera(const DepthCameraParams& params, const EmbreeScene& scene)
    : params_(params), scene_(&scene), rng_(params.seed) {
  params_.validate();
  const int w = params_.imageWidth();
  const int h = params_.imageHeight();
  const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  dir_x_.reserve(n);
  dir_y_.reserve(n);
  dir_z_.reserve(n);
  tile_pixel_.reserve(n);
  // 4x4 tiles (clipped at the edges) in row-major tile order: consecutive groups of 16 rays
  // are image blocks, which keeps each Embree packet coherent.
  constexpr int kTile = 4;
  for (int tr = 0; tr < h; tr += kTile) {
    for (int tc = 0; tc < w; tc += kTile) {
      for (int r = tr; r < std::min(tr + kTile, h); ++r) {
        for (int c = tc; c < std::min(tc + kTile, w); ++c) {
          const Eigen::Vector3d d = pixelDirection(r, c);
          dir_x_.push_back(static_cast<float>(d.x()));
          dir_y_.push_back(static_cast<float>(d.y()));
          dir_z_.push_back(static_cast<float>(d.z()));
          tile_pixel_.push_back(r * w + c);
        }
      }
    }
  }
}

Eigen::Vector3d DepthCamera::pixelDirection(int row, int col) const {
  // The decimated pixel is the centre of a stride x stride block of sensor pixels; sensor
  // pixel k spans [k, k + 1], so the image spans [0, width] x [0, height].
  const double s = params_.pixel_stride;
  const double u = s * (col + 0.5);
  const double v = s * (row + 0.5);
  const double half_w = 0.5 * params_.width;
  const double half_h = 0.5 * params_.height;
  const double right = (u - half_w) / half_w * tanHalf(params_.hfov_deg);
  const double down = (v - half_h) / half_h * tanHalf(params_.vfov_deg);
  return {1.0, -right, -down};  // image right is -y, image down is -z
}

DepthFrame DepthCamera::capture(const Eigen::Vector3d& position,
                                const Eigen::Matrix3d& body_rotation) {
  DepthFrame frame;
  capture(position, body_rotation, frame);
  return frame;
}

void DepthCamera::capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation,
                          DepthFrame& out) {
  const int w = params_.imageWidth();
  const int h = params_.imageHeight();
  const std::size_t n = tile_pixel_.size();
  out.width = w;
  out.height = h;
  out.depth.assign(n, std::numeric_limits<float>::quiet_NaN());
  out.scan.hits.clear();
  out.scan.free_ray_ends.clear();
  out.scan.hits.reserve(n);
  out.scan.free_ray_ends.reserve(n);

  const Eigen::Vector3d origin = position + body_rotation * params_.mount_translation;
  out.scan.origin = origin;
  out.scan.axis = body_rotation * params_.mount_rotation * Eigen::Vector3d::UnitX();
  const Eigen::Matrix3f rot = (body_rotation * params_.mount_rotation).cast<float>();
  const float org[3] = {static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                        static_cast<float>(origin.z())};
  const bool noisy = params_.noise_stddev > 0.0;
  // With noise, surfaces slightly beyond max range can still measure inside it.
  const auto t_far =
      static_cast<float>(params_.max_range + (noisy ? 6.0 * params_.noise_stddev : 0.0));
  const double free_range = params_.max_range + params_.free_ray_margin;

  constexpr int kPacket = EmbreeScene::kPacketSize;
  alignas(64) float wx[kPacket];
  alignas(64) float wy[kPacket];
  alignas(64) float wz[kPacket];
  alignas(64) float t[kPacket];
  for (std::size_t start = 0; start < n; start += kPacket) {
    const int count = static_cast<int>(std::min<std::size_t>(kPacket, n - start));
    for (int i = 0; i < count; ++i) {
      const std::size_t k = start + static_cast<std::size_t>(i);
      const Eigen::Vector3f d = rot * Eigen::Vector3f(dir_x_[k], dir_y_[k], dir_z_[k]);
      wx[i] = d.x();
      wy[i] = d.y();
      wz[i] = d.z();
    }
    scene_->castPacket(org, wx, wy, wz, count, t_far, t);
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d d(static_cast<double>(wx[i]), static_cast<double>(wy[i]),
                              static_cast<double>(wz[i]));  // unit optical-axis component
      double z = static_cast<double>(t[i]);
      if (std::isfinite(z) && noisy) z += params_.noise_stddev * noise_(rng_);
      if (std::isfinite(z) && z < params_.min_range) continue;  // too close: no return at all
      if (std::isfinite(z) && z <= params_.max_range) {
        out.depth[static_cast<std::size_t>(tile_pixel_[start + static_cast<std::size_t>(i)])] =
            static_cast<float>(z);
        out.scan.hits.push_back(origin + z * d);
      } else {
        out.scan.free_ray_ends.push_back(origin + (free_range / d.norm()) * d);
      }
    }
  }
}

}  // namespace peacock::env
