#pragma once

#include <Eigen/Core>

namespace peacock::env {

/// Axis-aligned box in the world frame, closed on both ends.
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Eigen::Vector3d size() const { return (max - min).cwiseMax(0.0); }
  double volume() const { return size().prod(); }
  bool valid() const { return (max.array() > min.array()).all(); }
};

}  // namespace peacock::env
