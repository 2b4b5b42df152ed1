#include "bench/sim/map_queries.hpp"

#include <cmath>
#include <stdexcept>

#include "planners/frontier/frontier_grid.hpp"

namespace peacock::bench {

CellCounts countCells(const env::OccupancyMap& map, const env::Aabb& box) {
  if (!box.valid()) throw std::invalid_argument("countCells: the box's max must exceed its min");
  const double r = map.params().resolution;
  // Cell k has its centre at (k + 0.5) r: the first and last k whose centre is in the box.
  const Eigen::Vector3d first = (box.min / r - Eigen::Vector3d::Constant(0.5)).array().ceil();
  const Eigen::Vector3d last = (box.max / r - Eigen::Vector3d::Constant(0.5)).array().floor();
  const Eigen::Vector3d extent = (last - first + Eigen::Vector3d::Ones()).cwiseMax(0.0);
  if (extent.prod() > 1e8)
    throw std::invalid_argument("countCells: the box holds more than 10^8 cells");
  CellCounts counts;
  for (double x = first.x(); x <= last.x(); ++x) {
    for (double y = first.y(); y <= last.y(); ++y) {
      for (double z = first.z(); z <= last.z(); ++z) {
        const Eigen::Vector3d centre =
            (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * r;
        switch (map.state(centre)) {
          case env::CellState::unknown:
            ++counts.unknown;
            break;
          case env::CellState::free:
            ++counts.free;
            break;
          case env::CellState::occupied:
            ++counts.occupied;
            break;
        }
      }
    }
  }
  return counts;
}

std::vector<Eigen::Vector3d> frontierCells(const env::OccupancyMap& map,
                                           const env::Aabb& map_bounds,
                                           const std::vector<env::Aabb>& flight_volume) {
  planners::FrontierGrid grid(map_bounds, flight_volume, map.params().resolution);
  grid.update(map);
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(grid.frontierCells().size());
  for (const std::size_t index : grid.frontierCells()) centres.push_back(grid.centre(index));
  return centres;
}

}  // namespace peacock::bench
