#include "env/trajectory/yaw_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::env {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

double headingOf(const Eigen::Matrix3d& rotation) {
  return std::atan2(rotation(1, 0), rotation(0, 0));
}

YawPolicy::YawPolicy(double initial_yaw, YawPolicyParams params) : params_(params) {
  if (!std::isfinite(params_.max_yaw_rate) || params_.max_yaw_rate <= 0.0) {
    throw InputError(
        "", 0, "yaw_policy.max_yaw_rate",
        "expected a finite number > 0 (rad/s), got " + std::to_string(params_.max_yaw_rate));
  }
  if (!std::isfinite(params_.min_horizontal_speed) || params_.min_horizontal_speed < 0.0) {
    throw InputError(
        "", 0, "yaw_policy.min_horizontal_speed",
        "expected a finite number >= 0 (m/s), got " + std::to_string(params_.min_horizontal_speed));
  }
  reset(initial_yaw);
}

void YawPolicy::reset(double yaw) {
  if (!std::isfinite(yaw)) throw InputError("", 0, "yaw", "expected a finite initial yaw");
  yaw_ = wrapAngle(yaw);
}

double YawPolicy::step(const ReferenceSample& ref, double dt) {
  if (!std::isfinite(dt) || dt < 0.0) {
    throw std::invalid_argument("YawPolicy::step: dt must be finite and >= 0, got " +
                                std::to_string(dt));
  }
  double target = yaw_;
  if (ref.explicit_yaw) {
    if (std::isfinite(ref.yaw)) target = ref.yaw;
  } else {
    const double vx = ref.velocity.x();
    const double vy = ref.velocity.y();
    const double speed = std::hypot(vx, vy);
    // Strictly above the threshold so a zero threshold still holds the yaw at rest.
    if (std::isfinite(speed) && speed > params_.min_horizontal_speed) target = std::atan2(vy, vx);
  }
  // Short way round, at most max_yaw_rate * dt per step.
  const double limit = params_.max_yaw_rate * dt;
  const double delta = std::clamp(wrapAngle(target - yaw_), -limit, limit);
  yaw_ = wrapAngle(yaw_ + delta);
  return yaw_;
}

}  // namespace peacock::env
