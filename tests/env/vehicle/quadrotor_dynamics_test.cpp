#include "env/vehicle/quadrotor_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace peacock::env {
namespace {

double orthonormalityError(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
}

TEST(QuadrotorDynamics, FreeFallMatchesAnalyticParabola) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  s.position = Eigen::Vector3d(1, 2, 100);
  s.velocity = Eigen::Vector3d(3, 0, 0);
  const int n = 1000;  // 2 s
  for (int i = 0; i < n; ++i) dynamics.step(s, ControlInput{0.0, Eigen::Vector3d::Zero()});
  const double t = n * p.physics_step;
  EXPECT_NEAR(s.position.x(), 1 + 3 * t, 1e-9);
  EXPECT_NEAR(s.position.z(), 100 - 0.5 * p.gravity * t * t, 1e-9);
  EXPECT_NEAR(s.velocity.z(), -p.gravity * t, 1e-9);
  EXPECT_NEAR(dynamics.acceleration(s).z(), -p.gravity, 1e-12);
}

TEST(QuadrotorDynamics, HoverThrustHoldsStill) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  s.position = Eigen::Vector3d(0, 0, 2);
  for (int i = 0; i < 5000; ++i)
    dynamics.step(s, ControlInput{p.mass * p.gravity, Eigen::Vector3d::Zero()});
  EXPECT_NEAR((s.position - Eigen::Vector3d(0, 0, 2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.velocity.norm(), 0.0, 1e-9);
}

TEST(QuadrotorDynamics, ConstantTorqueFromRestGivesQuadraticAngle) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  const double torque = 0.01;  // N m about body x
  const int n = 250;           // 0.5 s
  for (int i = 0; i < n; ++i) dynamics.step(s, ControlInput{0.0, Eigen::Vector3d(torque, 0, 0)});
  const double t = n * p.physics_step;
  const double alpha = torque / p.inertia.x();
  EXPECT_NEAR(s.body_rates.x(), alpha * t, 1e-12);
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(0.5 * alpha * t * t, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT((s.rotation - expected).norm(), 1e-8);
  EXPECT_LT(orthonormalityError(s.rotation), 1e-13);
}

TEST(QuadrotorDynamics, SpinAboutPrincipalAxisIsExactRotation) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  s.body_rates = Eigen::Vector3d(0, 0, 3.0);  // rad/s
  const int n = 1000;                         // 2 s, 6 rad
  for (int i = 0; i < n; ++i) dynamics.step(s, ControlInput{});
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(3.0 * n * p.physics_step, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((s.rotation - expected).norm(), 1e-8);
  EXPECT_EQ(s.body_rates, Eigen::Vector3d(0, 0, 3.0));
}

TEST(QuadrotorDynamics, TorqueFreeTumbleConservesEnergyAndAngularMomentum) {
  // Euler's equations with the gyroscopic term: without torque, world angular momentum
  // R J Omega and kinetic energy are invariants.
  QuadrotorParams p;
  p.inertia = Eigen::Vector3d(0.02, 0.03, 0.05);  // distinct, so the body tumbles
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  s.body_rates = Eigen::Vector3d(1.0, 4.0, 0.5);
  const Eigen::Vector3d momentum0 = s.rotation * p.inertia.cwiseProduct(s.body_rates);
  const double energy0 = 0.5 * s.body_rates.dot(p.inertia.cwiseProduct(s.body_rates));
  for (int i = 0; i < 5000; ++i) dynamics.step(s, ControlInput{});
  const Eigen::Vector3d momentum = s.rotation * p.inertia.cwiseProduct(s.body_rates);
  const double energy = 0.5 * s.body_rates.dot(p.inertia.cwiseProduct(s.body_rates));
  EXPECT_LT((momentum - momentum0).norm(), 1e-8);
  EXPECT_NEAR(energy, energy0, 1e-8);
  EXPECT_GT((s.body_rates - Eigen::Vector3d(1.0, 4.0, 0.5)).norm(), 0.1);  // it did tumble
  EXPECT_LT(orthonormalityError(s.rotation), 1e-13);
}

TEST(QuadrotorDynamics, ClampsCommandsToLimitsAndLetsNaNThrough) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  const ControlInput c = dynamics.clamp(ControlInput{1000.0, Eigen::Vector3d(-100, 0.5, 100)});
  EXPECT_EQ(c.thrust, p.max_thrust);
  EXPECT_EQ(c.torque, Eigen::Vector3d(-p.max_torque.x(), 0.5, p.max_torque.z()));
  EXPECT_EQ(dynamics.clamp(ControlInput{-5.0, Eigen::Vector3d::Zero()}).thrust, p.min_thrust);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(dynamics.clamp(ControlInput{nan, Eigen::Vector3d::Zero()}).thrust));
  // The clamped value is what acts: full thrust from rest for 0.1 s.
  RigidBodyState s;
  for (int i = 0; i < 50; ++i) dynamics.step(s, ControlInput{1000.0, Eigen::Vector3d::Zero()});
  EXPECT_EQ(s.applied.thrust, p.max_thrust);
  EXPECT_NEAR(s.velocity.z(), (p.max_thrust / p.mass - p.gravity) * 0.1, 1e-12);
}

TEST(QuadrotorDynamics, MotorLagIsFirstOrder) {
  QuadrotorParams p;
  p.motor_time_constant = 0.05;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  s.applied.thrust = p.mass * p.gravity;
  const double step_size = 3.0;  // N above hover
  const int n = 40;              // 0.08 s
  RigidBodyState spun = s;
  for (int i = 0; i < n; ++i) {
    dynamics.step(s, ControlInput{p.mass * p.gravity + step_size, Eigen::Vector3d::Zero()});
    dynamics.step(spun, ControlInput{0.0, Eigen::Vector3d(0.1, 0, 0)});
  }
  const double t = n * p.physics_step;
  const double lag = 1.0 - std::exp(-t / p.motor_time_constant);
  // RK4 local error ~ (dt/tau)^5 / 120 relative: 1e-7 is ample and still catches a wrong tau.
  EXPECT_NEAR(s.applied.thrust, p.mass * p.gravity + step_size * lag, 1e-7);
  EXPECT_NEAR(spun.applied.torque.x(), 0.1 * lag, 1e-8);
  // Vertical speed is the integral of the lagged excess thrust.
  const double tau = p.motor_time_constant;
  const double expected_vz = step_size / p.mass * (t - tau * lag);
  EXPECT_NEAR(s.velocity.z(), expected_vz, 1e-8);
  EXPECT_EQ(s.rotation, Eigen::Matrix3d::Identity());
}

TEST(QuadrotorDynamics, NonFiniteStateIsDetected) {
  QuadrotorParams p;
  const QuadrotorDynamics dynamics(p);
  RigidBodyState s;
  EXPECT_TRUE(s.finite());
  dynamics.step(s, ControlInput{std::numeric_limits<double>::quiet_NaN(), Eigen::Vector3d::Zero()});
  EXPECT_FALSE(s.finite());
  RigidBodyState r;
  r.rotation(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(r.finite());
}

TEST(QuadrotorDynamics, ReorthonormalizationRemovesDrift) {
  Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d truth = r;
  r += 1e-5 * Eigen::Matrix3d::Ones();
  const Eigen::Matrix3d fixed = reorthonormalized(r);
  // One Newton step squares the drift (1e-5 -> ~1e-9), a second one reaches round-off.
  EXPECT_LT(orthonormalityError(fixed), 1e-8);
  EXPECT_LT(orthonormalityError(reorthonormalized(fixed)), 1e-14);
  EXPECT_LT((fixed - truth).norm(), 3e-5);
}

TEST(QuadrotorDynamics, RejectsInvalidParams) {
  QuadrotorParams p;
  p.mass = 0.0;
  try {
    QuadrotorDynamics dynamics(p);
    FAIL() << "zero mass accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "quadrotor.mass");
  }
}

}  // namespace
}  // namespace peacock::env
