#include "env/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "env/input_error.hpp"
#include "env/resource_limits.hpp"

namespace peacock::env {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  throw InputError("", 0, "camera." + field,
                   "expected " + expected + ", got " + env::numberText(got));
}

void requireFov(double deg, const char* field) {
  if (!std::isfinite(deg) || deg <= 0.0 || deg >= 180.0)
    fail(field, "an angle in (0, 180) deg", deg);
}

double tanHalf(double fov_deg) { return std::tan(0.5 * fov_deg * std::numbers::pi / 180.0); }

}  // namespace

void DepthCameraParams::validate() const {
  if (width <= 0) fail("width", "a pixel count > 0", width);
  if (height <= 0) fail("height", "a pixel count > 0", height);
  const std::string side_limit = env::numberText(limits::kMaxCameraSide);
  if (width > limits::kMaxCameraSide) fail("width", "at most " + side_limit + " pixels", width);
  if (height > limits::kMaxCameraSide) fail("height", "at most " + side_limit + " pixels", height);
  requireFov(hfov_deg, "hfov_deg");
  requireFov(vfov_deg, "vfov_deg");
  if (!std::isfinite(min_range) || min_range < 0.0) fail("min_range", "a range >= 0 m", min_range);
  if (!std::isfinite(max_range) || max_range <= 0.0) fail("max_range", "a range > 0 m", max_range);
  if (min_range >= max_range) fail("min_range", "less than max_range", min_range);
  if (!std::isfinite(rate_hz) || rate_hz < limits::kMinSensorRate)
    fail("rate_hz", "a rate >= 0.1 Hz", rate_hz);
  if (rate_hz > limits::kMaxCameraRate) fail("rate_hz", "at most 1000 Hz", rate_hz);
  if (pixel_stride < 1 || pixel_stride > std::min(width, height)) {
    fail("pixel_stride", "a stride in 1..min(width, height)", pixel_stride);
  }
  // Ray-casting cost: rays per frame times frames per second.
  const double rays_per_second = static_cast<double>(imageWidth()) * imageHeight() * rate_hz;
  if (rays_per_second > limits::kMaxRaysPerSecond) {
    throw InputError("", 0, "camera.width",
                     "expected at most 2e7 rays per second ((width / pixel_stride) x (height / "
                     "pixel_stride) x rate_hz), got " +
                         env::numberText(rays_per_second) +
                         "; lower the resolution or the rate, or raise pixel_stride");
  }
  if (!std::isfinite(noise_stddev) || noise_stddev < 0.0) {
    fail("noise_stddev", "a standard deviation >= 0 m", noise_stddev);
  }
  if (!std::isfinite(free_ray_margin) || free_ray_margin <= 0.0) {
    fail("free_ray_margin", "a margin > 0 m", free_ray_margin);
  }
  if (!mount_translation.allFinite()) {
    throw InputError("", 0, "camera.mount_translation", "expected a finite offset");
  }
  // The camera sits on the vehicle: an offset past this puts it (and every ray origin) far
  // from the body, outside the map and Embree's precision.
  if (mount_translation.norm() > limits::kMaxMountOffset) {
    throw InputError("", 0, "camera.mount_translation",
                     "expected an offset of at most 10 m from the body centre, got " +
                         env::numberText(mount_translation.norm()) + " m");
  }
  const bool orthonormal =
      mount_rotation.allFinite() &&
      (mount_rotation.transpose() * mount_rotation - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
      mount_rotation.determinant() > 0.0;
  if (!orthonormal) {
    throw InputError("", 0, "camera.mount_rotation", "expected a proper rotation matrix");
  }
}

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
      const Eigen::Vector3d d(wx[i], wy[i], wz[i]);  // unit optical-axis component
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
