#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "planners/frontier/frontier_grid.hpp"

namespace peacock::planners {

/// A group of frontier cells the planner treats as one target.
struct FrontierCluster {
  std::vector<std::size_t> cells;       // FrontierGrid indices, in discovery order
  std::vector<Eigen::Vector3d> points;  // their centres, same order
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
};

/// A cluster of the given cells (points and mean filled from the grid).
FrontierCluster makeCluster(const FrontierGrid& grid, std::vector<std::size_t> cells);

/// Splits a cluster in two along its principal horizontal axis (the eigenvector of the
/// largest eigenvalue of the 2x2 covariance of the cells' x, y) through its mean, recursively,
/// while any cell is farther than split_distance (horizontally) from its cluster's mean
/// (FUEL splitHorizontally). Returns the cluster itself when no split is needed.
std::vector<FrontierCluster> splitCluster(const FrontierGrid& grid, FrontierCluster cluster,
                                          double split_distance);

/// The 26-connected components of the grid's frontier cells, seeded in ascending index order
/// (deterministic), without those of fewer than min_cells cells, each then split by
/// splitCluster(). The pieces of a split keep their size even below min_cells (as FUEL).
std::vector<FrontierCluster> clusterFrontiers(const FrontierGrid& grid, int min_cells,
                                              double split_distance);

}  // namespace peacock::planners
