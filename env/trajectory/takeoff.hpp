#pragma once

#include "env/trajectory/trajectory.hpp"
#include "env/trajectory/vehicle_state.hpp"

namespace peacock::env {

/// Settings of the autonomous take-off that precedes exploration (paper Section 4: "after
/// autonomous take-off of two meters high altitude").
struct TakeoffParams {
  double altitude = 2.0;             // m, world z of the hover point (ground at z = 0)
  double climb_speed = 1.0;          // m/s, peak vertical speed of the climb
  double position_tolerance = 0.05;  // m, settled when |p - hover point| is below this ...
  double speed_tolerance = 0.1;      // m/s, ... and |v| below this
  double max_settle_time = 5.0;      // s after the climb: settled regardless (hover length)
};

/// Take-off reference: a vertical rest-to-rest degree-7 minimum-snap climb from the start pose
/// to (x0, y0, altitude), z(u) = z0 + dz (35u^4 - 84u^5 + 70u^6 - 20u^7), u = tau/T, with
/// T = (35/16) |dz| / climb_speed (its peak speed is 35/16 dz/T), then a hover segment of
/// max_settle_time. Yaw is explicit and held at the start heading. A climb shorter than 1 mm
/// is skipped (hover only).
class Takeoff {
 public:
  /// Throws InputError for non-finite or non-positive parameters (field "takeoff.*") or a
  /// non-finite start.
  Takeoff(const VehicleState& start, TakeoffParams params = {});

  const Trajectory& trajectory() const { return trajectory_; }
  const TakeoffParams& params() const { return params_; }
  double climb_duration() const { return climb_duration_; }
  const Eigen::Vector3d& hover_point() const { return hover_point_; }

  /// True once the climb is over (t is time since the take-off started) and either the state
  /// is within both tolerances of the hover point or max_settle_time has passed since.
  bool settled(double t, const VehicleState& state) const;

 private:
  TakeoffParams params_;
  Eigen::Vector3d hover_point_;
  double climb_duration_ = 0.0;
  Trajectory trajectory_;
};

}  // namespace peacock::env
