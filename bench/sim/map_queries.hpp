#pragma once

#include <cstdint>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"

namespace peacock::bench {

/// How many of the map's finest cells (map resolution) with centres inside a box are in each
/// state.
struct CellCounts {
  std::uint64_t unknown = 0;
  std::uint64_t free = 0;
  std::uint64_t occupied = 0;
};

/// The cells whose centres lie in box: centres at (k + 1/2) * resolution, as the octree's
/// voxels. Throws std::invalid_argument for a box that is not valid() or holds more than
/// 10^8 cells (a query that would run for minutes).
CellCounts countCells(const env::OccupancyMap& map, const env::Aabb& box);

/// The frontier cells the frontier planner would see (planners::FrontierGrid: known free,
/// centre inside the flight volume, a face neighbour unknown), as cell centres in index order.
std::vector<Eigen::Vector3d> frontierCells(const env::OccupancyMap& map,
                                           const env::Aabb& map_bounds,
                                           const std::vector<env::Aabb>& flight_volume);

}  // namespace peacock::bench
