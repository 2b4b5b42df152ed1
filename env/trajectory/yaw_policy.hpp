#pragma once

#include <Eigen/Core>
#include <numbers>

#include "env/trajectory/trajectory.hpp"

namespace peacock::env {

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

/// Heading of the body x-axis projected on the horizontal plane, rad.
double headingOf(const Eigen::Matrix3d& rotation);

/// Settings of the yaw reference policy.
struct YawPolicyParams {
  // rad/s. 180 deg/s: Peacock's candidates turn by up to 60 deg within one 1 s step, often
  // twice in a row; at 90 deg/s the forward camera (60 deg horizontal FoV) fell 45 deg behind
  // the direction of travel on the maze and the vehicle flew into walls it had not seen.
  double max_yaw_rate = std::numbers::pi;
  // m/s. Below this horizontal speed the direction of travel is noise: hold the last yaw.
  double min_horizontal_speed = 0.1;
};

/// Yaw reference for the forward-looking camera: face the direction of horizontal velocity,
/// pass explicit-yaw segments through, hold the previous yaw when (almost) hovering or climbing
/// vertically, and limit the yaw rate in every case. Stateful: call step() once per physics step.
class YawPolicy {
 public:
  /// Throws InputError for a non-finite or non-positive max_yaw_rate, a negative or non-finite
  /// min_horizontal_speed, or a non-finite initial yaw.
  explicit YawPolicy(double initial_yaw, YawPolicyParams params = {});

  /// Advances by dt (s, finite, >= 0) towards the target yaw of ref and returns the commanded
  /// yaw, wrapped to (-pi, pi]. Turns the short way round; a non-finite reference yaw or
  /// velocity holds the previous yaw (the simulator reports the bad reference itself).
  double step(const ReferenceSample& ref, double dt);

  double yaw() const { return yaw_; }
  void reset(double yaw);
  const YawPolicyParams& params() const { return params_; }

 private:
  YawPolicyParams params_;
  double yaw_ = 0.0;
};

}  // namespace peacock::env
