#include "env/trajectory/yaw_policy.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

// The behaviour tests below were derived for a 90 deg/s limit.
const YawPolicyParams kNinetyDegreesPerSecond{std::numbers::pi / 2.0, 0.1};

constexpr double kPi = std::numbers::pi;

ReferenceSample moving(double vx, double vy, double vz = 0.0) {
  ReferenceSample r;
  r.velocity = Eigen::Vector3d(vx, vy, vz);
  return r;
}

ReferenceSample explicitYaw(double yaw) {
  ReferenceSample r = moving(5.0, 0.0);  // velocity must be ignored
  r.explicit_yaw = true;
  r.yaw = yaw;
  return r;
}

TEST(YawPolicy, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(4 * kPi + 0.2), 0.2, 1e-14);
  EXPECT_EQ(wrapAngle(0.0), 0.0);
}

TEST(YawPolicy, HeadingOfIsTheBodyXAxisYawEvenWhenTilted) {
  const Eigen::Matrix3d yawed = Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(headingOf(yawed), 2.5, 1e-15);
  // Pitching about the body y axis does not move the x axis's horizontal projection.
  const Eigen::Matrix3d pitched = yawed * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(headingOf(pitched), 2.5, 1e-14);
  EXPECT_NEAR(headingOf(Eigen::AngleAxisd(-3.0, Eigen::Vector3d::UnitZ()).toRotationMatrix()), -3.0,
              1e-15);
}

TEST(YawPolicy, DefaultRateIsOneEightyDegreesPerSecond) {
  EXPECT_DOUBLE_EQ(YawPolicy(0.0).params().max_yaw_rate, kPi);
}

TEST(YawPolicy, TurnsTowardsHorizontalVelocityAtTheRateLimit) {
  YawPolicy policy(0.0, kNinetyDegreesPerSecond);
  const ReferenceSample north = moving(0.0, 3.0);  // target pi/2, 1 s at pi/2 rad/s
  double yaw = 0.0;
  for (int i = 0; i < 50; ++i) yaw = policy.step(north, 0.01);
  EXPECT_NEAR(yaw, kPi / 4, 1e-12);  // half way after 0.5 s
  for (int i = 0; i < 50; ++i) yaw = policy.step(north, 0.01);
  EXPECT_NEAR(yaw, kPi / 2, 1e-12);
  // Arrived: no overshoot, no chatter.
  for (int i = 0; i < 10; ++i) yaw = policy.step(north, 0.01);
  EXPECT_NEAR(yaw, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(policy.yaw(), yaw);
}

TEST(YawPolicy, ReachesSmallTargetWithinOneStep) {
  YawPolicy policy(0.0, kNinetyDegreesPerSecond);
  const double target = std::atan2(0.5, 5.0);  // about 5.7 deg, below pi/2 * 0.1 s
  EXPECT_NEAR(policy.step(moving(5.0, 0.5), 0.1), target, 1e-15);
}

TEST(YawPolicy, TurnsTheShortWayAcrossPi) {
  const double start = 170.0 * kPi / 180.0;
  YawPolicy policy(start, kNinetyDegreesPerSecond);
  const ReferenceSample target = moving(std::cos(-170.0 * kPi / 180.0),
                                        std::sin(-170.0 * kPi / 180.0));  // -170 deg
  // 20 deg the short way at 90 deg/s takes 2/9 s; after 0.1 s we are at 179 deg.
  double yaw = policy.step(target, 0.1);
  EXPECT_NEAR(yaw, 179.0 * kPi / 180.0, 1e-12);
  yaw = policy.step(target, 0.1);  // 188 deg = -172 deg, wrapped
  EXPECT_NEAR(yaw, -172.0 * kPi / 180.0, 1e-12);
  yaw = policy.step(target, 0.1);
  EXPECT_NEAR(yaw, -170.0 * kPi / 180.0, 1e-12);
}

TEST(YawPolicy, HoldsYawBelowMinimumHorizontalSpeed) {
  YawPolicy policy(1.0, kNinetyDegreesPerSecond);
  EXPECT_EQ(policy.step(moving(0.05, -0.05), 0.1), 1.0);    // 0.07 m/s < 0.1 m/s
  EXPECT_EQ(policy.step(moving(0.0, 0.0, 5.0), 0.1), 1.0);  // vertical climb
  EXPECT_EQ(policy.step(moving(0.0, 0.0), 0.1), 1.0);
  // Just above the threshold it turns (towards -pi/2, at most pi/2 * 0.1).
  EXPECT_NEAR(policy.step(moving(0.0, -0.11), 0.1), 1.0 - kPi / 20, 1e-15);
}

TEST(YawPolicy, ExplicitYawPassesThroughRateLimited) {
  YawPolicy policy(0.0, kNinetyDegreesPerSecond);
  EXPECT_NEAR(policy.step(explicitYaw(0.3), 1.0), 0.3, 1e-15);               // within the limit
  EXPECT_NEAR(policy.step(explicitYaw(3.0), 0.01), 0.3 + kPi / 200, 1e-15);  // limited
  YawPolicy wrapped(0.0);
  EXPECT_NEAR(wrapped.step(explicitYaw(4 * kPi + 0.2), 1.0), 0.2, 1e-12);
}

TEST(YawPolicy, ZeroStepDoesNotMove) {
  YawPolicy policy(0.4, kNinetyDegreesPerSecond);
  EXPECT_EQ(policy.step(moving(0.0, 5.0), 0.0), 0.4);
}

TEST(YawPolicy, NonFiniteReferenceHoldsYaw) {
  YawPolicy policy(0.4, kNinetyDegreesPerSecond);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(policy.step(moving(nan, 1.0), 0.1), 0.4);
  EXPECT_EQ(policy.step(explicitYaw(nan), 0.1), 0.4);
}

TEST(YawPolicy, RejectsBadParametersAndStep) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    YawPolicy bad(0.0, YawPolicyParams{0.0, 0.1});
    FAIL() << "zero yaw rate accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "yaw_policy.max_yaw_rate");
  }
  try {
    YawPolicy bad(0.0, YawPolicyParams{1.0, -0.1});
    FAIL() << "negative speed threshold accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "yaw_policy.min_horizontal_speed");
  }
  EXPECT_THROW(static_cast<void>(YawPolicy(0.0, YawPolicyParams{nan, 0.1})), InputError);
  EXPECT_THROW(static_cast<void>(YawPolicy{nan}), InputError);
  YawPolicy policy(0.0, kNinetyDegreesPerSecond);
  EXPECT_THROW(static_cast<void>(policy.step(moving(1, 0), -0.1)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(policy.step(moving(1, 0), nan)), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::env
