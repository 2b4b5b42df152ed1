#pragma once

#include <Eigen/Core>

#include "env/occupancy_map.hpp"

// Hand-built maps for the frontier tests, cell by cell through ScanFrames. With max_range
// 0.3 m (less than one 0.5 m leaf from its centre past the next face), a frame from a leaf
// centre whose only ray has no hit clears exactly that leaf, and a frame whose origin and hit
// are the same point marks exactly that leaf occupied.
namespace peacock::planners::frontier_test {

inline env::MapParams handMapParams() {
  env::MapParams p;
  p.max_range = 0.3;
  return p;
}

inline Eigen::Vector3d cellCentre(const Eigen::Vector3i& c, double res = 0.5) {
  return (c.cast<double>().array() + 0.5) * res;
}

inline void markFree(env::OccupancyMap& map, const Eigen::Vector3i& c) {
  env::ScanFrame f;
  f.origin = cellCentre(c);
  f.free_ray_ends = {f.origin + Eigen::Vector3d(100.0, 0.0, 0.0)};
  map.insert(f);
}

inline void markOccupied(env::OccupancyMap& map, const Eigen::Vector3i& c) {
  env::ScanFrame f;
  f.origin = cellCentre(c);
  f.hits = {f.origin};
  for (int i = 0; i < 3; ++i) map.insert(f);  // enough hits to win over earlier misses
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
