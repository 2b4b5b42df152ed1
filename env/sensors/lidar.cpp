#include "env/sensors/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {

Lidar::Lidar(const LidarParams& params, const EmbreeScene& scene)
    : params_(params), scene_(&scene) {
  params_.validate();
  const auto n = static_cast<std::size_t>(params_.rayCount());
  dir_x_.reserve(n);
  dir_y_.reserve(n);
  dir_z_.reserve(n);
  for (int b = 0; b < params_.beams; ++b) {
    for (int c = 0; c < params_.columns(); ++c) {
      const Eigen::Vector3d d = rayDirection(b, c);
      dir_x_.push_back(static_cast<float>(d.x()));
      dir_y_.push_back(static_cast<float>(d.y()));
      dir_z_.push_back(static_cast<float>(d.z()));
    }
  }
}

Eigen::Vector3d Lidar::rayDirection(int beam, int column) const {
  const double el = params_.beamElevation(beam);
  const double az = params_.columnAzimuth(column);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

ScanFrame Lidar::capture(const Eigen::Vector3d& position,
                         const Eigen::Matrix3d& body_rotation) const {
  ScanFrame frame;
  capture(position, body_rotation, frame);
  return frame;
}

void Lidar::capture(const Eigen::Vector3d& position, const Eigen::Matrix3d& body_rotation,
                    ScanFrame& out) const {
  const std::size_t n = dir_x_.size();
  out.hits.clear();
  out.free_ray_ends.clear();
  out.hits.reserve(n);
  out.free_ray_ends.reserve(n);
  ranges_.assign(n, std::numeric_limits<float>::infinity());
  const Eigen::Vector3d origin = position + body_rotation * params_.mount_translation;
  out.origin = origin;
  out.axis = body_rotation * Eigen::Vector3d::UnitX();
  const Eigen::Matrix3f rot = body_rotation.cast<float>();
  const float org[3] = {static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                        static_cast<float>(origin.z())};
  const auto t_far = static_cast<float>(params_.max_range);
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
      // Directions are unit length (up to float rounding), so t is the Euclidean range.
      const Eigen::Vector3d d =
          Eigen::Vector3d(static_cast<double>(wx[i]), static_cast<double>(wy[i]),
                          static_cast<double>(wz[i]))
              .normalized();
      const double r = static_cast<double>(t[i]);
      if (std::isfinite(r) && r < params_.min_range) continue;  // too close: no return
      if (std::isfinite(r) && r <= params_.max_range) {
        ranges_[start + static_cast<std::size_t>(i)] = static_cast<float>(r);
        out.hits.push_back(origin + r * d);
      } else {
        out.free_ray_ends.push_back(origin + free_range * d);
      }
    }
  }
}

}  // namespace peacock::env
