#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "env/trajectory/trajectory.hpp"

namespace peacock::env {

/// Reads waypoints from CSV: one "x,y,z" per line (metres, world frame); blank lines, lines
/// starting with '#' and one header line "x,y,z" are skipped. Throws InputError with the line.
std::vector<Eigen::Vector3d> loadWaypoints(const std::filesystem::path& file);

/// A smooth path through the waypoints at a cruise speed: one degree-7 minimum-snap segment
/// per leg, duration = leg length / speed, at rest at both ends, and at interior waypoints
/// moving at speed along the bisector of the two legs (zero acceleration and jerk), so
/// position and velocity are continuous. Needs at least two distinct consecutive points.
Trajectory waypointTrajectory(const std::vector<Eigen::Vector3d>& waypoints, double speed);

}  // namespace peacock::env
