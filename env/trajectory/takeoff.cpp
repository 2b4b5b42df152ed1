#include "env/trajectory/takeoff.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

constexpr double kMinClimb = 1e-3;                // m
constexpr double kPeakSpeedFactor = 35.0 / 16.0;  // max of s'(u) for the polynomial below

void requirePositive(const char* field, double value) {
  requirePositiveNumber("", 0, std::string("takeoff.") + field, value);
}

}  // namespace

Takeoff::Takeoff(const VehicleState& start, TakeoffParams params) : params_(params) {
  if (!std::isfinite(params_.altitude)) {
    throw InputError("", 0, "takeoff.altitude", "expected a finite number");
  }
  requirePositive("climb_speed", params_.climb_speed);
  requirePositive("position_tolerance", params_.position_tolerance);
  requirePositive("speed_tolerance", params_.speed_tolerance);
  requirePositive("max_settle_time", params_.max_settle_time);
  if (!start.position.allFinite() || !std::isfinite(start.yaw)) {
    throw InputError("", 0, "start", "expected a finite start position and yaw");
  }

  hover_point_ = Eigen::Vector3d(start.position.x(), start.position.y(), params_.altitude);
  const double dz = params_.altitude - start.position.z();
  std::vector<PolynomialSegment> segments;
  auto withYaw = [&](PolynomialSegment s) {
    s.explicit_yaw = true;
    s.yaw_coefficients(0) = start.yaw;
    return s;
  };
  if (std::abs(dz) >= kMinClimb) {
    climb_duration_ = kPeakSpeedFactor * std::abs(dz) / params_.climb_speed;
    const double T = climb_duration_;
    PolynomialSegment climb;
    climb.duration = T;
    climb.coefficients.col(0) = start.position;
    // Rest-to-rest minimum snap in normalized time, coefficient of u^k divided by T^k.
    const double unit[8] = {0, 0, 0, 0, 35.0, -84.0, 70.0, -20.0};
    for (int k = 4; k < 8; ++k) climb.coefficients(2, k) = dz * unit[k] / std::pow(T, k);
    segments.push_back(withYaw(climb));
  }
  PolynomialSegment hover;
  hover.duration = params_.max_settle_time;
  hover.coefficients.col(0) = segments.empty() ? Eigen::Vector3d(start.position) : hover_point_;
  segments.push_back(withYaw(hover));
  if (segments.size() == 1) hover_point_ = start.position;
  trajectory_ = Trajectory(std::move(segments));
}

bool Takeoff::settled(double t, const VehicleState& state) const {
  if (t < climb_duration_) return false;
  if (t >= climb_duration_ + params_.max_settle_time) return true;
  return (state.position - hover_point_).norm() < params_.position_tolerance &&
         state.velocity.norm() < params_.speed_tolerance;
}

}  // namespace peacock::env
