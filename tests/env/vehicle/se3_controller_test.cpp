#include "env/vehicle/se3_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace peacock::env {
namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return Eigen::Vector3d(m(2, 1), m(0, 2), m(1, 0)); }

TEST(Se3Controller, HoverAtReferenceNeedsWeightAndNoTorque) {
  const QuadrotorParams p;
  Se3Controller controller(p, ControllerGains{});
  RigidBodyState s;
  s.position = Eigen::Vector3d(1, 2, 3);
  ReferenceSample ref;
  ref.position = s.position;
  const ControlInput u = controller.compute(s, ref, 0.0, 0.0);
  EXPECT_NEAR(u.thrust, p.mass * p.gravity, 1e-12);
  EXPECT_LT(u.torque.norm(), 1e-12);
  EXPECT_LT((controller.desired().rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(Se3Controller, PositionErrorTiltsThrustTowardsTheReference) {
  const QuadrotorParams p;
  const ControllerGains g;
  Se3Controller controller(p, g);
  RigidBodyState s;
  ReferenceSample ref;
  ref.position = Eigen::Vector3d(1, 0, 0);  // 1 m ahead in +x
  const ControlInput u = controller.compute(s, ref, 0.0, 0.0);
  // F = (kx, 0, m g); body z is still up, so f = F . e3 = m g.
  EXPECT_NEAR(u.thrust, p.mass * p.gravity, 1e-12);
  const double theta = std::atan2(g.kx.x(), p.mass * p.gravity);  // desired pitch
  EXPECT_NEAR(controller.desired().rotation.col(2).x(), std::sin(theta), 1e-12);
  // eR = -sin(theta) about y: a positive pitch torque kR sin(theta) tilts z towards +x.
  EXPECT_NEAR(controller.rotation_error().y(), -std::sin(theta), 1e-12);
  EXPECT_NEAR(u.torque.y(), g.kR.y() * std::sin(theta), 1e-12);
  EXPECT_NEAR(u.torque.x(), 0.0, 1e-12);
  EXPECT_EQ(controller.position_error(), Eigen::Vector3d(1, 0, 0));
}

TEST(Se3Controller, FeedForwardAccelerationAndYawError) {
  const QuadrotorParams p;
  const ControllerGains g;
  Se3Controller controller(p, g);
  RigidBodyState s;
  ReferenceSample ref;
  ref.acceleration = Eigen::Vector3d(0, 0, 2.0);
  const ControlInput u = controller.compute(s, ref, 0.3, 0.0);
  EXPECT_NEAR(u.thrust, p.mass * (p.gravity + 2.0), 1e-12);
  // Pure yaw error 0.3 rad: eR = -sin(0.3) e3, so M_z = kR_z sin(0.3).
  EXPECT_NEAR(u.torque.z(), g.kR.z() * std::sin(0.3), 1e-12);
}

TEST(Se3Controller, AYawCommandBeyondMaxYawErrorIsTakenAsThatFarAndTiltStaysCorrected) {
  const QuadrotorParams p;
  const ControllerGains g;  // max_yaw_error 0.8 rad
  // Within the bound: exactly Lee et al.'s yaw torque.
  Se3Controller near(p, g);
  EXPECT_NEAR(near.compute(RigidBodyState{}, ReferenceSample{}, 0.7, 0.0).torque.z(),
              g.kR.z() * std::sin(0.7), 1e-12);
  // Beyond it, in either direction: the torque of a 0.8 rad error, the same sign.
  Se3Controller far(p, g);
  EXPECT_NEAR(far.compute(RigidBodyState{}, ReferenceSample{}, 2.5, 0.0).torque.z(),
              g.kR.z() * std::sin(0.8), 1e-12);
  EXPECT_NEAR(far.compute(RigidBodyState{}, ReferenceSample{}, -2.5, 0.0).torque.z(),
              -g.kR.z() * std::sin(0.8), 1e-12);
  // A body rolled 0.3 rad and yawed 3.0 rad from the command (what an overshooting yaw loop
  // produces). Unbounded, eR's roll and pitch parts shrink with (1 + cos yaw error) / 2, so
  // near 180 degrees almost nothing levels the body; bounded, the roll is corrected.
  RigidBodyState s;
  s.rotation = (Eigen::AngleAxisd(-3.0, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  Se3Controller tilted(p, g);
  const double bounded_roll = tilted.compute(s, ReferenceSample{}, 0.0, 0.0).torque.x();
  EXPECT_LT(bounded_roll, -0.5 * g.kR.x() * std::sin(0.3) * 0.5 * (1.0 + std::cos(0.8)));
  ControllerGains unbounded = g;
  unbounded.max_yaw_error = std::numbers::pi;
  Se3Controller lee(p, unbounded);
  const double lee_roll = lee.compute(s, ReferenceSample{}, 0.0, 0.0).torque.x();
  EXPECT_LT(std::abs(lee_roll), 0.1 * std::abs(bounded_roll))
      << "the test needs a case where the unbounded error barely levels the body";
}

TEST(Se3Controller, RateErrorIsDampedAndGyroscopicTermCancelled) {
  const QuadrotorParams p;
  const ControllerGains g;
  Se3Controller controller(p, g);
  RigidBodyState s;
  s.body_rates = Eigen::Vector3d(0.5, -0.2, 0.1);
  const ControlInput u = controller.compute(s, ReferenceSample{}, 0.0, 0.0);
  const Eigen::Vector3d& w = s.body_rates;
  const Eigen::Vector3d expected = -g.kOmega.cwiseProduct(w) + w.cross(p.inertia.cwiseProduct(w));
  EXPECT_LT((u.torque - expected).norm(), 1e-12);
}

// R(t) of a tilting, yawing flat trajectory, for numeric differentiation.
struct Flat {
  Eigen::Vector3d force(double t) const {  // a(t) + g e3 with a polynomial a
    return Eigen::Vector3d(2 * std::sin(t), t * t - 1, 9.81 + 0.5 * t);
  }
  Eigen::Vector3d force_rate(double t) const {
    return Eigen::Vector3d(2 * std::cos(t), 2 * t, 0.5);
  }
  Eigen::Vector3d force_accel(double t) const { return Eigen::Vector3d(-2 * std::sin(t), 2, 0); }
  double yaw(double t) const { return 0.2 + 0.5 * t; }  // constant yaw rate 0.5
  DesiredAttitude at(double t) const {
    return desiredAttitude(force(t), force_rate(t), force_accel(t), yaw(t), 0.5,
                           Eigen::Matrix3d::Identity());
  }
};

TEST(Se3Controller, FlatnessRatesMatchNumericDerivativeOfDesiredRotation) {
  const Flat flat;
  const double h = 1e-5;
  for (double t : {0.3, 1.1, 2.0}) {
    const DesiredAttitude d = flat.at(t);
    EXPECT_LT((d.rotation.transpose() * d.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(d.rotation.col(2).dot(flat.force(t).normalized()), 1.0, 1e-12);
    // Omega = vee(R^T R').
    const Eigen::Matrix3d r_dot = (flat.at(t + h).rotation - flat.at(t - h).rotation) / (2 * h);
    const Eigen::Vector3d numeric = vee(d.rotation.transpose() * r_dot);
    EXPECT_LT((d.body_rates - numeric).norm(), 1e-6) << t;
    EXPECT_GT(std::abs(d.body_rates.z()), 0.1);  // the yaw rate shows up in body z
    // Omega' against the numeric derivative of the analytic rates.
    const Eigen::Vector3d w_dot = (flat.at(t + h).body_rates - flat.at(t - h).body_rates) / (2 * h);
    EXPECT_LT((d.body_acceleration - w_dot).norm(), 1e-5) << t;
  }
}

TEST(Se3Controller, DegenerateThrustFallsBackToCurrentAttitude) {
  const Eigen::Matrix3d fallback =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Free fall: no force, keep the fallback's body z.
  const DesiredAttitude none = desiredAttitude(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d::Zero(), 0.0, 0.0, fallback);
  EXPECT_LT((none.rotation.col(2) - fallback.col(2)).norm(), 1e-12);
  EXPECT_TRUE(none.rotation.allFinite());
  // Force along the heading (b3 x b1c = 0): still a proper rotation.
  const DesiredAttitude sideways =
      desiredAttitude(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                      0.0, 0.0, fallback);
  EXPECT_LT(
      (sideways.rotation.transpose() * sideways.rotation - Eigen::Matrix3d::Identity()).norm(),
      1e-12);
  EXPECT_NEAR(sideways.rotation.col(2).x(), 1.0, 1e-12);
}

TEST(Se3Controller, RejectsInvalidGains) {
  ControllerGains g;
  g.kR.x() = -1.0;
  try {
    Se3Controller controller(QuadrotorParams{}, g);
    FAIL() << "negative gain accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "controller.kR.x");
  }
}

}  // namespace
}  // namespace peacock::env
