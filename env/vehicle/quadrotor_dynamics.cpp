#include "env/vehicle/quadrotor_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace peacock::env {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

}  // namespace

bool RigidBodyState::finite() const {
  return position.allFinite() && velocity.allFinite() && rotation.allFinite() &&
         body_rates.allFinite() && std::isfinite(applied.thrust) && applied.torque.allFinite();
}

struct QuadrotorDynamics::Derivative {
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d body_rates;
  double thrust;
  Eigen::Vector3d torque;
};

QuadrotorDynamics::QuadrotorDynamics(const QuadrotorParams& params) : params_(params) {
  const std::vector<InputError> found = params_.problems();
  if (!found.empty()) throw found.front();
  inverse_inertia_ = params_.inertia.cwiseInverse();
}

ControlInput QuadrotorDynamics::clamp(const ControlInput& command) const {
  // std::clamp returns its argument for NaN (every comparison is false): NaN survives.
  ControlInput out;
  out.thrust = std::clamp(command.thrust, params_.min_thrust, params_.max_thrust);
  for (int i = 0; i < 3; ++i) {
    out.torque(i) = std::clamp(command.torque(i), -params_.max_torque(i), params_.max_torque(i));
  }
  return out;
}

QuadrotorDynamics::Derivative QuadrotorDynamics::derivative(const RigidBodyState& s,
                                                            const ControlInput& command) const {
  Derivative d;
  const Eigen::Vector3d& w = s.body_rates;
  d.position = s.velocity;
  d.velocity = (s.applied.thrust / params_.mass) * s.rotation.col(2) -
               Eigen::Vector3d(0.0, 0.0, params_.gravity);
  d.rotation = s.rotation * hat(w);
  const Eigen::Vector3d jw = params_.inertia.cwiseProduct(w);
  d.body_rates = inverse_inertia_.cwiseProduct(s.applied.torque - w.cross(jw));
  if (params_.motor_time_constant > 0.0) {
    const double rate = 1.0 / params_.motor_time_constant;
    d.thrust = (command.thrust - s.applied.thrust) * rate;
    d.torque = (command.torque - s.applied.torque) * rate;
  } else {
    d.thrust = 0.0;
    d.torque.setZero();
  }
  return d;
}

void QuadrotorDynamics::step(RigidBodyState& state, const ControlInput& command) const {
  const ControlInput input = clamp(command);
  if (params_.motor_time_constant <= 0.0) state.applied = input;  // no lag: acts at once
  const double h = params_.physics_step;

  // Classic RK4; each stage state is x + c h k.
  auto advance = [&](const RigidBodyState& x, const Derivative& k, double c) {
    RigidBodyState y;
    y.position = x.position + (c * h) * k.position;
    y.velocity = x.velocity + (c * h) * k.velocity;
    y.rotation = x.rotation + (c * h) * k.rotation;
    y.body_rates = x.body_rates + (c * h) * k.body_rates;
    y.applied.thrust = x.applied.thrust + (c * h) * k.thrust;
    y.applied.torque = x.applied.torque + (c * h) * k.torque;
    return y;
  };
  const Derivative k1 = derivative(state, input);
  const Derivative k2 = derivative(advance(state, k1, 0.5), input);
  const Derivative k3 = derivative(advance(state, k2, 0.5), input);
  const Derivative k4 = derivative(advance(state, k3, 1.0), input);

  const double w = h / 6.0;
  state.position += w * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  state.velocity += w * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  state.rotation += w * (k1.rotation + 2.0 * k2.rotation + 2.0 * k3.rotation + k4.rotation);
  state.body_rates +=
      w * (k1.body_rates + 2.0 * k2.body_rates + 2.0 * k3.body_rates + k4.body_rates);
  state.applied.thrust += w * (k1.thrust + 2.0 * k2.thrust + 2.0 * k3.thrust + k4.thrust);
  state.applied.torque += w * (k1.torque + 2.0 * k2.torque + 2.0 * k3.torque + k4.torque);
  state.rotation = reorthonormalized(state.rotation);
}

Eigen::Vector3d QuadrotorDynamics::acceleration(const RigidBodyState& state) const {
  return (state.applied.thrust / params_.mass) * state.rotation.col(2) -
         Eigen::Vector3d(0.0, 0.0, params_.gravity);
}

Eigen::Matrix3d reorthonormalized(const Eigen::Matrix3d& rotation) {
  return 0.5 * rotation * (3.0 * Eigen::Matrix3d::Identity() - rotation.transpose() * rotation);
}

}  // namespace peacock::env
