#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"

namespace peacock::planners {

/// The map's finest cells (map resolution, octree depth 16) whose centres lie inside the map
/// bounds, as a dense array, and which of them are frontier cells: known free, centre inside
/// the flight volume, and at least one of the 6 face neighbours unknown. A neighbour outside
/// the map bounds is never unknown (it can never be observed, so it must not make frontiers;
/// FUEL reads outside-the-map the same way).
///
/// update() is a full pass: every octree leaf inside the bounds is written into the array,
/// then every cell is tested. BM_FrontierDetect measures it on the maze (docs/planners/frontier.md
/// "Frontier baseline"): cheap enough per cycle that no incremental bookkeeping is needed.
class FrontierGrid {
 public:
  /// resolution must equal the map's; throws std::invalid_argument on invalid bounds or a
  /// non-positive resolution.
  FrontierGrid(const env::Aabb& map_bounds, const std::vector<env::Aabb>& flight_volume,
               double resolution);

  /// Reads the map (full pass) and recomputes the frontier cells. Throws std::invalid_argument
  /// when the map's resolution differs from the grid's.
  void update(const env::OccupancyMap& map);

  const Eigen::Vector3i& dims() const { return dims_; }
  std::size_t cellCount() const { return states_.size(); }
  double resolution() const { return resolution_; }

  /// Index of the cell containing p, or nullopt outside the grid.
  std::optional<std::size_t> indexOf(const Eigen::Vector3d& p) const;
  /// Integer coordinates (0..dims-1) of a cell index, and back.
  Eigen::Vector3i coordinates(std::size_t index) const;
  std::size_t index(const Eigen::Vector3i& c) const {
    return (static_cast<std::size_t>(c.z()) * static_cast<std::size_t>(dims_.y()) +
            static_cast<std::size_t>(c.y())) *
               static_cast<std::size_t>(dims_.x()) +
           static_cast<std::size_t>(c.x());
  }
  bool inside(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
  }
  Eigen::Vector3d centre(std::size_t index) const;

  env::CellState state(std::size_t index) const {
    return static_cast<env::CellState>(states_[index]);
  }
  bool isFrontier(std::size_t index) const { return frontier_[index] != 0; }
  /// Frontier cells of the latest update(), ascending by index (a deterministic order).
  const std::vector<std::size_t>& frontierCells() const { return frontier_cells_; }
  /// Octree leaves read by the latest update().
  std::uint64_t leavesRead() const { return leaves_read_; }

 private:
  double resolution_;
  Eigen::Vector3i first_;  // integer cell coordinate (floor(x / resolution)) of cell (0, 0, 0)
  Eigen::Vector3i dims_;
  std::vector<std::uint8_t> states_;    // env::CellState per cell
  std::vector<std::uint8_t> flyable_;   // centre inside the flight volume
  std::vector<std::uint8_t> frontier_;  // of the latest update()
  std::vector<std::size_t> frontier_cells_;
  std::uint64_t leaves_read_ = 0;
};

}  // namespace peacock::planners
