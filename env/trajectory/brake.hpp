#pragma once

#include <Eigen/Core>

#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "env/trajectory/trajectory.hpp"

namespace peacock::env {

/// Stopping distances a planner tries for a brake, shortest first, in |v|^2 / max_acceleration
/// (0.5 is the constant-deceleration minimum; a minimum-snap stop from rest acceleration within
/// the limit needs about 0.9, and shorter ones overshoot).
inline constexpr double kBrakeDistanceFactors[] = {0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0};

/// A stop from `start` (position and its derivatives: a moving reference) straight along its
/// velocity: smoothPath to rest at distance_factor * |v|^2 / max_acceleration ahead, holding
/// start_yaw (explicit yaw). 0.5 is the constant-deceleration minimum, which a smooth profile
/// within the acceleration limit cannot reach; callers try several factors and check each
/// candidate against the map and samplePeaks(). A start at rest stops where it is.
/// Throws std::invalid_argument as smoothPath does.
Trajectory brakeToRest(const BoundaryState& start, double start_yaw, double distance_factor,
                       const MotionLimits& limits);

/// `position` held at rest with explicit `yaw` for `duration` seconds (> 0, else
/// std::invalid_argument): a planner that waits a cycle hands this over.
Trajectory holdAt(const Eigen::Vector3d& position, double yaw, double duration);

}  // namespace peacock::env
