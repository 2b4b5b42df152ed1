#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "env/core/input_error.hpp"

namespace peacock::env {

/// Constant physical model of the simulated quadrotor (MuJoCo-style model, immutable while
/// flying). Mass and inertia are those of the PX4 SITL Gazebo "Iris" model (3DR Iris class,
/// 1.5 kg, Ixx = Iyy = 0.029125, Izz = 0.055225 kg m^2, read from a public copy of its URDF);
/// the paper flies a Gazebo quadrotor of this class but does not give its parameters. Limits
/// are our estimates for that airframe (see the comment on each field).
struct QuadrotorParams {
  double mass = 1.5;  // kg, Iris base_link mass
  Eigen::Vector3d inertia = Eigen::Vector3d(0.029125, 0.029125, 0.055225);  // kg m^2, diagonal
  double gravity = 9.81;                                                    // m/s^2
  double min_thrust = 0.0;               // N, rotors cannot push down
  double max_thrust = 2.0 * 1.5 * 9.81;  // N, thrust-to-weight 2 (about 7.4 N per rotor)
  // N m. Roll/pitch: two rotors at about 0.22 m lever differing by about 4.5 N; yaw: rotor
  // drag torque with a moment constant of about 0.016 m (RotorS' Iris value). Estimates.
  Eigen::Vector3d max_torque = Eigen::Vector3d(2.0, 2.0, 0.3);
  double motor_time_constant = 0.0;   // s, first-order lag of thrust and torques; 0 = off
  double physics_step = 1.0 / 500.0;  // s, fixed RK4 step (500 Hz)

  /// Every problem with these values alone (non-finite, negative, inconsistent limits).
  std::vector<InputError> problems(const std::string& source = "") const;
};

/// Gains of the geometric tracking controller on SE(3) (Lee, Leok, McClamroch, "Geometric
/// tracking control of a quadrotor UAV on SE(3)", CDC 2010), diagonal per axis. Defaults are
/// chosen for the Iris-class model above by pole placement on the linearised loops:
/// position  m s^2 + kv s + kx: omega = 3 rad/s, zeta = 0.9  (kx = m omega^2, kv = 2 zeta m omega);
/// attitude  J s^2 + kOmega s + kR: roll/pitch omega = 16 rad/s, yaw omega = 6 rad/s, zeta = 0.9.
/// (Lee et al.'s own example, kx = 16, kv = 5.6, kR = 8.81, kOmega = 2.54, is for a 4.34 kg
/// vehicle with J about 0.08-0.14 kg m^2.)
struct ControllerGains {
  Eigen::Vector3d kx = Eigen::Vector3d::Constant(13.5);               // N/m
  Eigen::Vector3d kv = Eigen::Vector3d::Constant(8.1);                // N s/m
  Eigen::Vector3d kR = Eigen::Vector3d(7.456, 7.456, 1.9881);         // N m/rad
  Eigen::Vector3d kOmega = Eigen::Vector3d(0.8388, 0.8388, 0.59643);  // N m s/rad
  // rad, the largest yaw error the attitude loop is given: a yaw command farther from the
  // body's heading is taken as this far, in its direction. ADDITION (Lee et al. have no such
  // bound; PX4 likewise puts tilt before yaw): with 0.3 N m of yaw torque the yaw loop
  // saturates, the body overshoots a fast yaw command, and the roll and pitch parts of
  // eR = vee(Rd^T R - R^T Rd)/2 shrink with (1 + cos yaw error) / 2: near 180 degrees nothing
  // levels the body (mbp, maze seed 5, dynamic: 63 degrees of tilt and into the ground).
  // Within the bound the controller is exactly Lee et al.'s.
  double max_yaw_error = 0.8;

  /// Every problem with these values alone (non-finite or negative gains).
  std::vector<InputError> problems(const std::string& source = "") const;
};

/// Largest |lambda| of the linearised closed loop (position, attitude and motor lag poles), 1/s.
double fastestClosedLoopPole(const QuadrotorParams& params, const ControllerGains& gains);

/// The field whose value sets fastestClosedLoopPole(): "controller.kx" or "controller.kv"
/// (position loop), "controller.kR" or "controller.kOmega" (attitude loop), or
/// "quadrotor.motor_time_constant"; in a loop, the stiffness gain when the loop is
/// underdamped, else the damping gain.
std::string fastestPoleField(const QuadrotorParams& params, const ControllerGains& gains);

/// RK4's stability region reaches about 2.78 along the negative real axis.
inline constexpr double kRk4StabilityLimit = 2.78;

/// Every problem with params and gains, including a physics step too large for RK4 stability
/// with these gains (|lambda_max * dt| >= kRk4StabilityLimit).
std::vector<InputError> problems(const QuadrotorParams& params, const ControllerGains& gains,
                                 const std::string& source = "");

/// Throws the first of problems(params, gains, source): an InputError naming the field as in
/// the YAML (e.g. "quadrotor.mass", "controller.kR.z") and the source file (may be empty).
void validate(const QuadrotorParams& params, const ControllerGains& gains,
              const std::string& source = "");

}  // namespace peacock::env
