#include "planners/rrt/rrt_planner.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include <string>

#include "bench/sim/episode_runner.hpp"
#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "env/trajectory/yaw_policy.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "planners/common/visibility.hpp"
#include "tests/bench/test_scenarios.hpp"
#include "tests/planners/plan_counter.hpp"
#include "tests/planners/rrt/rrt_test_world.hpp"

namespace peacock::planners {
namespace {

using testing::RrtRoom;

RrtParams testParams() {
  RrtParams p;
  p.extension_range = 1.5;
  p.cutoff_nodes = 300;
  return p;
}

env::VehicleState at(const Eigen::Vector3d& p, double yaw = 0.0) {
  env::VehicleState s;
  s.position = p;
  s.yaw = yaw;
  return s;
}

using testing::counter;

bool sameTrajectory(const env::Trajectory& a, const env::Trajectory& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    const auto& x = a.segments()[i];
    const auto& y = b.segments()[i];
    if (x.duration != y.duration || x.coefficients != y.coefficients ||
        x.yaw_coefficients != y.yaw_coefficients || x.explicit_yaw != y.explicit_yaw) {
      return false;
    }
  }
  return true;
}

class RrtPlannerTest : public ::testing::TestWithParam<TreeKind> {};

// Issue 27 item 13: motion_step 100 passed validation, then every cycle failed inside OMPL
// ("The fraction of the extent must be larger than 0 and less than 1").
TEST_P(RrtPlannerTest, AMotionStepLongerThanAMapCellIsRefusedAtSetup) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.motion_step = 100.0;
  RrtPlanner planner(params, GetParam());
  try {
    planner.setup(room.context);
    ADD_FAILURE() << "accepted motion_step 100";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "motion_step");
  }
  params.motion_step = room.context.map_resolution;
  RrtPlanner at_the_cell(params, GetParam());
  EXPECT_NO_THROW(at_the_cell.setup(room.context));
}

TEST_P(RrtPlannerTest, FliesTheBestBranchTowardTheUnknownPocketWithinTheLimits) {
  const RrtRoom room;
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  const env::VehicleState state = at({1.0, 1.0, 1.5});
  const PlanResult r = planner.plan({state, room.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  EXPECT_EQ(planner.name(), toString(GetParam()));
  const auto& cycle = planner.lastCycle();
  ASSERT_GE(cycle.best_branch.size(), 2u);
  // Only the pocket behind the wall is unknown inside the bounds: the best vertex sees it, so
  // its branch went through the gap (y > 4) to beyond the wall.
  const Eigen::Vector3d best =
      cycle.vertices[static_cast<std::size_t>(cycle.best_branch.back())].position;
  EXPECT_GT(best.x(), 4.5);
  bool through_gap = false;
  for (int v : cycle.best_branch) {
    through_gap = through_gap || cycle.vertices[static_cast<std::size_t>(v)].position.y() > 3.9;
  }
  EXPECT_TRUE(through_gap);
  // The flight (continuous executor): from the start through the first edge's end at speed,
  // where the next cycle plans, then on along the rest of the branch (or a look-ahead) to rest,
  // within the limits, turned to the first vertex's sampled yaw.
  EXPECT_LT((r.trajectory.sample(0.0).position - state.position).norm(), 1e-12);
  const Eigen::Vector3d first =
      cycle.vertices[static_cast<std::size_t>(cycle.best_branch[1])].position;
  const env::ReferenceSample replan = r.trajectory.sample(r.replan_after);
  EXPECT_LT((replan.position - first).norm(), 1e-9);
  EXPECT_GT(replan.velocity.norm(), 0.5);
  EXPECT_EQ(counter(r, "rest_at_waypoint"), 0.0);
  const env::ReferenceSample end = r.trajectory.sample(r.trajectory.duration());
  EXPECT_GT((end.position - first).norm(), 0.1);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_NEAR(env::wrapAngle(end.yaw - cycle.yaws[static_cast<std::size_t>(cycle.best_branch[1])]),
              0.0, 1e-9);
  const env::TrajectoryPeaks peaks = env::samplePeaks(r.trajectory, 1e-3);
  EXPECT_LE(peaks.speed, room.context.max_speed);
  EXPECT_LE(peaks.acceleration, room.context.max_acceleration);
  EXPECT_LE(peaks.yaw_rate, room.context.max_yaw_rate);
  // The rest of the branch is remembered for the next tree.
  EXPECT_EQ(planner.rememberedBranch().size(), cycle.best_branch.size() - 2);
  // Counters.
  EXPECT_EQ(counter(r, "tree_nodes"), static_cast<double>(cycle.vertices.size()));
  // rrtstar evaluates each vertex at 4 yaws (mav_active_3d_planning's yaw planning).
  const double yaws_per_vertex = GetParam() == TreeKind::rrtstar ? 4.0 : 1.0;
  EXPECT_EQ(counter(r, "gain_evaluations"),
            yaws_per_vertex * static_cast<double>(cycle.vertices.size() - 1));
  EXPECT_GT(counter(r, "cells_visited"), 0.0);
  EXPECT_GT(counter(r, "rays_cast"), 0.0);
  EXPECT_GT(counter(r, "best_gain"), 0.0);
  EXPECT_GT(r.stats.map_lookups, 0u);
  // Every vertex and edge is in known free space for the vehicle sphere (radius + clearance).
  common::VehicleValidity validity(room.context, {});
  validity.treatAsFreeAround(state.position);
  for (std::size_t i = 1; i < cycle.vertices.size(); ++i) {
    const TreeVertex& v = cycle.vertices[i];
    EXPECT_TRUE(validity.motionValid(
        room.map, cycle.vertices[static_cast<std::size_t>(v.parent)].position, v.position));
  }
}

TEST_P(RrtPlannerTest, TheStopAndGoVariantRestsAtTheFirstEdgesEndAndReplansBefore) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.execution = common::ExecutionPattern::stop_and_go;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult r = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  const auto& cycle = planner.lastCycle();
  const Eigen::Vector3d first =
      cycle.vertices[static_cast<std::size_t>(cycle.best_branch[1])].position;
  const env::ReferenceSample end = r.trajectory.sample(r.trajectory.duration());
  EXPECT_LT((end.position - first).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_DOUBLE_EQ(r.replan_after,
                   std::max(0.5 * r.trajectory.duration(), r.trajectory.duration() - 0.3));
  EXPECT_EQ(counter(r, "rest_at_waypoint"), 1.0);
  // The same tree as the continuous executor's: only the flight differs.
  RrtPlanner continuous(testParams(), GetParam());
  continuous.setup(room.context);
  ASSERT_EQ(continuous.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  EXPECT_EQ(continuous.lastCycle().best_branch, cycle.best_branch);
}

// Over a chain of cycles flown from the moving reference, the continuous executor rests at an
// executed vertex only when its check forced it (counted), and the reference's speed at every
// other replan is well above rest.
TEST_P(RrtPlannerTest, ChainedContinuousCyclesRestOnlyWhenForced) {
  const RrtRoom room;  // the static map keeps the pocket unknown: every cycle heads for it
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  env::VehicleState state = at({1.0, 1.0, 1.5});
  std::optional<env::ReferenceSample> reference;
  int cycles = 0;
  int rests = 0;
  int moving_replans = 0;
  for (int i = 0; i < 12; ++i) {
    const PlanResult r = planner.plan({state, room.map, 0.0, reference ? &*reference : nullptr});
    if (r.status != PlanStatus::ok) break;
    ++cycles;
    const env::ReferenceSample next = r.trajectory.sample(r.replan_after);
    if (counter(r, "rest_at_waypoint") == 1.0) {
      ++rests;
    } else if (counter(r, "kept_previous") == 0.0) {
      EXPECT_GT(next.velocity.norm(), 0.5) << "cycle " << i;
      ++moving_replans;
    }
    state.position = next.position;
    state.velocity = next.velocity;
    state.yaw = next.explicit_yaw ? next.yaw : state.yaw;
    reference = next;
  }
  EXPECT_GT(cycles, 0);
  EXPECT_GT(moving_replans, rests);
}

// The gain of a vertex uses the sensor's range at the defaults (gain_range 0): each vertex's gain
// is the visibility gain of a frustum out to the camera's 15 m, not NBVP's 4.5 m of before.
TEST_P(RrtPlannerTest, AVertexsGainUsesTheSensorsRange) {
  const RrtRoom room;
  const auto gainsWith = [&](double gain_range, double frustum_range) {
    RrtParams params = testParams();
    params.gain_range = gain_range;
    params.yaw_samples = 1;
    RrtPlanner planner(params, GetParam());
    planner.setup(room.context);
    // (At 1 m no vertex sees anything: no_informative_move, with the tree still recorded.)
    planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
    const auto& c = planner.lastCycle();
    EXPECT_GT(c.vertices.size(), 1u);
    const common::Frustum frustum = common::Frustum::fromSensor(room.context, frustum_range);
    int positive = 0;
    for (std::size_t i = 1; i < c.vertices.size(); ++i) {
      const double g = common::visibilityGain(room.map, c.vertices[i].position, c.yaws[i], frustum,
                                              room.context.map_bounds, {1.0, 0.0, 0.0})
                           .gain;
      EXPECT_DOUBLE_EQ(c.gains[i], g) << "vertex " << i;
      positive += g > 0.0 ? 1 : 0;
    }
    return positive;
  };
  EXPECT_EQ(RrtParams{}.gain_range, 0.0);
  const int at_sensor_range = gainsWith(0.0, room.context.camera.max_range);
  const int at_short_range = gainsWith(1.0, 1.0);
  // The pocket lies more than a metre from every vertex near the start: only the sensor's
  // range sees it from there.
  EXPECT_GT(at_sensor_range, at_short_range);
}

// rrtstar as mav_active_3d_planning's RRT*: each vertex's yaw is the best of 4 evenly spaced
// ones, and parents are chosen on value (some differ from OMPL's length-based ones); with
// value_rewiring off and one yaw it is OMPL's RRT* as before 2026-12-21.
TEST(RrtStar, YawsAreTheBestOfFourAndParentsAreChosenOnValue) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.initial_nodes = 80;  // a denser tree, where value and length disagree more often
  RrtPlanner planner(params, TreeKind::rrtstar);
  planner.setup(room.context);
  const PlanResult r = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  const auto& c = planner.lastCycle();
  const common::Frustum frustum =
      common::Frustum::fromSensor(room.context, common::sensorRange(room.context));
  for (std::size_t i = 1; i < c.vertices.size(); ++i) {
    for (int k = 1; k < 4; ++k) {
      const double other = c.yaws[i] + k * std::numbers::pi / 2.0;
      const double g = common::visibilityGain(room.map, c.vertices[i].position, other, frustum,
                                              room.context.map_bounds, {1.0, 0.0, 0.0})
                           .gain;
      EXPECT_LE(g, c.gains[i] + 1e-9) << "vertex " << i << " yaw step " << k;
    }
  }
  EXPECT_GT(counter(r, "value_rewired"), 0.0);

  RrtParams ompl = params;
  ompl.value_rewiring = false;
  ompl.yaw_samples = 1;
  RrtPlanner plain(ompl, TreeKind::rrtstar);
  plain.setup(room.context);
  const PlanResult p = plain.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(p.status, PlanStatus::ok) << p.message;
  EXPECT_EQ(counter(p, "value_rewired"), 0.0);
  EXPECT_EQ(counter(p, "gain_evaluations"),
            static_cast<double>(plain.lastCycle().vertices.size() - 1));
}

TEST_P(RrtPlannerTest, ExecuteLengthFliesSeveralEdgesAndCutsTheLastOne) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.execute_length = 2.0;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult r = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  const auto& c = planner.lastCycle();
  double branch_length = 0.0;
  for (std::size_t k = 1; k < c.best_branch.size(); ++k) {
    branch_length += (c.vertices[static_cast<std::size_t>(c.best_branch[k])].position -
                      c.vertices[static_cast<std::size_t>(c.best_branch[k - 1])].position)
                         .norm();
  }
  // The flight follows the branch for 2 m of path (or all of it, or the first edge if longer).
  const Eigen::Vector3d end = r.trajectory.sample(r.trajectory.duration()).position;
  const Eigen::Vector3d start(1.0, 1.0, 1.5);
  const double first_edge =
      (c.vertices[static_cast<std::size_t>(c.best_branch[1])].position - start).norm();
  if (branch_length > 2.0 && first_edge < 2.0) {
    EXPECT_LE((end - start).norm(), 2.0 + 1e-9);
    EXPECT_GT((end - start).norm(), 0.0);
  }
}

TEST_P(RrtPlannerTest, AKnownRoomIsNoInformativeMoveAfterTheCutoff) {
  const RrtRoom room(false);
  RrtParams params = testParams();
  params.cutoff_nodes = 40;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult r = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(r.status, PlanStatus::no_informative_move) << r.message;
  EXPECT_EQ(counter(r, "tree_nodes"), 40.0);
  EXPECT_EQ(counter(r, "best_gain"), 0.0);
  EXPECT_TRUE(r.trajectory.empty());
}

TEST_P(RrtPlannerTest, ATreeThatCannotReachTheCutoffIsNotExplorationComplete) {
  // The same known room, but a sample budget that ends before the cutoff (as clutter or a
  // clearance wider than the gaps does): no gain anywhere in a stunted tree says nothing about
  // what is left to explore, so it is a move problem (hold and retry, then no_feasible_move).
  const RrtRoom room(false);
  RrtParams params = testParams();
  params.cutoff_nodes = 40;
  params.max_samples = 20;
  params.max_infeasible_cycles = 2;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult hold = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(hold.status, PlanStatus::recovery) << hold.message;
  EXPECT_NE(hold.message.find("could not grow"), std::string::npos) << hold.message;
  EXPECT_LT(counter(hold, "tree_nodes"), 40.0);
  const PlanResult stuck =
      planner.plan({at({1.0, 1.0, 1.5}), room.map, hold.replan_after, nullptr});
  EXPECT_EQ(stuck.status, PlanStatus::no_feasible_move) << stuck.message;
}

TEST_P(RrtPlannerTest, AnInvalidStartOrNoRoomToGrowIsNoFeasibleMove) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.max_samples = 300;
  params.max_infeasible_cycles = 1;  // from rest, the first such cycle ends the episode
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult in_wall = planner.plan({at({4.25, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(in_wall.status, PlanStatus::no_feasible_move);
  EXPECT_NE(in_wall.message.find("start"), std::string::npos);
  // An unmapped world: only the cells the vehicle is in count as free, no edge leaves them.
  const env::OccupancyMap unknown(common::testing::handMapParams());
  const PlanResult boxed = planner.plan({at({1.0, 1.0, 1.5}), unknown, 0.0, nullptr});
  EXPECT_EQ(boxed.status, PlanStatus::no_feasible_move) << boxed.message;
  EXPECT_EQ(planner.lastCycle().samples, 300u);
}

TEST_P(RrtPlannerTest, AStartWithinTheClearanceOfAWallPlansWithTheBareSphere) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.max_infeasible_cycles = 1;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  // 0.4 m from the wall's face: inside radius + clearance (0.45 m), outside the radius.
  const PlanResult near = planner.plan({at({3.6, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(near.status, PlanStatus::ok) << near.message;
  EXPECT_EQ(counter(near, "bare_clearance"), 1.0);
  EXPECT_TRUE(planner.lastCycle().bare_clearance);
  const PlanResult clear = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(counter(clear, "bare_clearance"), 0.0);
  // 0.3 m from it: the vehicle sphere touches a wall cell. From rest it escapes: the shortest
  // straight move to a valid position that never touches more wall cells on the way.
  const PlanResult escape = planner.plan({at({3.7, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(escape.status, PlanStatus::recovery) << escape.message;
  EXPECT_EQ(counter(escape, "escaped"), 1.0);
  const Eigen::Vector3d out = escape.trajectory.sample(escape.trajectory.duration()).position;
  common::ValidityParams bare;
  bare.clearance = 0.0;
  const common::VehicleValidity bare_validity(room.context, bare);
  EXPECT_TRUE(bare_validity.positionValid(room.map, out));
  EXPECT_LT(out.x(), 3.7);
  EXPECT_LE((out - Eigen::Vector3d(3.7, 1.0, 1.5)).norm(), 1.0 + 1e-9);
}

env::ReferenceSample moving(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  env::ReferenceSample r;
  r.position = p;
  r.velocity = v;
  r.explicit_yaw = true;
  return r;
}

// Every 1 ms sample of t is a valid vehicle position (radius + clearance) in known free space.
bool staysValid(const RrtRoom& room, const env::Trajectory& t, const Eigen::Vector3d& start) {
  common::VehicleValidity validity(room.context, {});
  validity.treatAsFreeAround(start);
  for (double s = 0.0; s <= t.duration(); s += 1e-3) {
    if (!validity.positionValid(room.map, t.sample(s).position)) return false;
  }
  return true;
}

TEST_P(RrtPlannerTest, AnInfeasibleTrajectoryFromAMovingStartBrakesToRestAndReplansFromThere) {
  const RrtRoom room;
  // stop_and_go: the continuous executor's longer candidates find a checked way back here, and
  // the brake is what this test is about (both executors share it).
  RrtParams params = testParams();
  params.execution = common::ExecutionPattern::stop_and_go;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  // 4 m/s toward the room's x = 0 side, 2.2 m from it: a stop straight ahead fits (the vehicle
  // sphere needs x >= 0.45), but every branch of the tree lies behind, and a smooth trajectory
  // that turns back to a vertex from this speed swings past x = 0.45.
  const env::ReferenceSample reference = moving({2.2, 3.0, 1.5}, {-4.0, 0.0, 0.0});
  const env::VehicleState state = at(reference.position);
  const PlanResult braking = planner.plan({state, room.map, 2.0, &reference});
  ASSERT_EQ(braking.status, PlanStatus::recovery) << braking.message;
  EXPECT_NE(braking.message.find("smooth trajectory"), std::string::npos) << braking.message;
  EXPECT_NE(braking.message.find("braking"), std::string::npos) << braking.message;
  EXPECT_EQ(counter(braking, "braked"), 1.0);
  EXPECT_EQ(counter(braking, "held"), 0.0);
  EXPECT_TRUE(planner.lastCycle().braked);
  // The brake: from the reference, straight along -x to rest, in known free space, within the
  // limits; the next cycle comes when it is at rest.
  const env::Trajectory& brake = braking.trajectory;
  EXPECT_LT((brake.sample(0.0).position - reference.position).norm(), 1e-12);
  EXPECT_LT((brake.sample(0.0).velocity - reference.velocity).norm(), 1e-9);
  const env::ReferenceSample stop = brake.sample(brake.duration());
  EXPECT_LT(stop.velocity.norm(), 1e-9);
  EXPECT_LT(stop.position.x(), reference.position.x());
  EXPECT_NEAR(stop.position.y(), 3.0, 1e-9);
  EXPECT_TRUE(staysValid(room, brake, reference.position));
  const env::TrajectoryPeaks peaks = env::samplePeaks(brake, 1e-3);
  EXPECT_LE(peaks.speed, 4.0 + 1e-9);
  EXPECT_LE(peaks.acceleration, room.context.max_acceleration);
  EXPECT_DOUBLE_EQ(braking.replan_after, brake.duration());
  // The best branch is kept for the next tree.
  EXPECT_FALSE(planner.rememberedBranch().empty());

  // From rest there, the next cycle flies again, re-inserting the remembered branch.
  const PlanResult next =
      planner.plan({at(stop.position), room.map, 2.0 + brake.duration(), &stop});
  ASSERT_EQ(next.status, PlanStatus::ok) << next.message;
  EXPECT_GT(planner.lastCycle().reseeded, 0u);
  EXPECT_TRUE(staysValid(room, next.trajectory, stop.position));
}

TEST_P(RrtPlannerTest, AMovingStartWithNoValidStopAndNoPreviousPlanIsNoFeasibleMove) {
  const RrtRoom room;
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  // 5 m/s toward x = 0 from 1.2 m: no stop within the limits keeps the sphere at x >= 0.45.
  const env::ReferenceSample reference = moving({1.2, 3.0, 1.5}, {-5.0, 0.0, 0.0});
  const PlanResult r = planner.plan({at(reference.position), room.map, 1.0, &reference});
  EXPECT_EQ(r.status, PlanStatus::no_feasible_move) << r.message;
  EXPECT_NE(r.message.find("neither a brake"), std::string::npos) << r.message;
  EXPECT_TRUE(r.trajectory.empty());
}

TEST_P(RrtPlannerTest, WithNoCheckedStopAMovingStartKeepsStoppingAlongThePreviousPlan) {
  const RrtRoom room;
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  const PlanResult first = planner.plan({at({1.0, 3.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(first.status, PlanStatus::ok) << first.message;
  // Later, a cell at the previous plan's end turned occupied, and the reference (as a test may
  // put it) moves at 5 m/s toward x = 0 from 1.2 m: no checked stop exists, so the rest of the
  // previous plan is handed over as it is.
  RrtRoom changed;
  common::testing::markOccupied(changed.map,
                                first.trajectory.sample(first.trajectory.duration()).position);
  const env::ReferenceSample reference = moving({1.2, 3.0, 1.5}, {-5.0, 0.0, 0.0});
  const double t = 0.5 * first.trajectory.duration();
  const PlanResult r = planner.plan({at(reference.position), changed.map, t, &reference});
  ASSERT_EQ(r.status, PlanStatus::recovery) << r.message;
  EXPECT_EQ(counter(r, "unchecked_stop"), 1.0);
  EXPECT_EQ(counter(r, "kept_previous"), 1.0);
  EXPECT_NEAR(r.trajectory.duration(), first.trajectory.duration() - t, 1e-9);
  EXPECT_LT((r.trajectory.sample(r.trajectory.duration()).position -
             first.trajectory.sample(first.trajectory.duration()).position)
                .norm(),
            1e-9);
}

TEST_P(RrtPlannerTest, FromRestANoMoveCycleHoldsAndOnlyMaxInfeasibleCyclesInARowEndIt) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.max_samples = 200;
  params.max_infeasible_cycles = 3;
  params.hold_duration = 0.25;
  params.recovery_yaw_step_deg = 0.0;  // hold instead of turning
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  // An unmapped world: no edge leaves the cells the vehicle is in.
  const env::OccupancyMap unknown(common::testing::handMapParams());
  const env::VehicleState state = at({1.0, 1.0, 1.5}, 0.4);
  for (int i = 0; i < 2; ++i) {
    const PlanResult held = planner.plan({state, unknown, 0.25 * i, nullptr});
    ASSERT_EQ(held.status, PlanStatus::recovery) << held.message;
    EXPECT_EQ(counter(held, "held"), 1.0);
    EXPECT_NE(held.message.find("no edge could be grown"), std::string::npos);
    EXPECT_DOUBLE_EQ(held.trajectory.duration(), 0.25);
    EXPECT_DOUBLE_EQ(held.replan_after, 0.25);
    const env::ReferenceSample end = held.trajectory.sample(0.25);
    EXPECT_EQ(end.position, state.position);
    EXPECT_DOUBLE_EQ(end.yaw, 0.4);
  }
  // A cycle that flies resets the count.
  ASSERT_EQ(planner.plan({state, room.map, 0.5, nullptr}).status, PlanStatus::ok);
  EXPECT_EQ(planner.plan({state, unknown, 1.0, nullptr}).status, PlanStatus::recovery);
  EXPECT_EQ(planner.plan({state, unknown, 1.25, nullptr}).status, PlanStatus::recovery);
  const PlanResult last = planner.plan({state, unknown, 1.5, nullptr});
  EXPECT_EQ(last.status, PlanStatus::no_feasible_move) << last.message;
  EXPECT_NE(last.message.find("3 cycles in a row"), std::string::npos) << last.message;
}

// A tree without a single edge from rest: turn in place by recovery_yaw_step_deg (NBVP's
// initialisation turn) so the camera sees more, rather than hold where nothing changes.
TEST_P(RrtPlannerTest, FromRestATreeWithoutAnEdgeTurnsInPlace) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.max_samples = 200;
  params.max_infeasible_cycles = 5;
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const env::OccupancyMap unknown(common::testing::handMapParams());
  const env::VehicleState state = at({1.0, 1.0, 1.5}, 0.4);
  const PlanResult turn = planner.plan({state, unknown, 0.0, nullptr});
  ASSERT_EQ(turn.status, PlanStatus::recovery) << turn.message;
  EXPECT_EQ(counter(turn, "turned"), 1.0);
  EXPECT_EQ(counter(turn, "held"), 0.0);
  EXPECT_NE(turn.message.find("turning in place"), std::string::npos) << turn.message;
  const env::ReferenceSample end = turn.trajectory.sample(turn.trajectory.duration());
  EXPECT_LT((end.position - state.position).norm(), 1e-12);
  EXPECT_NEAR(end.yaw, 0.4 + std::numbers::pi / 2.0, 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_DOUBLE_EQ(turn.replan_after, turn.trajectory.duration());
  // Within the yaw-rate limit: the rest-to-rest profile peaks at 35/16 of the mean rate.
  EXPECT_LE(35.0 / 16.0 * (std::numbers::pi / 2.0) / turn.trajectory.duration(),
            room.context.max_yaw_rate);
}

TEST_P(RrtPlannerTest, TheRememberedBranchIsRecheckedAndItsGainsRecomputed) {
  RrtRoom room;
  RrtParams params = testParams();
  params.yaw_samples = 1;  // a vertex's gain is then the one at its yaw, for either kind
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  // The next cycle starts at the executed vertex (at rest there, as a stop-and-go flight).
  const auto executedVertex = [&] {
    const auto& cycle = planner.lastCycle();
    return cycle.vertices[static_cast<std::size_t>(cycle.best_branch[1])].position;
  };
  ASSERT_EQ(planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  // What the first cycle kept of its best branch beyond the executed edge.
  const std::vector<RrtPlanner::BranchNode> kept = planner.rememberedBranch();
  ASSERT_GE(kept.size(), 2u);
  ASSERT_EQ(planner.plan({at(executedVertex()), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  const auto& c = planner.lastCycle();
  EXPECT_EQ(c.remembered, kept.size());
  EXPECT_EQ(c.reseeded, kept.size());
  const common::Frustum frustum = common::Frustum::fromCamera(room.context.camera, 4.5);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    EXPECT_LT((c.vertices[k + 1].position - kept[k].position).norm(), 1e-9);
    EXPECT_EQ(c.yaws[k + 1], kept[k].yaw);
    // Gains are recomputed against today's map, not carried over.
    EXPECT_EQ(c.gains[k + 1], common::visibilityGain(room.map, kept[k].position, kept[k].yaw,
                                                     frustum, room.context.map_bounds, {})
                                  .gain);
  }

  // The edge between the next kept pair became occupied: the second is dropped, the first kept.
  const std::vector<RrtPlanner::BranchNode> next = planner.rememberedBranch();
  ASSERT_GE(next.size(), 2u);
  common::testing::markOccupied(room.map, 0.5 * (next[0].position + next[1].position));
  ASSERT_EQ(planner.plan({at(executedVertex()), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  const auto& d = planner.lastCycle();
  EXPECT_EQ(d.remembered, next.size());
  EXPECT_LT(d.reseeded, next.size());
  EXPECT_LT((d.vertices[1].position - next[0].position).norm(), 1e-9);
  for (const TreeVertex& v : d.vertices) EXPECT_GT((v.position - next[1].position).norm(), 1e-9);
}

TEST_P(RrtPlannerTest, SameSeedSameCyclesWhateverRanBefore) {
  const RrtRoom room;
  auto run = [&](std::uint64_t seed) {
    PlannerContext context = room.context;
    context.seed = seed;
    RrtPlanner planner(testParams(), GetParam());
    planner.setup(context);
    std::vector<PlanResult> out;
    env::VehicleState state = at({1.0, 1.0, 1.5});
    for (int i = 0; i < 3; ++i) {
      out.push_back(planner.plan({state, room.map, 0.0, nullptr}));
      if (out.back().status != PlanStatus::ok) break;
      state.position = out.back().trajectory.sample(out.back().trajectory.duration()).position;
    }
    return out;
  };
  const auto a = run(5);
  (void)run(6);  // another planner in the same process in between
  const auto b = run(5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].status, b[i].status);
    EXPECT_TRUE(sameTrajectory(a[i].trajectory, b[i].trajectory)) << "cycle " << i;
    EXPECT_EQ(a[i].stats.counters, b[i].stats.counters);
  }
  const auto c = run(6);
  EXPECT_FALSE(sameTrajectory(a[0].trajectory, c[0].trajectory));
}

TEST_P(RrtPlannerTest, BadParametersFailEveryCycleWithTheReason) {
  const RrtRoom room;
  RrtParams params;
  params.gain_range = 0.05;  // inside the camera's minimum range
  RrtPlanner planner(params, GetParam());
  planner.setup(room.context);
  const PlanResult r = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(r.status, PlanStatus::failed);
  EXPECT_FALSE(r.message.empty());
}

// Two episodes with the same seed give identical records, alone and after another episode in
// the same process (OMPL's global RNG state must not leak in).
TEST_P(RrtPlannerTest, EpisodeRecordsAreIdenticalAloneAndAfterAnotherEpisode) {
  const bench::testing::TempScenario file("time_limit: 5\n");
  const bench::SimulatedWorld world = bench::loadSimulatedWorld(env::loadScenario(file.path()));
  auto episode = [&](std::uint64_t seed) {
    RrtPlanner planner(RrtParams{}, GetParam());
    bench::EpisodeOptions options;
    options.seed = seed;
    const bench::EpisodeOutput out = bench::runEpisode(world, planner, options);
    return metrics::episodeJson(out.record, metrics::currentBuildInfo());
  };
  const std::string alone = episode(3);
  EXPECT_NE(alone.find("tree_nodes"), std::string::npos);
  (void)episode(4);
  EXPECT_EQ(episode(3), alone);
}

INSTANTIATE_TEST_SUITE_P(Kinds, RrtPlannerTest, ::testing::Values(TreeKind::rrt, TreeKind::rrtstar),
                         [](const ::testing::TestParamInfo<TreeKind>& kind) {
                           return std::string(toString(kind.param));
                         });

}  // namespace
}  // namespace peacock::planners
