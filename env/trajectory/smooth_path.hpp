#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/trajectory.hpp"

namespace peacock::env {

/// The limits a smoothed path keeps (a planner's: planners::limitsOf(PlannerContext)).
struct MotionLimits {
  double max_speed = 5.0;                   // m/s
  double max_acceleration = 10.0;           // m/s^2
  double max_yaw_rate = 3.141592653589793;  // rad/s
};

/// How smoothPath gives each leg its first time before scaling.
enum class TimeAllocation {
  // Every leg the rest-to-rest trapezoid time: interior waypoints are passed at about the legs'
  // average speeds of such profiles (a 3 m leg at 5 m/s and 10 m/s^2: 2.7 m/s).
  rest_to_rest,
  // Each leg at max_speed, plus the trapezoid's extra time only where speed must change: from
  // the start's speed up to max_speed on the first leg, down to rest on the last. A path flown
  // through its waypoints (planners/common/waypoint_execution) then cruises near max_speed.
  cruise,
};

struct SmoothPathOptions {
  TimeAllocation allocation = TimeAllocation::rest_to_rest;
  // With final_yaw: the turn ends at the end of this many segments (or of the first later
  // segment by which the yaw-rate limit allows it), holding final_yaw after. 0 = over the
  // whole trajectory. A planner that replans at a waypoint turns there, not at the path's end.
  std::size_t yaw_segments = 0;
};

/// Minimum-snap piecewise trajectory (one min_snap degree-7 segment per waypoint
/// pair) from `start` through the waypoints, ending at rest at the last one. A first waypoint
/// within 1e-6 m of start.position is skipped (callers may pass the branch root).
///
/// Interior waypoints: velocity along the bisector of the two legs, of magnitude the mean of
/// the two legs' average speeds times the cosine of half the turn (zero for a reversal), zero
/// acceleration and jerk; each segment's boundary states are shared, so position, velocity,
/// acceleration and jerk are continuous at every joint by construction.
///
/// Time: each leg gets the rest-to-rest trapezoidal time for the limits; then all times are
/// scaled up together until the peak speed and acceleration (sampled, 64 samples per segment,
/// with 2% margin) are within the limits (or no worse than the start's own speed and
/// acceleration when those already exceed them), by at most 2x per round and 40 rounds, and
/// until the yaw turn fits the yaw-rate limit. When longer times stop helping (a fast start
/// heading away from the waypoints: the overshoot grows with time), the least-violating timing
/// found is kept: callers that need the limits check samplePeaks().
///
/// Yaw: with final_yaw, explicit yaw over the whole trajectory from start_yaw to final_yaw the
/// short way round, a quintic smoothstep in time (rest to rest, peak rate 15/8 turn / T);
/// without it, the segments leave yaw to the yaw policy (face the direction of travel).
///
/// Throws std::invalid_argument on empty waypoints, non-finite input or non-positive limits.
Trajectory smoothPath(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start,
                      double start_yaw, std::optional<double> final_yaw,
                      const MotionLimits& limits);
/// Whether smoothPath skips waypoints[0]: within 1e-6 m of start.position, with more after it.
bool skipsFirstWaypoint(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start);

/// The same with a time allocation and a yaw horizon (the overload above uses the defaults).
Trajectory smoothPath(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start,
                      double start_yaw, std::optional<double> final_yaw, const MotionLimits& limits,
                      const SmoothPathOptions& options);

/// The part of `trajectory` from time t (clamped to its duration) on, re-timed to start at 0:
/// a planner that keeps flying its previous plan hands this over. At the end: a short hold.
/// Throws std::invalid_argument on an empty trajectory.
Trajectory trajectoryFrom(const Trajectory& trajectory, double t);

/// Peak speed and acceleration of a trajectory sampled every dt seconds (tests, planners).
struct TrajectoryPeaks {
  double speed = 0.0;
  double acceleration = 0.0;
  double yaw_rate = 0.0;  // explicit-yaw segments only
};
TrajectoryPeaks samplePeaks(const Trajectory& trajectory, double dt);

/// Whether `trajectory`, flown from `start`, keeps the speed and acceleration limits: its peaks
/// sampled every 0.01 s are no higher than each limit, or than the start's own speed or
/// acceleration when that is already above it (a planner cannot undo the state it inherits).
/// Yaw rate is not checked here: smoothPath times explicit yaw within its limit.
bool withinLimits(const Trajectory& trajectory, const BoundaryState& start,
                  const MotionLimits& limits);

}  // namespace peacock::env
