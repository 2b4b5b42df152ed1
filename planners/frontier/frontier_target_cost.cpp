#include "planners/frontier/frontier_target_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace peacock::planners {

double yawDifference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2.0 * std::numbers::pi);
  return std::min(d, 2.0 * std::numbers::pi - d);
}

double targetCost(TargetChoice choice, const TargetCostInput& in, double path_length,
                  double max_speed, double max_yaw_rate, double w_dir) {
  if (choice == TargetChoice::nearest) return path_length;
  double position_cost = path_length / max_speed;
  const Eigen::Vector3d direction = in.to - in.from;
  if (in.velocity.norm() > 1e-3 && direction.norm() > 1e-9) {
    const double c = std::clamp(in.velocity.normalized().dot(direction.normalized()), -1.0, 1.0);
    position_cost += w_dir * std::acos(c);
  }
  const double yaw_cost = yawDifference(in.target_yaw, in.yaw) / max_yaw_rate;
  return std::max(position_cost, yaw_cost);
}

}  // namespace peacock::planners
