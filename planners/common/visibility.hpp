#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensor_params/depth_camera_params.hpp"
#include "env/sensor_params/lidar_params.hpp"
#include "planners/planner.hpp"

namespace peacock::planners::common {

/// The scenario's sensor as a view volume for visibility gains.
/// Camera: optical axis = body x rotated by camera.mount_rotation (camera frame: x optical,
/// z image up, y image left), the image rectangle from hfov/vfov (pinhole), a point seen when
/// its depth along the axis is at least min_range and its Euclidean distance at most `range`
/// (NBVP's gain range is a sphere radius).
/// LiDAR (`panoramic`): every azimuth, elevations between the lowest and the highest beam
/// (the scan is level with the body, so yaw does not matter), distance in [min_range, range].
struct Frustum {
  Eigen::Matrix3d mount_rotation = Eigen::Matrix3d::Identity();
  double tan_half_hfov = 0.0;
  double tan_half_vfov = 0.0;
  double min_range = 0.0;
  double range = 0.0;
  bool panoramic = false;
  double min_elevation = 0.0;  // rad, panoramic only
  double max_elevation = 0.0;  // rad, panoramic only

  /// Throws std::invalid_argument unless 0 <= min_range < range and range is finite.
  static Frustum fromCamera(const env::DepthCameraParams& camera, double range);
  /// The LiDAR's beam span; the same range conditions.
  static Frustum fromLidar(const env::LidarParams& lidar, double range);
  /// The scenario's mapping sensor (context.sensor): the camera's frustum or the LiDAR's span.
  static Frustum fromSensor(const PlannerContext& context, double range);
  /// Whether point (world) is inside the frustum of the camera on a body at position with yaw.
  bool contains(const Eigen::Vector3d& position, double yaw, const Eigen::Vector3d& point) const;
  /// World-frame box holding the whole frustum from (position, yaw).
  env::Aabb bounds(const Eigen::Vector3d& position, double yaw) const;
};

/// The scenario sensor's maximum range (the camera's or the LiDAR's max_range).
double sensorRange(const PlannerContext& context);

/// How a line of sight treats unknown cells: NBVP's gain sees through them (the cell behind
/// may be free), FUEL's viewpoint coverage (FrontierFinder::countVisibleCells) does not (a
/// ray through unknown space promises nothing).
enum class UnknownCells { transparent, blocking };

/// True if the segment from `from` to the centre of the map cell holding `to` crosses no
/// occupied cell (and, with UnknownCells::blocking, no unknown cell) before that target cell
/// (the target cell itself may be anything; the cell holding `from` is checked too). Cells are
/// the map's voxels (octree depth 16), traversed exactly (Amanatides-Woo). `lookups`, if given,
/// is increased per cell queried.
bool lineOfSight(const env::OccupancyMap& map, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to, UnknownCells unknown, std::uint64_t* lookups = nullptr);
/// lineOfSight with UnknownCells::transparent (NBVP's gain).
bool lineOfSight(const env::OccupancyMap& map, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to, std::uint64_t* lookups = nullptr);

/// Weight per cell kind (NBVP's exploration.yaml: unknown 1, free 0, occupied 0).
struct GainWeights {
  double unknown = 1.0;
  double free = 0.0;
  double occupied = 0.0;
};

struct GainResult {
  double gain = 0.0;                // sum of weight * cell volume (m^3)
  std::uint64_t cells_visited = 0;  // cells inside the frustum and the bounds
  std::uint64_t rays_cast = 0;      // line-of-sight tests (only for kinds of non-zero weight)
  std::uint64_t map_lookups = 0;    // octree queries, cell states and rays together
  // Cells in line of sight, by kind; kinds of zero weight are neither ray-cast nor counted.
  std::uint64_t unknown_cells = 0, free_cells = 0, occupied_cells = 0;
};

/// Sum over map cells (map resolution, depth 16) whose centres are inside the frustum from
/// (position, yaw), inside `bounds` (the map bounds: outside can never be observed) and in line
/// of sight from position: weight of the cell's kind * cell volume.
GainResult visibilityGain(const env::OccupancyMap& map, const Eigen::Vector3d& position, double yaw,
                          const Frustum& frustum, const env::Aabb& bounds,
                          const GainWeights& weights);

}  // namespace peacock::planners::common
