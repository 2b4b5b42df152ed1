#include "planners/frontier/frontier_clusters.hpp"

#include <cmath>
#include <deque>
#include <utility>

namespace peacock::planners {

FrontierCluster makeCluster(const FrontierGrid& grid, std::vector<std::size_t> cells) {
  FrontierCluster cluster;
  cluster.cells = std::move(cells);
  cluster.points.reserve(cluster.cells.size());
  for (std::size_t i : cluster.cells) {
    cluster.points.push_back(grid.centre(i));
    cluster.mean += cluster.points.back();
  }
  if (!cluster.cells.empty()) cluster.mean /= static_cast<double>(cluster.cells.size());
  return cluster;
}

std::vector<FrontierCluster> splitCluster(const FrontierGrid& grid, FrontierCluster cluster,
                                          double split_distance) {
  const Eigen::Vector2d mean = cluster.mean.head<2>();
  bool too_wide = false;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : cluster.points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    too_wide = too_wide || d.norm() > split_distance;
    covariance += d * d.transpose();
  }
  if (!too_wide) return {std::move(cluster)};

  // Principal axis of the symmetric 2x2 covariance in closed form (no iterative solver, so
  // the same cells always give the same axis): angle 0.5 * atan2(2 b, a - c).
  const double a = covariance(0, 0), b = covariance(0, 1), c = covariance(1, 1);
  const double angle = 0.5 * std::atan2(2.0 * b, a - c);
  const Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
  std::vector<std::size_t> first, second;
  for (std::size_t k = 0; k < cluster.cells.size(); ++k) {
    const double side = (cluster.points[k].head<2>() - mean).dot(axis);
    (side >= 0.0 ? first : second).push_back(cluster.cells[k]);
  }
  // A cell farther than split_distance from the mean always lies off the mean, so both halves
  // are non-empty unless the cells are degenerate; never recurse on an unchanged set.
  if (first.empty() || second.empty()) return {std::move(cluster)};
  std::vector<FrontierCluster> out =
      splitCluster(grid, makeCluster(grid, std::move(first)), split_distance);
  std::vector<FrontierCluster> rest =
      splitCluster(grid, makeCluster(grid, std::move(second)), split_distance);
  for (FrontierCluster& piece : rest) out.push_back(std::move(piece));
  return out;
}

std::vector<FrontierCluster> clusterFrontiers(const FrontierGrid& grid, int min_cells,
                                              double split_distance) {
  std::vector<FrontierCluster> clusters;
  std::vector<std::uint8_t> seen(grid.cellCount(), 0);
  std::deque<std::size_t> queue;
  for (std::size_t seed : grid.frontierCells()) {
    if (seen[seed] != 0) continue;
    std::vector<std::size_t> component;
    seen[seed] = 1;
    queue.push_back(seed);
    while (!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      component.push_back(i);
      const Eigen::Vector3i c = grid.coordinates(i);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
            if ((dx == 0 && dy == 0 && dz == 0) || !grid.inside(n)) continue;
            const std::size_t j = grid.index(n);
            if (seen[j] != 0 || !grid.isFrontier(j)) continue;
            seen[j] = 1;
            queue.push_back(j);
          }
    }
    if (static_cast<int>(component.size()) < min_cells) continue;
    for (FrontierCluster& piece :
         splitCluster(grid, makeCluster(grid, std::move(component)), split_distance)) {
      clusters.push_back(std::move(piece));
    }
  }
  return clusters;
}

}  // namespace peacock::planners
