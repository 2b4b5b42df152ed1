#include "env/trajectory/brake.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace peacock::env {
namespace {

const env::MotionLimits kLimits{5.0, 10.0, 3.0};

TEST(BrakeToRest, StopsAlongTheVelocityAtTheRequestedDistanceWithinTheLimits) {
  env::BoundaryState start;
  start.position = {1.0, 2.0, 1.5};
  start.velocity = {4.0, 0.0, 0.0};
  start.acceleration = {0.0, 2.0, 0.0};
  const env::Trajectory t = env::brakeToRest(start, 0.7, 1.0, kLimits);
  EXPECT_LT((t.sample(0.0).position - start.position).norm(), 1e-12);
  EXPECT_LT((t.sample(0.0).velocity - start.velocity).norm(), 1e-9);
  const env::ReferenceSample end = t.sample(t.duration());
  // 1.0 * |v|^2 / a = 1.6 m ahead, at rest, yaw held.
  EXPECT_LT((end.position - Eigen::Vector3d(2.6, 2.0, 1.5)).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
  const env::TrajectoryPeaks peaks = env::samplePeaks(t, 1e-3);
  EXPECT_LE(peaks.speed, kLimits.max_speed);
  EXPECT_LE(peaks.acceleration, kLimits.max_acceleration);
  for (double s = 0.0; s <= t.duration(); s += 0.01) {
    const env::ReferenceSample r = t.sample(s);
    EXPECT_TRUE(r.explicit_yaw);
    EXPECT_NEAR(r.yaw, 0.7, 1e-9);
    // Straight ahead: it never goes past the stop point.
    EXPECT_LE(r.position.x(), 2.6 + 1e-6);
  }
}

TEST(BrakeToRest, AShorterFactorStopsSoonerAndAStartAtRestStaysPut) {
  env::BoundaryState start;
  start.velocity = {0.0, -3.0, 0.0};
  const env::Trajectory near = env::brakeToRest(start, 0.0, 0.6, kLimits);
  const env::Trajectory far = env::brakeToRest(start, 0.0, 1.5, kLimits);
  EXPECT_NEAR(near.sample(near.duration()).position.y(), -0.6 * 0.9, 1e-9);
  EXPECT_NEAR(far.sample(far.duration()).position.y(), -1.5 * 0.9, 1e-9);
  env::BoundaryState rest;
  rest.position = {3.0, 4.0, 5.0};
  const env::Trajectory stay = env::brakeToRest(rest, 0.0, 1.0, kLimits);
  EXPECT_LT((stay.sample(stay.duration()).position - rest.position).norm(), 1e-12);
  EXPECT_THROW(env::brakeToRest(start, 0.0, -1.0, kLimits), std::invalid_argument);
}

TEST(HoldAt, HoldsThePositionAndYawForTheDuration) {
  const env::Trajectory t = env::holdAt({1.0, 2.0, 3.0}, -0.5, 0.4);
  EXPECT_DOUBLE_EQ(t.duration(), 0.4);
  for (double s : {0.0, 0.2, 0.4}) {
    const env::ReferenceSample r = t.sample(s);
    EXPECT_EQ(r.position, Eigen::Vector3d(1.0, 2.0, 3.0));
    EXPECT_EQ(r.velocity, Eigen::Vector3d::Zero());
    EXPECT_TRUE(r.explicit_yaw);
    EXPECT_DOUBLE_EQ(r.yaw, -0.5);
  }
  EXPECT_THROW(env::holdAt({0, 0, 0}, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::env
