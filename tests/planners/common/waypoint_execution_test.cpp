#include "planners/common/waypoint_execution.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace peacock::planners::common {
namespace {

const env::MotionLimits kLimits{5.0, 10.0, 3.0};

ExecutionRequest straightRequest() {
  ExecutionRequest r;
  r.executed = {{3.0, 0.0, 1.5}};
  r.continuation = {{6.0, 0.0, 1.5}, {8.0, 2.0, 1.5}};
  r.look_ahead = 3.0;
  r.start.position = {0.0, 0.0, 1.5};
  r.start_yaw = 0.0;
  r.final_yaw = 0.5;
  r.limits = kLimits;
  r.lead_time = 0.3;
  return r;
}

bool sameTrajectory(const env::Trajectory& a, const env::Trajectory& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    if (a.segments()[i].duration != b.segments()[i].duration ||
        a.segments()[i].coefficients != b.segments()[i].coefficients ||
        a.segments()[i].yaw_coefficients != b.segments()[i].yaw_coefficients) {
      return false;
    }
  }
  return true;
}

const auto kAcceptAll = [](const env::Trajectory&) { return true; };

TEST(PlanExecution, ContinuousPassesThePrefixEndAtSpeedAndRestsAtTheContinuationsEnd) {
  const ExecutionRequest request = straightRequest();
  const std::optional<ExecutionPlan> plan = planExecution(request, kAcceptAll);
  ASSERT_TRUE(plan);
  EXPECT_FALSE(plan->rests_at_prefix_end);
  EXPECT_FALSE(plan->used_look_ahead);
  EXPECT_EQ(plan->rejected, 0);
  const env::ReferenceSample replan = plan->trajectory.sample(plan->replan_after);
  EXPECT_LT((replan.position - request.executed.back()).norm(), 1e-9);
  EXPECT_GT(replan.velocity.norm(), 1.0);  // a stop-and-go leg is at rest there
  const env::ReferenceSample end = plan->trajectory.sample(plan->trajectory.duration());
  EXPECT_LT((end.position - request.continuation.back()).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_NEAR(end.yaw, 0.5, 1e-9);
  const env::TrajectoryPeaks peaks = env::samplePeaks(plan->trajectory, 1e-3);
  EXPECT_LE(peaks.speed, kLimits.max_speed);
  EXPECT_LE(peaks.acceleration, kLimits.max_acceleration);
}

TEST(PlanExecution, APrefixOfSeveralPointsReplansAtItsLastPoint) {
  ExecutionRequest request = straightRequest();
  request.executed = {{2.0, 0.0, 1.5}, {3.0, 1.0, 1.5}};
  const std::optional<ExecutionPlan> plan = planExecution(request, kAcceptAll);
  ASSERT_TRUE(plan);
  EXPECT_LT((plan->trajectory.sample(plan->replan_after).position - request.executed.back()).norm(),
            1e-9);
  // A first point at the start is skipped by env::smoothPath; the passing time still counts right.
  request.executed = {request.start.position, {2.0, 0.0, 1.5}, {3.0, 1.0, 1.5}};
  const std::optional<ExecutionPlan> skipped = planExecution(request, kAcceptAll);
  ASSERT_TRUE(skipped);
  EXPECT_DOUBLE_EQ(skipped->replan_after, plan->replan_after);
}

TEST(PlanExecution, RejectedContinuationsFallBackInOrderToTheLookAheadThenARest) {
  const ExecutionRequest request = straightRequest();
  // Refuse anything that ends beyond x = 5.5: the whole branch and its first point go, the
  // 3 m look-ahead (to x = 6) too, and the half one (x = 4.5) passes.
  const auto shortOnly = [](const env::Trajectory& t) {
    return t.sample(t.duration()).position.x() < 5.5;
  };
  const std::optional<ExecutionPlan> look = planExecution(request, shortOnly);
  ASSERT_TRUE(look);
  EXPECT_TRUE(look->used_look_ahead);
  EXPECT_FALSE(look->rests_at_prefix_end);
  EXPECT_EQ(look->rejected, 3);
  EXPECT_LT((look->trajectory.sample(look->trajectory.duration()).position -
             Eigen::Vector3d(4.5, 0.0, 1.5))
                .norm(),
            1e-9);
  EXPECT_GT(look->trajectory.sample(look->replan_after).velocity.norm(), 0.5);

  // Nothing past the prefix's end: a forced rest there, replanning lead_time before it.
  const auto noFurther = [](const env::Trajectory& t) {
    return t.sample(t.duration()).position.x() < 3.0 + 1e-6;
  };
  const std::optional<ExecutionPlan> rest = planExecution(request, noFurther);
  ASSERT_TRUE(rest);
  EXPECT_TRUE(rest->rests_at_prefix_end);
  EXPECT_EQ(rest->rejected, 4);
  EXPECT_DOUBLE_EQ(rest->replan_after, rest->trajectory.duration() - 0.3);

  // Nothing at all.
  EXPECT_FALSE(planExecution(request, [](const env::Trajectory&) { return false; }));
}

TEST(PlanExecution, StopAndGoIsTheSmoothPathToRestAtThePrefixEnd) {
  ExecutionRequest request = straightRequest();
  request.pattern = ExecutionPattern::stop_and_go;
  const std::optional<ExecutionPlan> plan = planExecution(request, kAcceptAll);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->rests_at_prefix_end);
  const env::Trajectory expected = env::smoothPath(request.executed, request.start,
                                                   request.start_yaw, request.final_yaw, kLimits);
  EXPECT_TRUE(sameTrajectory(plan->trajectory, expected));
  EXPECT_DOUBLE_EQ(plan->replan_after,
                   std::max(0.5 * expected.duration(), expected.duration() - 0.3));
}

TEST(PlanExecution, NoContinuationAndNoLookAheadRestsAndAnEmptyPrefixThrows) {
  ExecutionRequest request = straightRequest();
  request.continuation.clear();
  request.look_ahead = 0.0;
  const std::optional<ExecutionPlan> plan = planExecution(request, kAcceptAll);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->rests_at_prefix_end);
  request.executed.clear();
  EXPECT_THROW(planExecution(request, kAcceptAll), std::invalid_argument);
}

TEST(ExecutionPattern, NamesRoundTrip) {
  for (const ExecutionPattern p : {ExecutionPattern::continuous, ExecutionPattern::stop_and_go}) {
    EXPECT_EQ(executionPatternFromString(toString(p)), p);
  }
  EXPECT_FALSE(executionPatternFromString("stop"));
}

}  // namespace
}  // namespace peacock::planners::common
