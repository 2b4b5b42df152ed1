#include "env/trajectory/brake.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace peacock::env {

Trajectory brakeToRest(const BoundaryState& start, double start_yaw, double distance_factor,
                       const MotionLimits& limits) {
  if (!std::isfinite(distance_factor) || distance_factor < 0.0) {
    throw std::invalid_argument("brakeToRest: distance_factor must be finite and >= 0");
  }
  if (!(limits.max_acceleration > 0.0)) {
    throw std::invalid_argument("brakeToRest: max_acceleration must be > 0");
  }
  const double speed = start.velocity.norm();
  const Eigen::Vector3d stop =
      start.position + start.velocity * (distance_factor * speed / limits.max_acceleration);
  return smoothPath({stop}, start, start_yaw, start_yaw, limits);
}

Trajectory holdAt(const Eigen::Vector3d& position, double yaw, double duration) {
  if (!std::isfinite(duration) || duration <= 0.0) {
    throw std::invalid_argument("holdAt: duration must be finite and > 0");
  }
  PolynomialSegment hold;
  hold.duration = duration;
  hold.coefficients.col(0) = position;
  hold.explicit_yaw = true;
  hold.yaw_coefficients[0] = yaw;
  return Trajectory({hold});
}

}  // namespace peacock::env
