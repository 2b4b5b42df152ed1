#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "env/trajectory/smooth_path.hpp"
#include "env/trajectory/trajectory.hpp"
#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/vehicle_check.hpp"

namespace peacock::planners {

/// The trajectory of a global re-positioning from rest at `start` along the graph path
/// `waypoints` (its target last): a min-snap curve (env::smoothPath) through the path's
/// own vertices, which keeps its speed at the joints, or, when that curve leaves known free
/// space, through waypoints at most `spacing` apart, which keeps it close to the checked graph
/// edges at the price of speed (every leg then starts and ends slow). A curve is accepted
/// only when every state (every 0.05 s and at the end) is Footprint::free for `check` with
/// its local box cleared: the path is flown to its end, far beyond the box of the cycle that
/// planned it, so leaving the flight volume, the map or known free space rejects it.
/// nullopt when neither curve is free.
std::optional<env::Trajectory> globalPath(const Eigen::Vector3d& start, double start_yaw,
                                          const std::vector<Eigen::Vector3d>& waypoints,
                                          const env::MotionLimits& limits, double spacing,
                                          const LocalCells& cells, VehicleCheck check);

/// The polyline from `start` through `points`, cut into pieces at most `spacing` long (the
/// points themselves kept).
std::vector<Eigen::Vector3d> subdivided(const Eigen::Vector3d& start,
                                        const std::vector<Eigen::Vector3d>& points, double spacing);

}  // namespace peacock::planners
