#pragma once

// Hand-built occupancy maps for the planners/common tests (and the RRT tests): with max_range
// 0.3 m, a frame whose origin is a leaf centre and whose only ray has no hit clears exactly
// that leaf; a frame whose origin and hit are the same point marks exactly that leaf occupied.

#include <Eigen/Core>

#include "env/map/occupancy_map.hpp"

namespace peacock::planners::common::testing {

inline env::MapParams handMapParams() {
  env::MapParams p;
  p.max_range = 0.3;
  return p;
}

inline Eigen::Vector3d leafCentre(const Eigen::Vector3d& p, double res = 0.5) {
  return ((p / res).array().floor() + 0.5) * res;
}

inline void markFree(env::OccupancyMap& map, const Eigen::Vector3d& p) {
  env::ScanFrame f;
  f.origin = leafCentre(p);
  f.free_ray_ends = {f.origin + Eigen::Vector3d(100.0, 0.0, 0.0)};
  map.insert(f);
}

inline void markOccupied(env::OccupancyMap& map, const Eigen::Vector3d& p) {
  env::ScanFrame f;
  f.origin = leafCentre(p);
  f.hits = {f.origin};
  for (int i = 0; i < 3; ++i) map.insert(f);  // enough hits to win over earlier misses
}

// Every leaf whose centre lies in [lo, hi] (0.5 m leaves) free.
inline void markFreeBox(env::OccupancyMap& map, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi) {
  const Eigen::Vector3d first = leafCentre(lo);
  for (double x = first.x(); x <= hi.x(); x += 0.5)
    for (double y = first.y(); y <= hi.y(); y += 0.5)
      for (double z = first.z(); z <= hi.z(); z += 0.5) markFree(map, {x, y, z});
}

inline void markOccupiedBox(env::OccupancyMap& map, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
  const Eigen::Vector3d first = leafCentre(lo);
  for (double x = first.x(); x <= hi.x(); x += 0.5)
    for (double y = first.y(); y <= hi.y(); y += 0.5)
      for (double z = first.z(); z <= hi.z(); z += 0.5) markOccupied(map, {x, y, z});
}

}  // namespace peacock::planners::common::testing
