#pragma once

#include <cstdint>

#include "env/trajectory/trajectory.hpp"
#include "env/trajectory/vehicle_state.hpp"
#include "env/vehicle/quadrotor_dynamics.hpp"
#include "env/vehicle/quadrotor_params.hpp"
#include "env/vehicle/se3_controller.hpp"

namespace peacock::env {

/// How the vehicle follows its reference.
enum class VehicleMode {
  kinematic,  // the state is the reference exactly; attitude from differential flatness
  dynamic,    // SE(3) controller + 6-DoF rigid body, RK4 at the physics step
};

/// The vehicle the episode runner steps, one fixed physics step per call.
///
/// Timing convention: sample the reference at reference_time(). Dynamic mode holds the
/// controller output over [time(), time() + dt] (zero-order hold), so it wants the reference
/// at time(); the velocity feed-forward carries the vehicle to the reference at time() + dt.
/// Kinematic mode sets the state at time() + dt to the reference exactly, so it wants the
/// reference at time() + dt. Either way state() at time() then matches the reference at
/// time() without a one-step lag. (Passing the reference at time() in kinematic mode is
/// allowed; the state then lags the reference by one step, 1 cm at 5 m/s and 500 Hz.)
///
/// Kinematic attitude: body z along a + g e3 (the flatness-implied thrust direction), heading
/// from the commanded yaw, body rates from jerk and yaw rate (see desiredAttitude()).
///
/// Divergence: a non-finite reference or yaw, a non-finite state after a step, or a runaway
/// (speed > 1000 m/s or body rate > 1000 rad/s) latches diverged(). From then on step() only
/// advances time; state() keeps the last good state, so the runner can log it and stop.
class VehicleSimulator {
 public:
  /// Throws InputError for invalid params/gains (validate()) or a non-finite initial state or
  /// a rotation that is not orthonormal (field "initial_state.*").
  VehicleSimulator(const QuadrotorParams& params, const ControllerGains& gains, VehicleMode mode,
                   const VehicleState& initial);

  /// Advances exactly one physics step. commanded_yaw in rad (e.g. from YawPolicy); its
  /// finite-difference rate is the yaw-rate feed-forward.
  void step(const ReferenceSample& ref, double commanded_yaw);

  const VehicleState& state() const { return state_; }
  /// Full rigid-body state (rotation, rates and the thrust/torques acting).
  const RigidBodyState& body() const { return body_; }
  /// The clamped thrust and torques commanded in the last step (control effort).
  const ControlInput& last_input() const { return last_input_; }

  /// Simulated time, steps() * dt (an integer count times dt: no accumulated rounding).
  double time() const { return static_cast<double>(steps_) * dynamics_.dt(); }
  std::int64_t steps() const { return steps_; }
  double dt() const { return dynamics_.dt(); }
  /// When the reference passed to the next step() should be sampled (see the class comment):
  /// time() in dynamic mode, time() + dt in kinematic mode.
  double reference_time() const {
    return static_cast<double>(mode_ == VehicleMode::kinematic ? steps_ + 1 : steps_) * dt();
  }
  bool diverged() const { return diverged_; }
  VehicleMode mode() const { return mode_; }
  const QuadrotorParams& params() const { return dynamics_.params(); }

 private:
  void stepKinematic(const ReferenceSample& ref, double yaw, double yaw_rate);
  void stepDynamic(const ReferenceSample& ref, double yaw, double yaw_rate);
  void publish();  // body_ -> state_

  QuadrotorDynamics dynamics_;
  Se3Controller controller_;
  VehicleMode mode_;
  RigidBodyState body_;
  VehicleState state_;
  ControlInput last_input_;
  double previous_yaw_ = 0.0;
  std::int64_t steps_ = 0;
  bool diverged_ = false;
};

}  // namespace peacock::env
