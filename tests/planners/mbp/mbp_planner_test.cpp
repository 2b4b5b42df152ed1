#include "planners/mbp/mbp_planner.hpp"

#include <gtest/gtest.h>

#include <string>

#include "bench/sim/episode_runner.hpp"
#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "planners/mbp/braking_check.hpp"
#include "tests/bench/test_scenarios.hpp"
#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

env::VehicleState at(const Eigen::Vector3d& p, double yaw = 0.0) {
  env::VehicleState s;
  s.position = p;
  s.yaw = yaw;
  return s;
}

bool sameTrajectory(const env::Trajectory& a, const env::Trajectory& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    if (a.segments()[i].duration != b.segments()[i].duration ||
        a.segments()[i].coefficients != b.segments()[i].coefficients)
      return false;
  }
  return true;
}

// The field setup() names when it refuses the parameters ("" when it accepts them).
std::string setupErrorField(const MbpParams& params, const PlannerContext& context) {
  MbpPlanner planner{params};
  try {
    planner.setup(context);
  } catch (const env::InputError& e) {
    return e.field();
  }
  return "";
}

TEST(MbpPlanner, FliesTheFirstTenMetresOfTheBestBranchWithinTheLimitsAndBrakesSafely) {
  const testing::MbpHall hall(-1.0, 14.0);  // unknown beyond x = 14
  MbpPlanner planner{MbpParams{}};
  planner.setup(hall.context);
  const env::VehicleState state = at({4.25, 4.25, 2.25});
  const PlanResult r = planner.plan({state, hall.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  const auto& cycle = planner.lastCycle();
  ASSERT_GE(cycle.best_leaf, 1);
  ASSERT_GE(cycle.executed.size(), 2u);
  // Starts where the vehicle is, at rest; within the speed and acceleration limits.
  EXPECT_EQ(r.trajectory.sample(0.0).position, state.position);
  EXPECT_EQ(r.trajectory.sample(0.0).velocity, Eigen::Vector3d::Zero());
  const env::TrajectoryPeaks peaks = env::samplePeaks(r.trajectory, 0.01);
  EXPECT_LE(peaks.speed, 2.5 + 1e-9);
  // The scenario's acceleration limit (docs/fair_baselines.md), the vertical range
  // on top.
  EXPECT_LE(peaks.acceleration, std::hypot(hall.context.max_acceleration, 0.3) + 1e-9);
  // At most max_traverse_length (the state that crosses it included).
  double length = 0.0;
  for (std::size_t i = 1; i < cycle.executed.size(); ++i)
    length += (cycle.executed[i].position - cycle.executed[i - 1].position).norm();
  EXPECT_LE(length, 10.0 + 2.5 * 0.25 + 1e-9);
  // The chosen branch's braking stays in known free space, from the end of what is flown and
  // from the leaf; and every flown state is free.
  LocalCells cells;
  cells.reset(hall.map, hall.context.map_bounds, 0.5);
  VehicleCheck check(hall.context.flight_volume, hall.context.map_bounds, 0.7, 0.25, 0.5);
  EXPECT_TRUE(
      brakingSafe(cells, check, cycle.executed.back(), hall.context.max_acceleration, 0.05));
  EXPECT_TRUE(brakingSafe(cells, check,
                          cycle.nodes[static_cast<std::size_t>(cycle.best_leaf)].state,
                          hall.context.max_acceleration, 0.05));
  for (std::size_t i = 1; i < cycle.executed.size(); ++i)
    EXPECT_EQ(check.check(cells, cycle.executed[i].position), Footprint::free);
  // The best branch's score is the largest among candidates that passed.
  EXPECT_GT(cycle.best_unknown, 0u);
  EXPECT_GT(r.replan_after, 0.0);
  EXPECT_LT(r.replan_after, r.trajectory.duration());
}

TEST(MbpPlanner, TheNextCyclePlansFromTheEndOfTheFlownSegmentAndKeepsTheReferenceContinuous) {
  const testing::MbpHall hall(-1.0, 14.0);
  MbpPlanner planner{MbpParams{}};
  planner.setup(hall.context);
  const PlanResult first = planner.plan({at({4.25, 4.25, 2.25}), hall.map, 0.0, nullptr});
  ASSERT_EQ(first.status, PlanStatus::ok);
  const PrimitiveState end = planner.lastCycle().executed.back();
  const env::ReferenceSample now = first.trajectory.sample(first.replan_after);
  const PlanResult second = planner.plan({at(now.position), hall.map, first.replan_after, &now});
  ASSERT_TRUE(second.status == PlanStatus::ok || second.status == PlanStatus::recovery)
      << second.message;
  EXPECT_FALSE(planner.lastCycle().from_rest);
  EXPECT_EQ(planner.lastCycle().root.position, end.position);
  EXPECT_EQ(planner.lastCycle().root.velocity, end.velocity);
  EXPECT_NEAR((second.trajectory.sample(0.0).position - now.position).norm(), 0.0, 1e-9);
  EXPECT_NEAR((second.trajectory.sample(0.0).velocity - now.velocity).norm(), 0.0, 1e-9);
}

TEST(MbpPlanner, WithNoBranchWhileMovingItBrakesAtTheEndOfTheSegmentThenHoldsAndGivesUp) {
  const testing::MbpHall hall(-1.0, 14.0);
  MbpParams p;
  p.max_failed_cycles = 2;
  MbpPlanner planner{p};
  planner.setup(hall.context);
  const PlanResult first = planner.plan({at({4.25, 4.25, 2.25}), hall.map, 0.0, nullptr});
  ASSERT_EQ(first.status, PlanStatus::ok);
  const PrimitiveState end = planner.lastCycle().executed.back();
  // The map around the next root becomes occupied: no primitive leaves it.
  env::OccupancyMap empty(common::testing::handMapParams());
  common::testing::markOccupiedBox(empty, end.position - Eigen::Vector3d::Constant(2.0),
                                   end.position + Eigen::Vector3d::Constant(2.0));
  const env::ReferenceSample now = first.trajectory.sample(first.replan_after);
  const PlanResult braking = planner.plan({at(now.position), empty, 1.0, &now});
  EXPECT_EQ(braking.status, PlanStatus::recovery);
  EXPECT_TRUE(planner.lastCycle().braked);
  const env::ReferenceSample stop = braking.trajectory.sample(braking.trajectory.duration());
  EXPECT_NEAR(stop.velocity.norm(), 0.0, 1e-9);
  EXPECT_NEAR((stop.position - brakingPosition(end, hall.context.max_acceleration, 1e9)).norm(),
              0.0, 1e-9);
  EXPECT_DOUBLE_EQ(braking.replan_after, braking.trajectory.duration());
  // From rest: hold, then no_feasible_move after max_failed_cycles.
  const PlanResult hold = planner.plan({at(stop.position), empty, 2.0, &stop});
  EXPECT_EQ(hold.status, PlanStatus::recovery);
  EXPECT_TRUE(planner.lastCycle().held);
  // The global planner's frontiers (the first cycle's leaves) still see unknown cells. The
  // graph reaches them along the flown path (segment, then the straight brake), but no smooth
  // path leaves the box: the three best are tried and dropped, then that is infeasible too,
  // and the message says both.
  const PlanResult tried = planner.plan({at(stop.position), empty, 3.0, &stop});
  EXPECT_EQ(tried.status, PlanStatus::recovery) << tried.message;
  EXPECT_NE(tried.message.find("the 3 best frontiers had no smooth path"), std::string::npos)
      << tried.message;
  const PlanResult last = planner.plan({at(stop.position), empty, 3.5, &stop});
  EXPECT_EQ(last.status, PlanStatus::no_feasible_move);
  // Before 2026-12-21 the start was linked by free straight segments only: "0 ... had no
  // smooth path, 3 no graph link to the start".
  EXPECT_NE(last.message.find("3 with unknown cells had no smooth path, 0 no graph link"),
            std::string::npos)
      << last.message;
  EXPECT_NE(last.message.find("no motion primitive leaves the start"), std::string::npos)
      << last.message;
  EXPECT_NE(last.message.find("; global planner: no frontier reachable; "), std::string::npos)
      << last.message;
}

// Two planning cycles at rest in the hall with max_failed_cycles 2: the first holds, the second
// is the episode's last.
struct TwoCyclesAtRest {
  PlanResult hold;
  MbpPlanner::CycleRecord first;
  PlanResult last;
};
TwoCyclesAtRest twoCyclesAtRest(MbpParams params, const testing::MbpHall& hall) {
  params.max_failed_cycles = 2;
  MbpPlanner planner{params};
  planner.setup(hall.context);
  const env::VehicleState s = at({4.25, 4.25, 2.25});
  TwoCyclesAtRest run;
  run.hold = planner.plan({s, hall.map, 0.0, nullptr});
  run.first = planner.lastCycle();
  run.last = planner.plan({s, hall.map, 1.0, nullptr});
  return run;
}

// "Nothing informative left" and "every candidate infeasible" are different endings: a tree
// whose branches see unknown cells but all fail a braking test is infeasible...
TEST(MbpPlanner, PositiveBranchesThatAllFailBrakingEndNoFeasibleMove) {
  const testing::MbpHall hall(-1.0, 14.0);
  MbpParams p;
  p.braking_deceleration = 0.1;  // 31 m to stop from 2.5 m/s: no stop fits the hall
  const TwoCyclesAtRest run = twoCyclesAtRest(p, hall);
  ASSERT_EQ(run.hold.status, PlanStatus::recovery) << run.hold.message;
  EXPECT_GT(run.first.positive_branches, 0u);
  EXPECT_GT(run.first.braking_rejected, 0u);
  EXPECT_EQ(run.last.status, PlanStatus::no_feasible_move);
  EXPECT_NE(run.last.message.find("fails a braking test"), std::string::npos) << run.last.message;
}

// ...while a fully known world is complete: branches that see nothing (free space scored 0)...
TEST(MbpPlanner, BranchesThatSeeNothingEndNoInformativeMove) {
  testing::MbpHall hall;  // the whole hall known free, and the map bounds are the hall
  hall.context = testing::mbpContext({0, 0, 0}, {20, 8, 4});
  MbpParams p;
  p.gain_free = 0.0;
  const TwoCyclesAtRest run = twoCyclesAtRest(p, hall);
  ASSERT_EQ(run.hold.status, PlanStatus::recovery) << run.hold.message;
  EXPECT_GT(run.first.nodes.size(), 1u);
  EXPECT_EQ(run.first.positive_branches, 0u);
  EXPECT_EQ(run.last.status, PlanStatus::no_informative_move);
  EXPECT_EQ(run.last.message, "no branch with a positive gain");
}

// ...and, at the defaults, flies a few zero-unknown cycles, then finds no frontier left.
TEST(MbpPlanner, AFullyKnownWorldEndsInTheGlobalPlannerWithNoInformativeMove) {
  testing::MbpHall hall;
  hall.context = testing::mbpContext({0, 0, 0}, {20, 8, 4});
  MbpPlanner planner{MbpParams{}};
  planner.setup(hall.context);
  env::VehicleState s = at({4.25, 4.25, 2.25});
  const env::ReferenceSample* reference = nullptr;
  env::ReferenceSample now;
  double t = 0.0;
  PlanResult r;
  for (int cycle = 0; cycle < 20; ++cycle) {
    r = planner.plan({s, hall.map, t, reference});
    if (r.status != PlanStatus::ok && r.status != PlanStatus::recovery) break;
    now = r.trajectory.sample(r.replan_after);
    s = at(now.position, now.yaw);
    reference = &now;
    t += r.replan_after;
  }
  EXPECT_EQ(r.status, PlanStatus::no_informative_move) << r.message;
  EXPECT_EQ(r.message, "global planner: no frontier with unknown cells left");
}

TEST(MbpPlanner, ARootWithinTheClearanceOfAWallPlansWithTheBareSphere) {
  const testing::MbpHall hall(6.0);  // wall cells x in [6, 6.5]
  MbpPlanner planner{MbpParams{}};
  planner.setup(hall.context);
  // 0.5 m from the wall: inside the 0.7 m sphere, outside the bare 0.35 m one.
  const PlanResult r = planner.plan({at({5.5, 4.25, 2.25}), hall.map, 0.0, nullptr});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  EXPECT_TRUE(planner.lastCycle().bare_clearance);
  // Away from the wall the full sphere is used.
  MbpPlanner fresh{MbpParams{}};
  fresh.setup(hall.context);
  ASSERT_EQ(fresh.plan({at({2.25, 4.25, 2.25}), hall.map, 0.0, nullptr}).status, PlanStatus::ok);
  EXPECT_FALSE(fresh.lastCycle().bare_clearance);
}

// Each braking test checks (top speed / deceleration) / braking_step states: setup() knows the
// scenario's top speed, so it refuses what would check over 1000 states per test.
TEST(MbpPlanner, SetupRefusesBrakingTestsOfOverAThousandStates) {
  const testing::MbpHall hall;
  MbpParams slow;
  slow.braking_deceleration = 0.1;
  slow.braking_step = 0.001;  // each within its own bound
  EXPECT_EQ(setupErrorField(slow, hall.context), "braking_step");
  MbpPlanner defaults{MbpParams{}};
  EXPECT_NO_THROW(defaults.setup(hall.context));
}

// Every vertex casts every gain ray to the gain range: 0.1 deg steps over the camera are 270,000
// rays per vertex, hours per cycle. setup() bounds vertices x rays x cells per ray at 2.5e7,
// above the LiDAR defaults' 2.1e7.
TEST(MbpPlanner, SetupRefusesGainRaysOfOver25MillionCellsPerCycle) {
  const testing::MbpHall hall;
  MbpParams fine;
  fine.gain_azimuth_step_deg = 0.1;
  fine.gain_elevation_step_deg = 0.1;
  EXPECT_EQ(setupErrorField(fine, hall.context), "gain_azimuth_step_deg");
  EXPECT_EQ(maxTreeVertices(MbpParams{}), 15.0 * 16.0 * 3.0);  // the published tree: 720
}

// Unknown cells nearer the centre than the vehicle radius may be a wall not yet seen: with 0.25
// (< 0.35) mbp flew into one in the narrow corridor. 0 means the vehicle radius.
TEST(MbpPlanner, SetupRefusesAnUnknownRadiusBelowTheVehicleRadius) {
  const testing::MbpHall hall;  // vehicle radius 0.35
  MbpParams small;
  small.unknown_radius = 0.25;
  EXPECT_EQ(setupErrorField(small, hall.context), "unknown_radius");
  for (const double fine : {0.0, 0.35, 0.7}) {
    MbpParams p;
    p.unknown_radius = fine;
    MbpPlanner ok{p};
    EXPECT_NO_THROW(ok.setup(hall.context)) << fine;
  }
}

TEST(MbpPlanner, SameSeedSameCycles) {
  const testing::MbpHall hall(-1.0, 14.0);
  auto run = [&](std::uint64_t seed) {
    PlannerContext c = hall.context;
    c.seed = seed;
    MbpPlanner planner{MbpParams{}};
    planner.setup(c);
    std::vector<env::Trajectory> out;
    env::VehicleState s = at({4.25, 4.25, 2.25});
    const env::ReferenceSample* ref = nullptr;
    env::ReferenceSample sample;
    for (int i = 0; i < 3; ++i) {
      const PlanResult r = planner.plan({s, hall.map, 0.0, ref});
      out.push_back(r.trajectory);
      sample = r.trajectory.sample(r.replan_after);
      s = at(sample.position);
      ref = &sample;
    }
    return out;
  };
  const auto a = run(4);
  const auto b = run(4);
  const auto c = run(5);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(sameTrajectory(a[i], b[i])) << i;
  EXPECT_FALSE(sameTrajectory(a[0], c[0]));
}

// Whole episodes with the LiDAR: two runs with the same seed give identical records.
TEST(MbpPlanner, LidarEpisodeRecordsAreIdenticalForTheSameSeed) {
  const bench::testing::TempScenario file(
      "time_limit: 6\nvehicle: {max_speed: 2.5}\nsensor: lidar\n"
      "lidar: {azimuth_step_deg: 2.0, max_range: 10}\nmap: {max_range: 10}\n");
  const bench::SimulatedWorld world = bench::loadSimulatedWorld(env::loadScenario(file.path()));
  auto episode = [&](std::uint64_t seed) {
    MbpPlanner planner{MbpParams{}};
    bench::EpisodeOptions options;
    options.seed = seed;
    const bench::EpisodeOutput out = bench::runEpisode(world, planner, options);
    return metrics::episodeJson(out.record, metrics::currentBuildInfo());
  };
  const std::string alone = episode(3);
  EXPECT_NE(alone.find("tree_nodes"), std::string::npos);
  EXPECT_EQ(episode(3), alone);
}

}  // namespace
}  // namespace peacock::planners
