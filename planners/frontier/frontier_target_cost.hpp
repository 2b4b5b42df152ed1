#pragma once

#include <Eigen/Core>

#include "planners/frontier/frontier_params.hpp"

namespace peacock::planners {

/// What a target's cost depends on, from the vehicle's start.
struct TargetCostInput {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double target_yaw = 0.0;
};

/// The cost of reaching a target along a path of the given length:
/// - nearest: the path length (m);
/// - fuel_cost: FUEL's greedy cost (ViewNode::computeCost), in s:
///   max(length / max_speed + w_dir * angle(velocity, to - from), |yaw change| / max_yaw_rate),
///   the heading term only when moving. FUEL orders all clusters by a TSP over these costs; a
///   baseline that commits only to the next target needs the first leg only, so no TSP.
/// Both grow with the length, so the straight-line distance gives a lower bound
/// (targetCost(..., |to - from|)) that lets the planner try paths cheapest-bound first.
double targetCost(TargetChoice choice, const TargetCostInput& in, double path_length,
                  double max_speed, double max_yaw_rate, double w_dir);

/// |a - b| wrapped to [0, pi].
double yawDifference(double a, double b);

}  // namespace peacock::planners
