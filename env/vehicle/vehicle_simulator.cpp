#include "env/vehicle/vehicle_simulator.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "env/trajectory/yaw_policy.hpp"

namespace peacock::env {
namespace {

constexpr double kRunawaySpeed = 1000.0;                           // m/s
constexpr double kRunawayRate = 1000.0;                            // rad/s
constexpr double kMaxYawRateFeedForward = 2.0 * std::numbers::pi;  // rad/s, tames a yaw jump

bool finiteReference(const ReferenceSample& ref) {
  return ref.position.allFinite() && ref.velocity.allFinite() && ref.acceleration.allFinite() &&
         ref.jerk.allFinite() && ref.snap.allFinite() && std::isfinite(ref.yaw) &&
         std::isfinite(ref.yaw_rate);
}

void checkInitial(const VehicleState& s) {
  auto bad = [](const char* field, const char* what) {
    throw InputError("", 0, std::string("initial_state.") + field, what);
  };
  if (!s.position.allFinite()) bad("position", "expected finite values");
  if (!s.velocity.allFinite()) bad("velocity", "expected finite values");
  if (!s.body_rates.allFinite()) bad("body_rates", "expected finite values");
  if (!s.rotation.allFinite()) bad("rotation", "expected finite values");
  const double orthogonality =
      (s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || s.rotation.determinant() < 0.0) {
    bad("rotation", "expected a proper rotation matrix (orthonormal, det +1)");
  }
}

}  // namespace

VehicleSimulator::VehicleSimulator(const QuadrotorParams& params, const ControllerGains& gains,
                                   VehicleMode mode, const VehicleState& initial)
    : dynamics_(params), controller_(params, gains), mode_(mode) {
  checkInitial(initial);
  body_.position = initial.position;
  body_.velocity = initial.velocity;
  body_.rotation = reorthonormalized(initial.rotation);
  body_.body_rates = initial.body_rates;
  // Motors start at hover thrust (matters only with motor lag on).
  body_.applied.thrust = params.mass * params.gravity;
  last_input_ = body_.applied;
  previous_yaw_ = headingOf(body_.rotation);
  publish();
}

void VehicleSimulator::step(const ReferenceSample& ref, double commanded_yaw) {
  ++steps_;
  if (diverged_) return;
  if (!finiteReference(ref) || !std::isfinite(commanded_yaw)) {
    diverged_ = true;
    return;
  }
  const double yaw_rate = std::clamp(wrapAngle(commanded_yaw - previous_yaw_) / dynamics_.dt(),
                                     -kMaxYawRateFeedForward, kMaxYawRateFeedForward);
  previous_yaw_ = commanded_yaw;
  if (mode_ == VehicleMode::kinematic) {
    stepKinematic(ref, commanded_yaw, yaw_rate);
  } else {
    stepDynamic(ref, commanded_yaw, yaw_rate);
  }
}

void VehicleSimulator::stepKinematic(const ReferenceSample& ref, double yaw, double yaw_rate) {
  const QuadrotorParams& p = dynamics_.params();
  const Eigen::Vector3d specific_force = ref.acceleration + p.gravity * Eigen::Vector3d::UnitZ();
  const DesiredAttitude attitude =
      desiredAttitude(specific_force, ref.jerk, ref.snap, yaw, yaw_rate, body_.rotation);
  body_.position = ref.position;
  body_.velocity = ref.velocity;
  body_.rotation = attitude.rotation;
  body_.body_rates = attitude.body_rates;
  // The inputs a perfect vehicle would need (for control-effort metrics); not clamped.
  const Eigen::Vector3d& w = attitude.body_rates;
  body_.applied.thrust = p.mass * specific_force.norm();
  body_.applied.torque =
      p.inertia.cwiseProduct(attitude.body_acceleration) + w.cross(p.inertia.cwiseProduct(w));
  last_input_ = body_.applied;
  publish();
  state_.acceleration = ref.acceleration;
}

void VehicleSimulator::stepDynamic(const ReferenceSample& ref, double yaw, double yaw_rate) {
  const ControlInput command = controller_.compute(body_, ref, yaw, yaw_rate);
  RigidBodyState next = body_;
  dynamics_.step(next, command);
  const bool runaway =
      !(next.velocity.norm() <= kRunawaySpeed) || !(next.body_rates.norm() <= kRunawayRate);
  if (!next.finite() || runaway) {
    diverged_ = true;
    return;
  }
  body_ = next;
  last_input_ = dynamics_.clamp(command);
  publish();
}

void VehicleSimulator::publish() {
  state_.position = body_.position;
  state_.velocity = body_.velocity;
  state_.rotation = body_.rotation;
  state_.body_rates = body_.body_rates;
  state_.acceleration = dynamics_.acceleration(body_);
  state_.yaw = headingOf(body_.rotation);
}

}  // namespace peacock::env
