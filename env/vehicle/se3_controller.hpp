#pragma once

#include <Eigen/Core>

#include "env/trajectory/trajectory.hpp"
#include "env/vehicle/quadrotor_dynamics.hpp"
#include "env/vehicle/quadrotor_params.hpp"

namespace peacock::env {

/// Attitude, body rates and body angular acceleration that realise a desired thrust vector
/// F (world, z up) and yaw, with the construction of Lee et al. 2010:
///   b3 = F/|F|, b2 = b3 x b1c / |b3 x b1c| with b1c = (cos yaw, sin yaw, 0), b1 = b2 x b3.
/// Rates and angular accelerations are the exact derivatives of this construction given F',
/// F'' and the yaw rate, with the yaw acceleration taken as zero (differential flatness,
/// Mellinger and Kumar 2011): R^T b3' = Omega x e3 gives w_x, w_y and w_z = -b1 . b2'.
struct DesiredAttitude {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_acceleration = Eigen::Vector3d::Zero();
};

/// fallback: used for b3 when |F| is ~0 and for b1 when b3 is ~parallel to b1c.
DesiredAttitude desiredAttitude(const Eigen::Vector3d& force, const Eigen::Vector3d& force_rate,
                                const Eigen::Vector3d& force_acceleration, double yaw,
                                double yaw_rate, const Eigen::Matrix3d& fallback);

/// Geometric tracking controller on SE(3) (Lee, Leok, McClamroch, CDC 2010), z up, errors
/// taken as desired minus actual as in the paper's Section 3.3:
///   F = kx ep + kv ev + m g e3 + m a_d,   f = F . R e3,
///   M = -kR eR - kOmega eOmega + Omega x J Omega - J (hat(Omega) R^T Rd Omega_d - R^T Rd
///   Omega_d'),
/// eR = vee(Rd^T R - R^T Rd)/2, eOmega = Omega - R^T Rd Omega_d. Omega_d and Omega_d' come
/// from the reference jerk and snap (feed-forward only; the error terms' derivatives are
/// dropped, as is common practice). Fixed-size Eigen only: compute() never allocates.
class Se3Controller {
 public:
  /// Throws InputError for invalid params or gains (problems(params, gains)).
  Se3Controller(const QuadrotorParams& params, const ControllerGains& gains);

  /// Thrust and torques (unclamped; the dynamics clamps) to track ref with the given yaw.
  ControlInput compute(const RigidBodyState& state, const ReferenceSample& ref, double yaw,
                       double yaw_rate);

  /// Of the last compute(): desired attitude, position and rotation errors.
  const DesiredAttitude& desired() const { return desired_; }
  const Eigen::Vector3d& position_error() const { return position_error_; }
  const Eigen::Vector3d& rotation_error() const { return rotation_error_; }

 private:
  QuadrotorParams params_;
  ControllerGains gains_;
  DesiredAttitude desired_;
  Eigen::Vector3d position_error_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_error_ = Eigen::Vector3d::Zero();
};

}  // namespace peacock::env
