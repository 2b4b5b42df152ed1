#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "env/vehicle/quadrotor_params.hpp"

namespace peacock::env {

/// Collective thrust along body z (N) and body torques (N m).
struct ControlInput {
  double thrust = 0.0;
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// Full 6-DoF rigid-body state of the quadrotor, z up, body z along the thrust.
struct RigidBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body to world
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();    // rad/s, body
  // Thrust and torques acting on the body: the clamped command, or with motor lag on, the
  // first-order-lagged state that follows it.
  ControlInput applied;

  /// False once any component is NaN or infinite (the step diverged or was fed NaN).
  bool finite() const;
};

/// Quadrotor rigid-body dynamics (Lee, Leok, McClamroch 2010, Eq. 2-5 with z up):
///   p' = v,  v' = (f/m) R e3 - g e3,  R' = R hat(Omega),  J Omega' = M - Omega x J Omega,
/// plus f' = (f_cmd - f)/tau and M' = (M_cmd - M)/tau when a motor time constant tau > 0.
/// Integrated with classic RK4 at the fixed physics step, the command held over the step;
/// R is re-orthonormalised after every step. No ground contact: crashes are the collision
/// checker's business. The model (params) is constant; step() allocates nothing.
class QuadrotorDynamics {
 public:
  /// Throws InputError for invalid params (QuadrotorParams::problems()).
  explicit QuadrotorDynamics(const QuadrotorParams& params);

  const QuadrotorParams& params() const { return params_; }
  double dt() const { return params_.physics_step; }

  /// Thrust clamped to [min_thrust, max_thrust], each torque to +-max_torque. NaN passes
  /// through (so the caller can detect it).
  ControlInput clamp(const ControlInput& command) const;

  /// Advances state by one physics step under the (clamped) command.
  void step(RigidBodyState& state, const ControlInput& command) const;

  /// World-frame linear acceleration of state under its applied input.
  Eigen::Vector3d acceleration(const RigidBodyState& state) const;

 private:
  struct Derivative;
  Derivative derivative(const RigidBodyState& s, const ControlInput& command) const;

  QuadrotorParams params_;
  Eigen::Vector3d inverse_inertia_;
};

/// One Newton step of the polar decomposition, R <- R (3 I - R^T R) / 2: restores
/// orthonormality to second order in the drift, symmetric in the three axes.
Eigen::Matrix3d reorthonormalized(const Eigen::Matrix3d& rotation);

}  // namespace peacock::env
