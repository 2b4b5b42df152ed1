#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"

namespace peacock::planners {

/// The map's finest cells (octree depth 16) around one planning cycle's tree, read from the
/// octree lazily and at most once each: a tree of hundreds of vertices casts gain rays and
/// vehicle checks through the same cells many times. Cells outside the box are read from the
/// map every time. The map must not change between reset() and the last query.
class LocalCells {
 public:
  /// Forgets every cached cell; `box` is where cells are cached (clamped to a size that keeps
  /// the cache below 2^24 cells), `resolution` must be the map's.
  void reset(const env::OccupancyMap& map, const env::Aabb& box, double resolution);

  /// State of the cell containing p.
  env::CellState state(const Eigen::Vector3d& p) const { return state(cellOf(p)); }
  env::CellState state(const Eigen::Vector3i& cell) const;
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  Eigen::Vector3d cellCentre(const Eigen::Vector3i& cell) const;
  double resolution() const { return resolution_; }

  std::uint64_t octreeLookups() const { return octree_lookups_; }  // map.state() calls
  std::uint64_t queries() const { return queries_; }               // state() calls

 private:
  const env::OccupancyMap* map_ = nullptr;
  double resolution_ = 0.5;
  Eigen::Vector3i first_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  // 0 = not read yet, else 1 + env::CellState.
  mutable std::vector<std::uint8_t> cells_;
  mutable std::uint64_t octree_lookups_ = 0;
  mutable std::uint64_t queries_ = 0;
};

}  // namespace peacock::planners
