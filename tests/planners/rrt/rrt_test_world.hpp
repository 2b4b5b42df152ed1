#pragma once

// A hand-built room for the RRT tests: free [0, 8] x [0, 6] x [0, 3] with a wall at
// x in [4, 4.5] for y in [0, 4] (a 2 m gap at y in [4, 6]); unknown outside the room and in an
// unknown pocket [6, 8] x [0, 2] x [0, 3] behind the wall.

#include "planners/planner.hpp"
#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners::testing {

struct RrtRoom {
  env::OccupancyMap map{common::testing::handMapParams()};
  PlannerContext context;

  explicit RrtRoom(bool with_unknown_pocket = true) {
    for (double x = 0.25; x < 8.0; x += 0.5)
      for (double y = 0.25; y < 6.0; y += 0.5)
        for (double z = 0.25; z < 3.0; z += 0.5) {
          const bool wall = x > 4.0 && x < 4.5 && y < 4.0;
          const bool pocket = with_unknown_pocket && x > 6.0 && y < 2.0;
          if (wall) {
            common::testing::markOccupied(map, {x, y, z});
          } else if (!pocket) {
            common::testing::markFree(map, {x, y, z});
          }
        }
    context.map_bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(8, 6, 3)};
    context.flight_volume = {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(8, 6, 3)}};
    context.vehicle_radius = 0.35;
    context.map_resolution = 0.5;
    context.max_speed = 5.0;
    context.max_acceleration = 10.0;
    context.max_yaw_rate = 3.14;
    context.camera.hfov_deg = 60.0;
    context.camera.vfov_deg = 45.0;
    context.camera.min_range = 0.11;
    context.camera.max_range = 15.0;
    context.seed = 17;
  }
};

}  // namespace peacock::planners::testing
