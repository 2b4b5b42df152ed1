#pragma once

#include <Eigen/Core>

#include "env/map/occupancy_map.hpp"
#include "tests/planners/common/hand_map.hpp"

// Hand-built maps for the frontier tests, cell by cell by integer cell index (0.5 m cells from
// the origin), through the shared hand-map frames of tests/planners/common/hand_map.hpp.
namespace peacock::planners::frontier_test {

using common::testing::handMapParams;

inline Eigen::Vector3d cellCentre(const Eigen::Vector3i& c, double res = 0.5) {
  return (c.cast<double>().array() + 0.5) * res;
}

inline void markFree(env::OccupancyMap& map, const Eigen::Vector3i& c) {
  common::testing::markFree(map, cellCentre(c));
}

inline void markOccupied(env::OccupancyMap& map, const Eigen::Vector3i& c) {
  common::testing::markOccupied(map, cellCentre(c));
}

// Every cell with integer coordinates in [lo, hi] (inclusive) free.
inline void markFreeBlock(env::OccupancyMap& map, const Eigen::Vector3i& lo,
                          const Eigen::Vector3i& hi) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) markFree(map, {x, y, z});
}

inline void markOccupiedBlock(env::OccupancyMap& map, const Eigen::Vector3i& lo,
                              const Eigen::Vector3i& hi) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) markOccupied(map, {x, y, z});
}

}  // namespace peacock::planners::frontier_test
