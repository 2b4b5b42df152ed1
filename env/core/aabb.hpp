#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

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

/// True when p lies in at least one of the boxes (a union of boxes, e.g. a flight volume).
inline bool insideAny(const std::vector<Aabb>& boxes, const Eigen::Vector3d& p) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Aabb& box) { return box.contains(p); });
}

/// True when p may be flown to under the flight volume `boxes`: inside one of them, or
/// anywhere when the volume is empty (no limit, as PlannerContext and the params allow).
inline bool withinFlightVolume(const std::vector<Aabb>& boxes, const Eigen::Vector3d& p) {
  return boxes.empty() || insideAny(boxes, p);
}

}  // namespace peacock::env
