#include "planners/frontier/frontier_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bench/sim/episode_runner.hpp"
#include "bench/sim/simulated_world.hpp"
#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "tests/bench/test_scenarios.hpp"
#include "tests/planners/frontier/frontier_test_maps.hpp"

namespace peacock::planners {
namespace {

using frontier_test::handMapParams;
using frontier_test::markFreeBlock;
using frontier_test::markOccupiedBlock;

// Two rooms filling the bounds (x in [0, 12], y in [0, 6], z in [0, 3] m),
// split by an occupied wall at x in [8, 8.5]: the vehicle's room (west) and a
// room no path reaches (east). An unknown column in each room makes a frontier
// cluster: the east one nearer the vehicle, at (7, 3.25, 1.5), than the west
// one.
struct TwoRooms {
  env::OccupancyMap map{handMapParams()};
  PlannerContext context;
  env::VehicleState state;

  explicit TwoRooms(bool west_column = true) {
    for (int x = 0; x <= 23; ++x)
      for (int y = 0; y <= 11; ++y)
        for (int z = 0; z <= 5; ++z) {
          const bool east_column = x == 18 && y == 6;         // centre (9.25, 3.25)
          const bool west = west_column && x == 0 && y == 6;  // centre (0.25, 3.25)
          if (x == 16) {
            markOccupiedBlock(map, {x, y, z}, {x, y, z});
          } else if (!east_column && !west) {
            markFreeBlock(map, {x, y, z}, {x, y, z});
          }
        }
    context.map_bounds = {{0, 0, 0}, {12, 6, 3}};
    context.flight_volume = {context.map_bounds};
    context.goal_region = {{100, 100, 100}, {101, 101, 101}};
    context.camera.max_range = 15.0;
    context.seed = 7;
    state.position = {7.0, 3.25, 1.5};
  }
};

FrontierParams roomParams() {
  FrontierParams p;
  p.viewpoint_radius_min = 1.5;
  p.viewpoint_radius_max = 2.5;
  p.viewpoint_radius_count = 3;
  p.min_visible_cells = 3;
  p.target_choice = TargetChoice::nearest;
  p.max_path_attempts = 40;
  p.path_iterations = 500;
  return p;
}

TEST(FrontierPlanner, RejectsInvalidParametersAndContexts) {
  FrontierParams bad;
  bad.viewpoint_radius_min = 0.0;
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
  FrontierPlanner planner{FrontierParams{}};
  PlannerContext context;
  context.map_bounds = {{0, 0, 0}, {1, 1, 1}};
  context.map_resolution = 0.0;
  EXPECT_THROW(planner.setup(context), env::InputError);
  context.map_resolution = 0.5;
  context.max_yaw_rate = -1.0;
  EXPECT_THROW(planner.setup(context), env::InputError);
}

TEST(FrontierPlanner, UnreachableTargetIsBlacklistedAndTheNextIsChosen) {
  const TwoRooms rooms;
  FrontierPlanner planner(roomParams());
  planner.setup(rooms.context);
  const PlanResult result = planner.plan({rooms.state, rooms.map, 0.0, nullptr});
  ASSERT_EQ(planner.clusters().size(), 2u);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.message;
  ASSERT_TRUE(planner.target().has_value());
  // The east column's viewpoints are nearer but unreachable: tried,
  // blacklisted, and the west one is the target.
  EXPECT_LT(planner.target()->position.x(), 8.0);
  EXPECT_GT(planner.blacklist().size(), 0u);
  // The nearest east viewpoints, 1.5 m north and south of the column, were
  // among them.
  EXPECT_TRUE(planner.blacklist().contains({9.25, 3.25 + 1.5, 1.5}, 0.0));
  EXPECT_TRUE(planner.blacklist().contains({9.25, 3.25 - 1.5, 1.5}, 0.0));
  EXPECT_FALSE(result.trajectory.empty());
  const env::ReferenceSample end = result.trajectory.sample(result.trajectory.duration());
  EXPECT_LT((end.position - planner.target()->position).norm(), 1e-6);
  EXPECT_LT(end.velocity.norm(), 1e-6);
  for (const auto& [name, value] : result.stats.counters) {
    if (name == "clusters") {
      EXPECT_EQ(value, 2.0);
    }
    if (name == "path_attempts") {
      EXPECT_GE(value, 2.0);
    }
  }
}

// Unreachable viewpoints are informative views that cannot be flown to: no_feasible_move, which
// tables count apart from exploration_complete.
TEST(FrontierPlanner, OnlyUnreachableTargetsEndsNoFeasibleMove) {
  const TwoRooms rooms(false);
  FrontierPlanner planner(roomParams());
  planner.setup(rooms.context);
  PlanResult result = planner.plan({rooms.state, rooms.map, 0.0, nullptr});
  ASSERT_EQ(planner.clusters().size(), 1u);
  // Every viewpoint tried and blacklisted: a hold this cycle...
  EXPECT_EQ(result.status, PlanStatus::recovery) << result.message;
  EXPECT_FALSE(result.trajectory.empty());
  // ... and nothing reachable is left on the next.
  result = planner.plan({rooms.state, rooms.map, result.replan_after, nullptr});
  EXPECT_EQ(result.status, PlanStatus::no_feasible_move) << result.message;
  EXPECT_NE(result.message.find("unreachable (1 clusters, 0 without a valid viewpoint"),
            std::string::npos)
      << result.message;
}

// Clusters no free pose sees enough of (FUEL's dormant frontiers) count as explored.
TEST(FrontierPlanner, OnlyDormantClustersEndNoInformativeMove) {
  const TwoRooms rooms(false);
  FrontierParams p = roomParams();
  p.min_visible_cells = 1000000;  // no viewpoint sees that many cells of a cluster
  FrontierPlanner planner(p);
  planner.setup(rooms.context);
  const PlanResult result = planner.plan({rooms.state, rooms.map, 0.0, nullptr});
  ASSERT_EQ(planner.clusters().size(), 1u);
  EXPECT_EQ(result.status, PlanStatus::no_informative_move) << result.message;
  EXPECT_NE(result.message.find("no cluster with a valid viewpoint left (1 clusters, 1 without"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(planner.blacklist().size(), 0u);
}

// A start whose vehicle sphere holds cells the yaw recoveries never map (here an unknown
// column beside it, in a static map) leaves frontiers but no way out: after
// max_start_recoveries turns that is no_feasible_move, not a planner failure.
TEST(FrontierPlanner, AStartThatStaysInvalidAfterItsRecoveriesIsNoFeasibleMove) {
  TwoRooms rooms;
  rooms.state.position = {0.6, 3.25, 1.5};  // 0.1 m from the unknown west column
  FrontierPlanner planner(roomParams());
  planner.setup(rooms.context);
  double t = 0.0;
  PlanResult r;
  int recoveries = 0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    r = planner.plan({rooms.state, rooms.map, t, nullptr});
    if (r.status != PlanStatus::recovery) break;
    ++recoveries;
    rooms.state.yaw = r.trajectory.sample(r.trajectory.duration()).yaw;
    t += r.replan_after;
  }
  EXPECT_EQ(recoveries, roomParams().max_start_recoveries);
  EXPECT_EQ(r.status, PlanStatus::no_feasible_move) << r.message;
  EXPECT_NE(r.message.find("stays invalid for path planning"), std::string::npos) << r.message;
}

// Every informative target unreachable for max_failed_cycles cycles is "every candidate
// infeasible" (no_feasible_move), not a failure of the planner; until 2026-12-22 it ended
// planner_failed (3 tree-field episodes of results/across_worlds).
TEST(FrontierPlanner, NoPathForSetCyclesEndsNoFeasibleMoveWithTheReason) {
  const TwoRooms rooms(false);
  FrontierParams p = roomParams();
  p.max_path_attempts = 1;
  p.blacklist_duration = 0.0;  // retry the same target every cycle
  p.max_failed_cycles = 3;
  FrontierPlanner planner(p);
  planner.setup(rooms.context);
  double t = 0.0;
  for (int cycle = 1; cycle < 3; ++cycle) {
    const PlanResult hold = planner.plan({rooms.state, rooms.map, t, nullptr});
    ASSERT_EQ(hold.status, PlanStatus::recovery) << hold.message;
    EXPECT_EQ(planner.failedCycles(), cycle);
    t += hold.replan_after;
  }
  const PlanResult failed = planner.plan({rooms.state, rooms.map, t, nullptr});
  EXPECT_EQ(failed.status, PlanStatus::no_feasible_move);
  EXPECT_NE(failed.message.find("no path"), std::string::npos) << failed.message;
  EXPECT_NE(failed.message.find("3 consecutive cycles"), std::string::npos) << failed.message;
}

TEST(FrontierPlanner, KeepsItsPlanUntilAReplanIsDue) {
  const TwoRooms rooms;
  FrontierParams p = roomParams();
  p.replan_period = 100.0;
  FrontierPlanner planner(p);
  planner.setup(rooms.context);
  const PlanResult first = planner.plan({rooms.state, rooms.map, 0.0, nullptr});
  ASSERT_EQ(first.status, PlanStatus::ok) << first.message;
  EXPECT_EQ(planner.replanReason(), "no plan");
  const double t = first.replan_after;
  const env::ReferenceSample now = first.trajectory.sample(t);
  env::VehicleState moved = rooms.state;
  moved.position = now.position;
  moved.velocity = now.velocity;
  const PlanResult second = planner.plan({moved, rooms.map, t, &now});
  ASSERT_EQ(second.status, PlanStatus::ok);
  EXPECT_EQ(planner.replanReason(), "");
  EXPECT_NEAR(second.trajectory.duration(), first.trajectory.duration() - t, 1e-9);
  EXPECT_LT((second.trajectory.sample(0.0).position - now.position).norm(), 1e-9);
}

TEST(FrontierPlanner, AnAcceleratingStartStillGetsAPlanWithinTheLimits) {
  // Mid-flight references as the maze episodes hand them over: about 9.6 m/s^2 of braking
  // acceleration, and jerk, that a new plan inherits. A minimum-snap curve from such a state to
  // a target some metres off can overshoot the speed or acceleration limit whatever its timing
  // (env::smoothPath keeps the least-violating one), so the planner has to check, then brake first
  // or keep flying something within them.
  // One free hall, x in [0, 20], y in [0, 10], z in [0, 6] m, its only unknown cells a column at
  // its east end (x = 19.75, y = 5.25): the chosen viewpoint is where the recorded one was.
  env::OccupancyMap map{handMapParams()};
  for (int x = 0; x <= 39; ++x)
    for (int y = 0; y <= 19; ++y)
      for (int z = 0; z <= 11; ++z)
        if (!(x == 39 && y == 10)) markFreeBlock(map, {x, y, z}, {x, y, z});
  PlannerContext context;
  context.map_bounds = {{0, 0, 0}, {20, 10, 6}};
  context.flight_volume = {context.map_bounds};
  context.goal_region = {{100, 100, 100}, {101, 101, 101}};
  context.camera.max_range = 15.0;
  context.seed = 7;
  const env::MotionLimits limits = limitsOf(context);
  int over_before_check = 0, planned = 0;
  for (int k = 0; k < 12; ++k) {
    // A state recorded in the default dynamic maze episode, turned by k * 30 deg about z.
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(2.0 * std::numbers::pi * k / 12.0, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    env::ReferenceSample moving;
    moving.position = {11.5, 5.65, 1.0};  // the target 5.6 m ahead, 2 m up
    moving.velocity = turn * Eigen::Vector3d(0.990, 0.843, 0.173);
    moving.acceleration = turn * Eigen::Vector3d(-7.754, -5.105, -2.284);
    moving.jerk = turn * Eigen::Vector3d(-2.404, 9.522, -6.224);
    const env::BoundaryState start{moving.position, moving.velocity, moving.acceleration,
                                   moving.jerk};
    env::VehicleState state;
    state.position = moving.position;
    state.velocity = moving.velocity;
    state.yaw = 6.5186 - 2.0 * std::numbers::pi;
    FrontierPlanner planner(roomParams());
    planner.setup(context);
    const PlanResult result = planner.plan({state, map, 0.0, &moving});
    ASSERT_FALSE(result.trajectory.empty()) << k << ": " << result.message;
    // The start's own speed and acceleration are within the limits, so the limits hold.
    EXPECT_TRUE(env::withinLimits(result.trajectory, start, limits)) << k << ": " << result.message;
    // Would the direct env::smoothPath to the chosen target have broken them? (The check is what
    // this test is about: some of these starts must need it.)
    if (result.status == PlanStatus::ok && planner.target()) {
      ++planned;
      const env::Trajectory direct = env::smoothPath({planner.target()->position}, start, state.yaw,
                                                     planner.target()->yaw, limits);
      if (!env::withinLimits(direct, start, limits)) ++over_before_check;
    }
  }
  EXPECT_GT(planned, 6);
  EXPECT_GT(over_before_check, 0);
}

TEST(FrontierPlanner, SameSeedGivesIdenticalEpisodeRecords) {
  const bench::testing::TempScenario file("time_limit: 12\n", "frontier_determinism");
  const bench::SimulatedWorld world = bench::loadSimulatedWorld(env::loadScenario(file.path()));
  for (const auto mode : {env::VehicleMode::kinematic, env::VehicleMode::dynamic}) {
    std::string json[2];
    std::uint64_t hash[2] = {0, 0};
    for (int run = 0; run < 2; ++run) {
      FrontierPlanner planner{FrontierParams{}};
      bench::EpisodeOptions options;
      options.mode = mode;
      options.seed = 3;
      const bench::EpisodeOutput out = bench::runEpisode(world, planner, options);
      json[run] = metrics::episodeJson(out.record, metrics::currentBuildInfo());
      hash[run] = out.record.map_hash;
      EXPECT_GT(out.record.end_time_s, 1.0)
          << out.record.status << ": " << out.record.status_detail;
    }
    EXPECT_EQ(json[0], json[1]);
    EXPECT_EQ(hash[0], hash[1]);
  }
}

}  // namespace
}  // namespace peacock::planners
