#include "planners/mbp/motion_primitive.hpp"

#include <algorithm>
#include <stdexcept>

namespace peacock::planners {
namespace {

constexpr double kHoldTime = 0.1;  // s, a braking "trajectory" from rest

env::PolynomialSegment quadratic(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                 const Eigen::Vector3d& a, double duration) {
  env::PolynomialSegment s;
  s.duration = duration;
  s.coefficients.col(0) = p;
  s.coefficients.col(1) = v;
  s.coefficients.col(2) = 0.5 * a;
  return s;
}

}  // namespace

PrimitiveState integrateStep(const PrimitiveState& from, const Eigen::Vector3d& a, double dt,
                             double max_speed) {
  PrimitiveState next;
  next.velocity = from.velocity + a * dt;
  const double speed = next.velocity.norm();
  if (speed > max_speed) next.velocity *= max_speed / speed;
  next.acceleration = (next.velocity - from.velocity) / dt;
  next.position = from.position + 0.5 * (from.velocity + next.velocity) * dt;
  return next;
}

env::Trajectory primitiveTrajectory(const std::vector<PrimitiveState>& states, double dt) {
  if (states.size() < 2) throw std::invalid_argument("primitiveTrajectory: needs 2 states");
  std::vector<env::PolynomialSegment> segments;
  segments.reserve(states.size() - 1);
  for (std::size_t i = 1; i < states.size(); ++i) {
    segments.push_back(
        quadratic(states[i - 1].position, states[i - 1].velocity, states[i].acceleration, dt));
  }
  return env::Trajectory(std::move(segments));
}

double brakingTime(const PrimitiveState& from, double deceleration) {
  return from.velocity.norm() / deceleration;
}

Eigen::Vector3d brakingPosition(const PrimitiveState& from, double deceleration, double t) {
  const double speed = from.velocity.norm();
  if (speed <= 0.0) return from.position;
  const double tt = std::clamp(t, 0.0, speed / deceleration);
  const Eigen::Vector3d dir = from.velocity / speed;
  return from.position + from.velocity * tt - 0.5 * deceleration * tt * tt * dir;
}

env::Trajectory brakingTrajectory(const PrimitiveState& from, double deceleration) {
  const double speed = from.velocity.norm();
  if (speed <= 1e-9) {
    return env::Trajectory(
        {quadratic(from.position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kHoldTime)});
  }
  const Eigen::Vector3d a = -deceleration * from.velocity / speed;
  return env::Trajectory({quadratic(from.position, from.velocity, a, speed / deceleration)});
}

}  // namespace peacock::planners
