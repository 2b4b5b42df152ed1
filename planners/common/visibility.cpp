#include "planners/common/visibility.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace peacock::planners::common {
namespace {

constexpr unsigned kFinestDepth = 16;

Eigen::Matrix3d yawRotation(double yaw) {
  Eigen::Matrix3d r;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Eigen::Vector3i cellOf(const Eigen::Vector3d& p, double resolution) {
  const Eigen::Vector3d scaled = p / resolution;
  return {static_cast<int>(std::floor(scaled.x())), static_cast<int>(std::floor(scaled.y())),
          static_cast<int>(std::floor(scaled.z()))};
}

Eigen::Vector3d centreOf(const Eigen::Vector3i& cell, double resolution) {
  return (cell.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution;
}

}  // namespace

Frustum Frustum::fromCamera(const env::DepthCameraParams& camera, double range) {
  if (!std::isfinite(range) || !(range > camera.min_range) || camera.min_range < 0.0) {
    throw std::invalid_argument("Frustum: expected 0 <= camera min_range < range (finite)");
  }
  Frustum f;
  f.mount_rotation = camera.mount_rotation;
  f.tan_half_hfov = std::tan(0.5 * camera.hfov_deg * std::numbers::pi / 180.0);
  f.tan_half_vfov = std::tan(0.5 * camera.vfov_deg * std::numbers::pi / 180.0);
  f.min_range = camera.min_range;
  f.range = range;
  return f;
}

Frustum Frustum::fromLidar(const env::LidarParams& lidar, double range) {
  if (!std::isfinite(range) || !(range > lidar.min_range) || lidar.min_range < 0.0) {
    throw std::invalid_argument("Frustum: expected 0 <= lidar min_range < range (finite)");
  }
  Frustum f;
  f.panoramic = true;
  f.min_elevation = lidar.min_elevation_deg * std::numbers::pi / 180.0;
  f.max_elevation = lidar.max_elevation_deg * std::numbers::pi / 180.0;
  f.min_range = lidar.min_range;
  f.range = range;
  return f;
}

Frustum Frustum::fromSensor(const PlannerContext& context, double range) {
  return context.sensor == env::SensorKind::lidar ? fromLidar(context.lidar, range)
                                                  : fromCamera(context.camera, range);
}

double sensorRange(const PlannerContext& context) {
  return context.sensor == env::SensorKind::lidar ? context.lidar.max_range
                                                  : context.camera.max_range;
}

bool Frustum::contains(const Eigen::Vector3d& position, double yaw,
                       const Eigen::Vector3d& point) const {
  const Eigen::Vector3d relative = point - position;
  const double squared = relative.squaredNorm();
  if (squared > range * range) return false;
  if (panoramic) {
    if (squared < min_range * min_range || squared == 0.0) return false;
    const double elevation = std::atan2(relative.z(), relative.head<2>().norm());
    return elevation >= min_elevation && elevation <= max_elevation;
  }
  // World -> body (undo yaw) -> camera (undo the mount).
  const Eigen::Vector3d c = mount_rotation.transpose() * (yawRotation(-yaw) * relative);
  if (c.x() < min_range || c.x() <= 0.0) return false;
  return std::abs(c.y()) <= c.x() * tan_half_hfov && std::abs(c.z()) <= c.x() * tan_half_vfov;
}

env::Aabb Frustum::bounds(const Eigen::Vector3d& position, double yaw) const {
  if (panoramic) {
    // A band of the range sphere: full circle horizontally, cut at the extreme elevations.
    const double top = std::max(0.0, range * std::sin(max_elevation));
    const double bottom = std::min(0.0, range * std::sin(min_elevation));
    return {position + Eigen::Vector3d(-range, -range, bottom),
            position + Eigen::Vector3d(range, range, top)};
  }
  // The range sphere cut by the pyramid lies inside the pyramid up to depth `range`: its apex and
  // its four far corners bound it.
  const Eigen::Matrix3d to_world = yawRotation(yaw) * mount_rotation;
  env::Aabb box{position, position};
  for (const double sy : {-1.0, 1.0}) {
    for (const double sz : {-1.0, 1.0}) {
      const Eigen::Vector3d corner(range, sy * range * tan_half_hfov, sz * range * tan_half_vfov);
      const Eigen::Vector3d world = position + to_world * corner;
      box.min = box.min.cwiseMin(world);
      box.max = box.max.cwiseMax(world);
    }
  }
  // Never beyond the range sphere's own box.
  box.min = box.min.cwiseMax(position - Eigen::Vector3d::Constant(range));
  box.max = box.max.cwiseMin(position + Eigen::Vector3d::Constant(range));
  return box;
}

bool lineOfSight(const env::OccupancyMap& map, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to, std::uint64_t* lookups) {
  return lineOfSight(map, from, to, UnknownCells::transparent, lookups);
}

bool lineOfSight(const env::OccupancyMap& map, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to, UnknownCells unknown, std::uint64_t* lookups) {
  const double res = map.params().resolution;
  const Eigen::Vector3i target = cellOf(to, res);
  const Eigen::Vector3d end = centreOf(target, res);
  Eigen::Vector3i cell = cellOf(from, res);
  const Eigen::Vector3d direction = end - from;
  // Amanatides-Woo: per axis, the ray parameter at the next cell boundary and per cell.
  std::array<int, 3> step{};
  Eigen::Vector3d next_t;
  Eigen::Vector3d delta_t;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = direction[axis];
    if (d > 0.0) {
      step[axis] = 1;
      next_t[axis] = ((cell[axis] + 1) * res - from[axis]) / d;
      delta_t[axis] = res / d;
    } else if (d < 0.0) {
      step[axis] = -1;
      next_t[axis] = (cell[axis] * res - from[axis]) / d;
      delta_t[axis] = -res / d;
    } else {
      step[axis] = 0;
      next_t[axis] = std::numeric_limits<double>::infinity();
      delta_t[axis] = std::numeric_limits<double>::infinity();
    }
  }
  // The number of cells between the two cells bounds the walk (guards against rounding).
  const int max_cells = (target - cell).cwiseAbs().sum() + 1;
  for (int visited = 0; visited < max_cells && cell != target; ++visited) {
    if (lookups != nullptr) ++*lookups;
    const env::CellState state = map.state(centreOf(cell, res), kFinestDepth);
    if (state == env::CellState::occupied) return false;
    if (state == env::CellState::unknown && unknown == UnknownCells::blocking) return false;
    int axis = 0;
    if (next_t[1] < next_t[axis]) axis = 1;
    if (next_t[2] < next_t[axis]) axis = 2;
    if (next_t[axis] > 1.0) break;  // reached the target cell's boundary by rounding
    cell[axis] += step[axis];
    next_t[axis] += delta_t[axis];
  }
  return true;
}

GainResult visibilityGain(const env::OccupancyMap& map, const Eigen::Vector3d& position, double yaw,
                          const Frustum& frustum, const env::Aabb& bounds,
                          const GainWeights& weights) {
  GainResult result;
  const double res = map.params().resolution;
  const double cell_volume = res * res * res;
  const env::Aabb box = frustum.bounds(position, yaw);
  const Eigen::Vector3d lo = box.min.cwiseMax(bounds.min);
  const Eigen::Vector3d hi = box.max.cwiseMin(bounds.max);
  if ((lo.array() > hi.array()).any()) return result;
  const Eigen::Vector3i first = cellOf(lo, res);
  const Eigen::Vector3i last = cellOf(hi, res);
  for (int x = first.x(); x <= last.x(); ++x) {
    for (int y = first.y(); y <= last.y(); ++y) {
      for (int z = first.z(); z <= last.z(); ++z) {
        const Eigen::Vector3d centre = centreOf({x, y, z}, res);
        if (!bounds.contains(centre) || !frustum.contains(position, yaw, centre)) continue;
        ++result.cells_visited;
        ++result.map_lookups;
        const env::CellState state = map.state(centre, kFinestDepth);
        const double weight = state == env::CellState::unknown ? weights.unknown
                              : state == env::CellState::free  ? weights.free
                                                               : weights.occupied;
        if (weight == 0.0) continue;
        ++result.rays_cast;
        if (!lineOfSight(map, position, centre, &result.map_lookups)) continue;
        result.gain += weight * cell_volume;
        if (state == env::CellState::unknown) ++result.unknown_cells;
        if (state == env::CellState::free) ++result.free_cells;
        if (state == env::CellState::occupied) ++result.occupied_cells;
      }
    }
  }
  return result;
}

}  // namespace peacock::planners::common
