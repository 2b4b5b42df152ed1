#pragma once

#include <Eigen/Core>

namespace peacock::env {

/// What the runner and the planners know of the vehicle at one instant (ground truth, as the
/// paper's simulation gives the controller ground-truth position and velocity).
struct VehicleState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body to world
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();    // rad/s, body frame
  double yaw = 0.0;                                        // rad, heading of body x-axis
};

}  // namespace peacock::env
