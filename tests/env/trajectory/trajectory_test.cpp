#include "env/trajectory/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace peacock::env {
namespace {

// x = tau^7, y = 2 - 3 tau + 0.5 tau^2, z = tau^4 (derivatives written out by hand below).
PolynomialSegment handSegment(double duration) {
  PolynomialSegment s;
  s.duration = duration;
  s.coefficients(0, 7) = 1.0;
  s.coefficients(1, 0) = 2.0;
  s.coefficients(1, 1) = -3.0;
  s.coefficients(1, 2) = 0.5;
  s.coefficients(2, 4) = 1.0;
  return s;
}

// Straight line p = start + v tau.
PolynomialSegment line(const Eigen::Vector3d& start, const Eigen::Vector3d& v, double duration) {
  PolynomialSegment s;
  s.duration = duration;
  s.coefficients.col(0) = start;
  s.coefficients.col(1) = v;
  return s;
}

TEST(Trajectory, EvaluatesDerivativesAgainstHandDerivedValues) {
  const Trajectory trajectory({handSegment(2.0)});
  const double t = 1.3;
  const ReferenceSample r = trajectory.sample(t);
  EXPECT_NEAR(r.position.x(), std::pow(t, 7), 1e-12);
  EXPECT_NEAR(r.velocity.x(), 7 * std::pow(t, 6), 1e-12);
  EXPECT_NEAR(r.acceleration.x(), 42 * std::pow(t, 5), 1e-11);
  EXPECT_NEAR(r.jerk.x(), 210 * std::pow(t, 4), 1e-10);
  EXPECT_NEAR(r.snap.x(), 840 * std::pow(t, 3), 1e-10);
  EXPECT_NEAR(r.position.y(), 2 - 3 * t + 0.5 * t * t, 1e-12);
  EXPECT_NEAR(r.velocity.y(), -3 + t, 1e-12);
  EXPECT_NEAR(r.acceleration.y(), 1.0, 1e-12);
  EXPECT_EQ(r.jerk.y(), 0.0);
  EXPECT_EQ(r.snap.y(), 0.0);
  EXPECT_NEAR(r.position.z(), std::pow(t, 4), 1e-12);
  EXPECT_NEAR(r.velocity.z(), 4 * std::pow(t, 3), 1e-12);
  EXPECT_NEAR(r.acceleration.z(), 12 * t * t, 1e-12);
  EXPECT_NEAR(r.jerk.z(), 24 * t, 1e-12);
  EXPECT_NEAR(r.snap.z(), 24.0, 1e-12);
  EXPECT_FALSE(r.explicit_yaw);
  EXPECT_DOUBLE_EQ(trajectory.duration(), 2.0);
}

TEST(Trajectory, EvaluatesExplicitYawAndRate) {
  PolynomialSegment s = line(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0);
  s.explicit_yaw = true;
  s.yaw_coefficients(0) = 0.5;
  s.yaw_coefficients(2) = 2.0;  // yaw = 0.5 + 2 tau^2
  const ReferenceSample r = Trajectory({s}).sample(0.25);
  EXPECT_TRUE(r.explicit_yaw);
  EXPECT_NEAR(r.yaw, 0.5 + 2 * 0.0625, 1e-15);
  EXPECT_NEAR(r.yaw_rate, 4 * 0.25, 1e-15);
}

TEST(Trajectory, SegmentLookupUsesCumulativeStartTimes) {
  const Trajectory trajectory({line({0, 0, 0}, {1, 0, 0}, 1.0), line({1, 0, 0}, {0, 2, 0}, 2.0)});
  EXPECT_DOUBLE_EQ(trajectory.duration(), 3.0);
  EXPECT_TRUE(trajectory.sample(2.0).position.isApprox(Eigen::Vector3d(1, 2, 0)));
  EXPECT_TRUE(trajectory.sample(0.5).velocity.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(trajectory.sample(1.0).velocity.isApprox(Eigen::Vector3d(0, 2, 0)));
}

TEST(Trajectory, ClampsTimeToItsDuration) {
  const Trajectory trajectory({handSegment(1.5)});
  const ReferenceSample before = trajectory.sample(-4.0);
  const ReferenceSample start = trajectory.sample(0.0);
  const ReferenceSample after = trajectory.sample(99.0);
  const ReferenceSample end = trajectory.sample(1.5);
  EXPECT_EQ(before.position, start.position);
  EXPECT_EQ(before.velocity, start.velocity);
  EXPECT_EQ(after.position, end.position);
  EXPECT_EQ(after.snap, end.snap);
  EXPECT_NEAR(end.position.x(), std::pow(1.5, 7), 1e-12);
}

TEST(Trajectory, EmptyTrajectorySampleThrows) {
  const Trajectory empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.duration(), 0.0);
  EXPECT_THROW(static_cast<void>(empty.sample(0.0)), std::invalid_argument);
}

TEST(Trajectory, ConcatenationKeepsPositionAndVelocityContinuous) {
  // First: x = tau^7 etc. on [0, 1]; second starts where the first ends with the same velocity
  // (a straight line at the end velocity).
  const Trajectory first({handSegment(1.0)});
  const ReferenceSample end = first.sample(1.0);
  const Trajectory second({line(end.position, end.velocity, 2.0)});
  const Trajectory joined = first.concatenated(second);

  EXPECT_DOUBLE_EQ(joined.duration(), 3.0);
  ASSERT_EQ(joined.segments().size(), 2u);
  const double eps = 1e-9;
  const ReferenceSample left = joined.sample(1.0 - eps);
  const ReferenceSample right = joined.sample(1.0 + eps);
  EXPECT_LT((left.position - right.position).norm(), 1e-7);
  EXPECT_LT((left.velocity - right.velocity).norm(), 1e-6);
  // Second part is the other trajectory shifted in time.
  EXPECT_TRUE(joined.sample(2.5).position.isApprox(second.sample(1.5).position, 1e-14));
  // Concatenating with empty is the identity both ways.
  EXPECT_EQ(first.concatenated(Trajectory()).segments().size(), 1u);
  EXPECT_EQ(Trajectory().concatenated(second).segments().size(), 1u);
}

TEST(Trajectory, ConcatenationRejectsPositionJump) {
  const Trajectory first({line({0, 0, 0}, {1, 0, 0}, 1.0)});
  const Trajectory within({line({1.0 + 5e-7, 0, 0}, {1, 0, 0}, 1.0)});
  const Trajectory jump({line({1.0 + 2e-6, 0, 0}, {1, 0, 0}, 1.0)});
  EXPECT_NO_THROW(static_cast<void>(first.concatenated(within)));
  EXPECT_THROW(static_cast<void>(first.concatenated(jump)), std::invalid_argument);
}

TEST(Trajectory, RigidTransformRotatesAboutZThenTranslates) {
  PolynomialSegment s = handSegment(2.0);
  s.explicit_yaw = true;
  s.yaw_coefficients(1) = 0.3;  // yaw = 0.3 tau
  const Trajectory body({s});
  const double yaw = std::numbers::pi / 2;
  const Eigen::Vector3d translation(1, 2, 3);
  const Trajectory world = body.transformed(yaw, translation);

  const double t = 0.7;
  const ReferenceSample b = body.sample(t);
  const ReferenceSample w = world.sample(t);
  // Rotation by +90 deg about z maps (x, y, z) to (-y, x, z).
  EXPECT_NEAR(w.position.x(), -b.position.y() + 1, 1e-12);
  EXPECT_NEAR(w.position.y(), b.position.x() + 2, 1e-12);
  EXPECT_NEAR(w.position.z(), b.position.z() + 3, 1e-12);
  EXPECT_NEAR(w.velocity.x(), -b.velocity.y(), 1e-12);
  EXPECT_NEAR(w.velocity.y(), b.velocity.x(), 1e-12);
  EXPECT_NEAR(w.acceleration.z(), b.acceleration.z(), 1e-12);
  EXPECT_NEAR(w.snap.x(), -b.snap.y(), 1e-10);
  EXPECT_NEAR(w.yaw, b.yaw + yaw, 1e-12);
  EXPECT_NEAR(w.yaw_rate, b.yaw_rate, 1e-12);
}

TEST(Trajectory, RejectsNonFiniteCoefficients) {
  PolynomialSegment s = handSegment(1.0);
  s.coefficients(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Trajectory({s}), std::invalid_argument);
  PolynomialSegment y = handSegment(1.0);
  y.explicit_yaw = true;
  y.yaw_coefficients(2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Trajectory({y}), std::invalid_argument);
}

TEST(Trajectory, RejectsNonPositiveOrNonFiniteDurations) {
  for (double d : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    // A bad segment anywhere in the list is rejected (start times must strictly increase).
    EXPECT_THROW(Trajectory({handSegment(1.0), handSegment(d)}), std::invalid_argument) << d;
  }
}

TEST(Trajectory, SampleRejectsNaNTime) {
  const Trajectory trajectory({handSegment(1.0)});
  EXPECT_THROW(static_cast<void>(trajectory.sample(std::nan(""))), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::env
