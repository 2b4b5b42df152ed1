#include "env/trajectory/smooth_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "env/trajectory/yaw_policy.hpp"

namespace peacock::env {
namespace {

const env::MotionLimits kLimits{5.0, 10.0, 2.0};

void expectWithinLimits(const env::Trajectory& t, const env::MotionLimits& limits) {
  const env::TrajectoryPeaks peaks = env::samplePeaks(t, 1e-3);
  EXPECT_LE(peaks.speed, limits.max_speed);
  EXPECT_LE(peaks.acceleration, limits.max_acceleration);
  EXPECT_LE(peaks.yaw_rate, limits.max_yaw_rate);
}

void expectContinuousJoints(const env::Trajectory& t) {
  double joint = 0.0;
  for (std::size_t i = 0; i + 1 < t.segments().size(); ++i) {
    joint += t.segments()[i].duration;
    const env::ReferenceSample before = t.sample(joint - 1e-9);
    const env::ReferenceSample after = t.sample(joint + 1e-9);
    EXPECT_LT((before.position - after.position).norm(), 1e-6);
    EXPECT_LT((before.velocity - after.velocity).norm(), 1e-6);
    EXPECT_LT((before.acceleration - after.acceleration).norm(), 1e-5);
    EXPECT_NEAR(before.yaw, after.yaw, 1e-6);
  }
}

void expectEndsAtRest(const env::Trajectory& t, const Eigen::Vector3d& last) {
  const env::ReferenceSample end = t.sample(t.duration());
  EXPECT_LT((end.position - last).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
}

TEST(SmoothPath, StraightLineFromRestStaysWithinTheLimitsAndEndsAtRest) {
  env::BoundaryState start;
  start.position = {1.0, 2.0, 3.0};
  const std::vector<Eigen::Vector3d> waypoints{{11.0, 2.0, 3.0}};
  const env::Trajectory t = env::smoothPath(waypoints, start, 0.0, std::nullopt, kLimits);
  expectWithinLimits(t, kLimits);
  expectEndsAtRest(t, waypoints.back());
  EXPECT_LT((t.sample(0.0).position - start.position).norm(), 1e-12);
  EXPECT_FALSE(t.segments().front().explicit_yaw);
  // Not needlessly slow: the peak speed or acceleration is close to its limit.
  const env::TrajectoryPeaks peaks = env::samplePeaks(t, 1e-3);
  EXPECT_TRUE(peaks.speed > 0.9 * kLimits.max_speed ||
              peaks.acceleration > 0.9 * kLimits.max_acceleration);
}

TEST(SmoothPath, AMovingStartAndSeveralTurnsAreContinuousAndWithinTheLimits) {
  env::BoundaryState start;
  start.position = {0.0, 0.0, 1.0};
  start.velocity = {3.0, 1.0, 0.0};
  start.acceleration = {1.0, -2.0, 0.5};
  const std::vector<Eigen::Vector3d> waypoints{
      {0.0, 0.0, 1.0}, {2.0, 0.5, 1.0}, {3.0, 3.0, 1.5}, {1.0, 4.0, 1.5}, {1.0, 4.0, 3.0}};
  const env::Trajectory t = env::smoothPath(waypoints, start, 0.3, 2.5, kLimits);
  EXPECT_EQ(t.segments().size(), 4u);  // the first waypoint is the start itself
  const env::ReferenceSample s0 = t.sample(0.0);
  EXPECT_LT((s0.position - start.position).norm(), 1e-12);
  EXPECT_LT((s0.velocity - start.velocity).norm(), 1e-9);
  EXPECT_LT((s0.acceleration - start.acceleration).norm(), 1e-9);
  EXPECT_NEAR(s0.yaw, 0.3, 1e-12);
  expectWithinLimits(t, kLimits);
  expectContinuousJoints(t);
  expectEndsAtRest(t, waypoints.back());
  // Each waypoint is passed at its joint.
  double joint = 0.0;
  for (std::size_t i = 0; i < t.segments().size(); ++i) {
    joint += t.segments()[i].duration;
    EXPECT_LT((t.sample(joint).position - waypoints[i + 1]).norm(), 1e-9);
  }
  EXPECT_NEAR(env::wrapAngle(t.sample(t.duration()).yaw - 2.5), 0.0, 1e-9);
}

TEST(SmoothPath, AYawTurnLongerThanTheFlightLengthensTheTrajectory) {
  env::BoundaryState start;
  const std::vector<Eigen::Vector3d> waypoints{{0.5, 0.0, 0.0}};
  const env::MotionLimits slow_yaw{5.0, 10.0, 0.5};
  // From 3.0 to -3.0 the short way is 0.28 rad through pi, not 6 rad back.
  const env::Trajectory shortway = env::smoothPath(waypoints, start, 3.0, -3.0, slow_yaw);
  EXPECT_NEAR(env::wrapAngle(shortway.sample(shortway.duration()).yaw), -3.0, 1e-9);
  EXPECT_LT(std::abs(shortway.sample(shortway.duration()).yaw - 3.0), 0.3);
  const env::Trajectory turn = env::smoothPath(waypoints, start, 0.0, 3.0, slow_yaw);
  EXPECT_GE(turn.duration(), 15.0 / 8.0 * 3.0 / 0.5);
  expectWithinLimits(turn, slow_yaw);
  expectEndsAtRest(turn, waypoints.back());
}

TEST(SmoothPath, AReversalStopsAtTheWaypoint) {
  env::BoundaryState start;
  const std::vector<Eigen::Vector3d> waypoints{{3.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const env::Trajectory t = env::smoothPath(waypoints, start, 0.0, std::nullopt, kLimits);
  EXPECT_LT(t.sample(t.segments().front().duration).velocity.norm(), 1e-9);
  expectWithinLimits(t, kLimits);
}

TEST(SmoothPath, AFastStartTurningBackStaysFinite) {
  env::BoundaryState start;
  start.velocity = {5.2, 0.0, 0.0};  // a tracked reference slightly over the limit
  start.acceleration = {0.0, 9.0, 0.0};
  const env::Trajectory t = env::smoothPath({{-0.5, 0.3, 0.0}}, start, 0.0, 3.0, kLimits);
  EXPECT_LT(t.duration(), 30.0);
  expectEndsAtRest(t, {-0.5, 0.3, 0.0});
  // Heading on, it stays within the start's speed.
  start.acceleration = {0.0, 2.0, 0.0};
  const env::Trajectory on = env::smoothPath({{8.0, 1.0, 0.0}}, start, 0.0, std::nullopt, kLimits);
  const env::TrajectoryPeaks peaks = env::samplePeaks(on, 1e-3);
  EXPECT_LE(peaks.speed, 5.2 / 0.98);
  EXPECT_LE(peaks.acceleration, 10.0);
  expectEndsAtRest(on, {8.0, 1.0, 0.0});
}

TEST(SmoothPath, WithinLimitsComparesPeaksWithTheLimitsOrTheStartsOwnState) {
  env::BoundaryState rest;
  const env::Trajectory straight = env::smoothPath({{10.0, 0.0, 0.0}}, rest, 0.0, 0.0, kLimits);
  EXPECT_TRUE(env::withinLimits(straight, rest, kLimits));
  // The same trajectory against a lower speed limit is over it.
  env::MotionLimits slow = kLimits;
  slow.max_speed = 0.5 * env::samplePeaks(straight, 0.01).speed;
  EXPECT_FALSE(env::withinLimits(straight, rest, slow));
  // A start already faster than that limit allows peaks up to its own speed.
  env::BoundaryState fast;
  fast.velocity = {env::samplePeaks(straight, 0.01).speed, 0.0, 0.0};
  EXPECT_TRUE(env::withinLimits(straight, fast, slow));
  // Acceleration likewise.
  env::MotionLimits gentle = kLimits;
  gentle.max_acceleration = 0.5 * env::samplePeaks(straight, 0.01).acceleration;
  EXPECT_FALSE(env::withinLimits(straight, rest, gentle));
}

TEST(SmoothPath, AHardBrakingStartCanEndOverALimitAndWithinLimitsSeesIt) {
  // A reference recorded in the default dynamic maze episode: braking at 9.6 m/s^2, with jerk,
  // replanned toward a viewpoint 6 m ahead and 2 m up. No timing of this one segment keeps the
  // speed limit (the inherited acceleration swings it round), so env::smoothPath keeps the
  // least-violating timing and a planner that flies it must check env::withinLimits first.
  env::BoundaryState start;
  start.velocity = {0.990, 0.843, 0.173};
  start.acceleration = {-7.754, -5.105, -2.284};
  start.jerk = {-2.404, 9.522, -6.224};
  const env::MotionLimits limits{5.0, 10.0, std::numbers::pi};
  const env::Trajectory t =
      env::smoothPath({{5.597, -0.410, 2.063}}, start, 6.5186, 0.000149, limits);
  EXPECT_GT(env::samplePeaks(t, 0.01).speed, 5.0 * 1.02);
  EXPECT_FALSE(env::withinLimits(t, start, limits));
}

TEST(SmoothPath, TrajectoryFromKeepsTheRestOfTheFlight) {
  env::BoundaryState start;
  const std::vector<Eigen::Vector3d> waypoints{{2.0, 0.0, 0.0}, {2.0, 3.0, 1.0}};
  const env::Trajectory t = env::smoothPath(waypoints, start, 0.0, 1.0, kLimits);
  const double cut = 0.3 * t.duration() + 0.5 * t.segments().front().duration;
  const env::Trajectory tail = env::trajectoryFrom(t, cut);
  EXPECT_NEAR(tail.duration(), t.duration() - cut, 1e-9);
  for (double s = 0.0; s <= tail.duration(); s += 0.01) {
    const env::ReferenceSample a = tail.sample(s);
    const env::ReferenceSample b = t.sample(cut + s);
    EXPECT_LT((a.position - b.position).norm(), 1e-7) << s;
    EXPECT_LT((a.velocity - b.velocity).norm(), 1e-6) << s;
    EXPECT_NEAR(a.yaw, b.yaw, 1e-7) << s;
  }
  const env::Trajectory end = env::trajectoryFrom(t, t.duration() + 1.0);
  EXPECT_LT((end.sample(0.0).position - waypoints.back()).norm(), 1e-9);
  EXPECT_THROW(env::trajectoryFrom(env::Trajectory(), 0.0), std::invalid_argument);
}

TEST(SmoothPath, RejectsBadInput) {
  env::BoundaryState start;
  EXPECT_THROW(env::smoothPath({}, start, 0.0, std::nullopt, kLimits), std::invalid_argument);
  EXPECT_THROW(env::smoothPath({{1, 0, 0}}, start, 0.0, std::nullopt, {0.0, 1.0, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(env::smoothPath({{std::nan(""), 0, 0}}, start, 0.0, std::nullopt, kLimits),
               std::invalid_argument);
}

TEST(SmoothPath, CruiseAllocationPassesAStraightWaypointNearTheSpeedLimitWithinTheLimits) {
  const env::BoundaryState start;  // at rest at the origin
  const std::vector<Eigen::Vector3d> waypoints{{3, 0, 0}, {6, 0, 0}, {9, 0, 0}};
  const env::Trajectory rest = env::smoothPath(waypoints, start, 0.0, std::nullopt, kLimits);
  const env::Trajectory cruise = env::smoothPath(waypoints, start, 0.0, std::nullopt, kLimits,
                                                 {env::TimeAllocation::cruise, 0});
  const auto speedAtSecond = [](const env::Trajectory& t) {
    return t.sample(t.segments()[0].duration + t.segments()[1].duration).velocity.norm();
  };
  EXPECT_GT(speedAtSecond(cruise), speedAtSecond(rest) + 0.5);
  EXPECT_LT(cruise.duration(), rest.duration());
  const env::TrajectoryPeaks peaks = env::samplePeaks(cruise, 1e-3);
  EXPECT_LE(peaks.speed, kLimits.max_speed);
  EXPECT_LE(peaks.acceleration, kLimits.max_acceleration);
  EXPECT_LT((cruise.sample(cruise.duration()).position - waypoints.back()).norm(), 1e-9);
  EXPECT_LT(cruise.sample(cruise.duration()).velocity.norm(), 1e-9);
}

TEST(SmoothPath, DefaultOptionsAreTheFiveArgumentPathExactly) {
  env::BoundaryState start;
  start.velocity = {1.0, 0.5, 0.0};
  const std::vector<Eigen::Vector3d> waypoints{{2, 1, 0}, {3, 3, 1}, {1, 4, 1}};
  const env::Trajectory a = env::smoothPath(waypoints, start, 0.2, 1.5, kLimits);
  const env::Trajectory b =
      env::smoothPath(waypoints, start, 0.2, 1.5, kLimits, env::SmoothPathOptions{});
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    EXPECT_EQ(a.segments()[i].duration, b.segments()[i].duration);
    EXPECT_EQ(a.segments()[i].coefficients, b.segments()[i].coefficients);
    EXPECT_EQ(a.segments()[i].yaw_coefficients, b.segments()[i].yaw_coefficients);
  }
}

TEST(SmoothPath, YawSegmentsEndTheTurnAtThatWaypointAndHoldIt) {
  const env::BoundaryState start;
  const std::vector<Eigen::Vector3d> waypoints{{4, 0, 0}, {8, 0, 0}, {12, 0, 0}};
  const env::Trajectory t =
      env::smoothPath(waypoints, start, 0.0, 0.6, kLimits, {env::TimeAllocation::cruise, 1});
  const double first = t.segments()[0].duration;
  EXPECT_NEAR(t.sample(first).yaw, 0.6, 1e-9);
  EXPECT_NEAR(t.sample(first).yaw_rate, 0.0, 1e-9);
  EXPECT_NEAR(t.sample(0.5 * first).yaw, 0.3, 1e-9);  // the smoothstep's midpoint
  for (double s = first; s <= t.duration(); s += 0.05) EXPECT_NEAR(t.sample(s).yaw, 0.6, 1e-12);
  EXPECT_LE(env::samplePeaks(t, 1e-3).yaw_rate, kLimits.max_yaw_rate);
  // A turn the first segment is too short for runs on into the next ones, within the rate.
  const env::Trajectory wide =
      env::smoothPath(waypoints, start, 0.0, 3.0, kLimits, {env::TimeAllocation::cruise, 1});
  EXPECT_LE(env::samplePeaks(wide, 1e-3).yaw_rate, kLimits.max_yaw_rate);
  EXPECT_LT(std::abs(wide.sample(wide.segments()[0].duration).yaw - 3.0), 3.0);
  EXPECT_NEAR(wide.sample(wide.duration()).yaw, 3.0, 1e-9);
}

}  // namespace
}  // namespace peacock::env
