#include "planners/rrt/rrt_planner.hpp"

#include <gtest/gtest.h>

#include <string>

#include "bench/episode_runner.hpp"
#include "env/scenario.hpp"
#include "env/yaw_policy.hpp"
#include "metrics/build_info.hpp"
#include "metrics/episode_json.hpp"
#include "planners/common/smooth_path.hpp"
#include "planners/common/visibility.hpp"
#include "tests/bench/test_scenarios.hpp"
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

double counter(const PlanResult& r, const std::string& name) {
  for (const auto& [n, v] : r.stats.counters) {
    if (n == name) return v;
  }
  ADD_FAILURE() << "no counter " << name;
  return -1.0;
}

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
  // The flight: from the start, its first edge, ending at rest, within the limits, turned to the
  // first vertex's sampled yaw.
  EXPECT_LT((r.trajectory.sample(0.0).position - state.position).norm(), 1e-12);
  const Eigen::Vector3d first =
      cycle.vertices[static_cast<std::size_t>(cycle.best_branch[1])].position;
  const env::ReferenceSample end = r.trajectory.sample(r.trajectory.duration());
  EXPECT_LT((end.position - first).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_NEAR(env::wrapAngle(end.yaw - cycle.yaws[static_cast<std::size_t>(cycle.best_branch[1])]),
              0.0, 1e-9);
  const common::TrajectoryPeaks peaks = common::samplePeaks(r.trajectory, 1e-3);
  EXPECT_LE(peaks.speed, room.context.max_speed);
  EXPECT_LE(peaks.acceleration, room.context.max_acceleration);
  EXPECT_LE(peaks.yaw_rate, room.context.max_yaw_rate);
  EXPECT_DOUBLE_EQ(r.replan_after,
                   std::max(0.5 * r.trajectory.duration(), r.trajectory.duration() - 0.3));
  // The rest of the branch is remembered for the next tree.
  EXPECT_EQ(planner.rememberedBranch().size(), cycle.best_branch.size() - 2);
  // Counters.
  EXPECT_EQ(counter(r, "tree_nodes"), static_cast<double>(cycle.vertices.size()));
  EXPECT_EQ(counter(r, "gain_evaluations"), static_cast<double>(cycle.vertices.size() - 1));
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

TEST_P(RrtPlannerTest, AnInvalidStartOrNoRoomToGrowIsNoFeasibleMove) {
  const RrtRoom room;
  RrtParams params = testParams();
  params.max_samples = 300;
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
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  // 0.4 m from the wall's face: inside radius + clearance (0.45 m), outside the radius.
  const PlanResult near = planner.plan({at({3.6, 1.0, 1.5}), room.map, 0.0, nullptr});
  ASSERT_EQ(near.status, PlanStatus::ok) << near.message;
  EXPECT_EQ(counter(near, "bare_clearance"), 1.0);
  EXPECT_TRUE(planner.lastCycle().bare_clearance);
  const PlanResult clear = planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr});
  EXPECT_EQ(counter(clear, "bare_clearance"), 0.0);
  // 0.3 m from it: the vehicle itself would touch the wall.
  EXPECT_EQ(planner.plan({at({3.7, 1.0, 1.5}), room.map, 0.0, nullptr}).status,
            PlanStatus::no_feasible_move);
}

TEST_P(RrtPlannerTest, TheRememberedBranchIsRecheckedAndItsGainsRecomputed) {
  const Eigen::Vector3d n1(2.0, 1.0, 1.5);
  const Eigen::Vector3d n2(2.0, 2.5, 1.5);
  RrtRoom room;
  RrtPlanner planner(testParams(), GetParam());
  planner.setup(room.context);
  planner.setRememberedBranch({{n1, 0.3}, {n2, -1.0}});
  ASSERT_EQ(planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  const auto& c = planner.lastCycle();
  EXPECT_EQ(c.reseeded, 2u);
  EXPECT_EQ(c.vertices[1].position, n1);
  EXPECT_EQ(c.vertices[2].position, n2);
  EXPECT_EQ(c.vertices[2].parent, 1);
  EXPECT_EQ(c.yaws[2], -1.0);
  const common::Frustum frustum = common::Frustum::fromCamera(room.context.camera, 4.5);
  EXPECT_EQ(c.gains[2],
            common::visibilityGain(room.map, n2, -1.0, frustum, room.context.map_bounds, {}).gain);

  // The edge n1 -> n2 became occupied: n2 is dropped, n1 kept.
  common::testing::markOccupied(room.map, {2.25, 1.75, 1.75});
  planner.setRememberedBranch({{n1, 0.3}, {n2, -1.0}});
  ASSERT_EQ(planner.plan({at({1.0, 1.0, 1.5}), room.map, 0.0, nullptr}).status, PlanStatus::ok);
  const auto& d = planner.lastCycle();
  EXPECT_EQ(d.remembered, 2u);
  EXPECT_EQ(d.reseeded, 1u);
  EXPECT_EQ(d.vertices[1].position, n1);
  for (const TreeVertex& v : d.vertices) EXPECT_NE(v.position, n2);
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
