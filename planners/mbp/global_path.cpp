#include "planners/mbp/global_path.hpp"

#include <algorithm>
#include <cmath>

namespace peacock::planners {
namespace {

constexpr double kCheckStep = 0.05;  // s between checked states

bool allFree(const env::Trajectory& path, const LocalCells& cells, const VehicleCheck& check) {
  for (double t = 0.0; t < path.duration(); t += kCheckStep)
    if (check.check(cells, path.sample(t).position) != Footprint::free) return false;
  return check.check(cells, path.sample(path.duration()).position) == Footprint::free;
}

}  // namespace

std::vector<Eigen::Vector3d> subdivided(const Eigen::Vector3d& start,
                                        const std::vector<Eigen::Vector3d>& points,
                                        double spacing) {
  std::vector<Eigen::Vector3d> out;
  Eigen::Vector3d prev = start;
  for (const Eigen::Vector3d& w : points) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((w - prev).norm() / spacing)));
    for (int i = 1; i <= pieces; ++i) out.push_back(prev + (w - prev) * (double(i) / pieces));
    prev = w;
  }
  return out;
}

std::optional<env::Trajectory> globalPath(const Eigen::Vector3d& start, double start_yaw,
                                          const std::vector<Eigen::Vector3d>& waypoints,
                                          const env::MotionLimits& limits, double spacing,
                                          const LocalCells& cells, VehicleCheck check) {
  if (waypoints.empty()) return std::nullopt;
  check.clearLocalBox();
  env::BoundaryState from;
  from.position = start;
  for (const bool fine : {false, true}) {
    const std::vector<Eigen::Vector3d> through =
        fine ? subdivided(start, waypoints, spacing) : waypoints;
    env::Trajectory path = env::smoothPath(through, from, start_yaw, std::nullopt, limits);
    if (allFree(path, cells, check)) return path;
  }
  return std::nullopt;
}

}  // namespace peacock::planners
