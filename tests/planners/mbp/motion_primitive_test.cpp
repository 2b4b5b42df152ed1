#include "planners/mbp/motion_primitive.hpp"

#include <gtest/gtest.h>

#include "env/trajectory/smooth_path.hpp"

namespace peacock::planners {
namespace {

TEST(MotionPrimitive, ConstantAccelerationFromRestIsExactKinematics) {
  PrimitiveState s;
  const Eigen::Vector3d a(2.0, 0.0, 0.3);
  for (int k = 0; k < 6; ++k) s = integrateStep(s, a, 0.25, 10.0);
  EXPECT_NEAR((s.position - 0.5 * a * 1.5 * 1.5).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.velocity - a * 1.5).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.acceleration - a).norm(), 0.0, 1e-12);
}

TEST(MotionPrimitive, SpeedIsClippedAndTheStepAccelerationNeverExceedsTheCommand) {
  PrimitiveState s;
  s.velocity = Eigen::Vector3d(2.4, 0.0, 0.0);
  const Eigen::Vector3d a(1.0, 1.9, 0.0);
  std::vector<PrimitiveState> states{s};
  for (int k = 0; k < 12; ++k) {
    s = integrateStep(s, a, 0.25, 2.5);
    EXPECT_LE(s.velocity.norm(), 2.5 + 1e-12);
    EXPECT_LE(s.acceleration.norm(), a.norm() + 1e-12);
    states.push_back(s);
  }
  EXPECT_NEAR(s.velocity.norm(), 2.5, 1e-12);
  // The trajectory through the states is exact and within the limits everywhere.
  const env::Trajectory t = primitiveTrajectory(states, 0.25);
  EXPECT_DOUBLE_EQ(t.duration(), 3.0);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const env::ReferenceSample r = t.sample(0.25 * static_cast<double>(i));
    EXPECT_NEAR((r.position - states[i].position).norm(), 0.0, 1e-9) << i;
    EXPECT_NEAR((r.velocity - states[i].velocity).norm(), 0.0, 1e-9) << i;
  }
  const env::TrajectoryPeaks peaks = env::samplePeaks(t, 0.01);
  EXPECT_LE(peaks.speed, 2.5 + 1e-9);
  EXPECT_LE(peaks.acceleration, a.norm() + 1e-9);
}

TEST(MotionPrimitive, BrakingStopsAtVSquaredOverTwoA) {
  PrimitiveState s;
  s.position = Eigen::Vector3d(1, 2, 3);
  s.velocity = Eigen::Vector3d(0, 2.0, 0);
  EXPECT_DOUBLE_EQ(brakingTime(s, 2.0), 1.0);
  EXPECT_NEAR((brakingPosition(s, 2.0, 5.0) - Eigen::Vector3d(1, 3, 3)).norm(), 0.0, 1e-12);
  const env::Trajectory t = brakingTrajectory(s, 2.0);
  EXPECT_DOUBLE_EQ(t.duration(), 1.0);
  EXPECT_NEAR(t.sample(1.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.sample(1.0).position - Eigen::Vector3d(1, 3, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.sample(0.5).acceleration.norm(), 2.0, 1e-12);
  s.velocity.setZero();
  EXPECT_GT(brakingTrajectory(s, 2.0).duration(), 0.0);  // from rest: a short hold
}

}  // namespace
}  // namespace peacock::planners
