#pragma once

#include <Eigen/Core>
#include <vector>

#include "env/trajectory/trajectory.hpp"

namespace peacock::planners {

/// One integrated state of a motion primitive. `acceleration` is the constant acceleration of
/// the step that ended here (zero at a root): position, velocity and acceleration together
/// are an exact piecewise-quadratic trajectory.
struct PrimitiveState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// One step of dt under the commanded acceleration `a`, the speed clipped to max_speed.
/// MBP (mbtree.cpp) clips the new velocity but integrates the position with the unclipped
/// acceleration, so its states fly faster than max_speed; here the step's acceleration is the
/// one that reaches the clipped velocity (a radial projection onto the speed ball, never larger
/// than |a|), and the position follows it exactly: |v| <= max_speed over the whole step.
PrimitiveState integrateStep(const PrimitiveState& from, const Eigen::Vector3d& a, double dt,
                             double max_speed);

/// The exact trajectory through `states` (states[0] is where it starts; each next state is
/// one step of duration dt later under its own `acceleration`). Needs at least 2 states.
/// Throws std::invalid_argument otherwise.
env::Trajectory primitiveTrajectory(const std::vector<PrimitiveState>& states, double dt);

/// Constant deceleration `deceleration` against the velocity from `from` to rest, as a
/// trajectory of one quadratic segment (mbtree.cpp predict_hit's braking manoeuvre); from rest:
/// a short hold. Positions along it: brakingPosition.
env::Trajectory brakingTrajectory(const PrimitiveState& from, double deceleration);
Eigen::Vector3d brakingPosition(const PrimitiveState& from, double deceleration, double t);
double brakingTime(const PrimitiveState& from, double deceleration);

}  // namespace peacock::planners
