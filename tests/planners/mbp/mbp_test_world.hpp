#pragma once

// Hand-built maps for the MBP tests: a known free hall [0, 20] x [0, 8] x [0, 4] m with
// unknown space around it, an optional wall across it and an optional unknown pocket.

#include <cmath>

#include "planners/planner.hpp"
#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners::testing {

inline PlannerContext mbpContext(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  PlannerContext c;
  c.map_bounds = {lo, hi};
  c.flight_volume = {{lo + Eigen::Vector3d(0, 0, 1.0), hi - Eigen::Vector3d(0, 0, 0.5)}};
  c.vehicle_radius = 0.35;
  c.map_resolution = 0.5;
  c.max_speed = 2.5;
  c.max_acceleration = 10.0;
  c.seed = 11;
  c.sensor = env::SensorKind::lidar;
  c.lidar.max_range = 20.0;
  return c;
}

struct MbpHall {
  env::OccupancyMap map{common::testing::handMapParams()};
  PlannerContext context = mbpContext({-10, -10, 0}, {30, 18, 4});

  // wall_x > 0: an occupied wall over the whole hall's width and height at x in [wall_x,
  // wall_x + 0.5]. The hall's cells with x > free_to_x stay unknown.
  explicit MbpHall(double wall_x = -1.0, double free_to_x = 20.0) {
    for (double x = 0.25; x < 20.0; x += 0.5)
      for (double y = 0.25; y < 8.0; y += 0.5)
        for (double z = 0.25; z < 4.0; z += 0.5) {
          if (wall_x > 0.0 && x > wall_x && x < wall_x + 0.5) {
            common::testing::markOccupied(map, {x, y, z});
          } else if (x < free_to_x) {
            common::testing::markFree(map, {x, y, z});
          }
        }
  }
};

}  // namespace peacock::planners::testing
