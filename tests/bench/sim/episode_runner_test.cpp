#include "bench/sim/episode_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <numbers>

#include "env/core/input_error.hpp"
#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/waypoint_path.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "planners/peacock/peacock_planner.hpp"
#include "planners/rrt/rrt_planner.hpp"
#include "planners/scripted_planner.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::constantVelocity;
using testing::TempScenario;

// A planner whose every cycle is a given function of the request.
class FunctionPlanner final : public planners::Planner {
 public:
  explicit FunctionPlanner(std::function<planners::PlanResult(const planners::PlanRequest&)> f)
      : f_(std::move(f)) {}
  std::string name() const override { return "function"; }
  void setup(const planners::PlannerContext& context) override { context_ = context; }
  planners::PlanResult plan(const planners::PlanRequest& request) override { return f_(request); }
  planners::PlannerLimits effectiveLimits() const override {
    return {context_.max_speed, context_.max_acceleration};
  }
  planners::PlannerContext context_;

 private:
  std::function<planners::PlanResult(const planners::PlanRequest&)> f_;
};

EpisodeOutput runScripted(const SimulatedWorld& world, const env::Trajectory& path,
                          env::VehicleMode mode) {
  planners::ScriptedPlanner planner(path);
  EpisodeOptions options;
  options.mode = mode;
  return runEpisode(world, planner, options);
}

EpisodeOutput runScripted(const std::string& scenario_extra, const env::Trajectory& path,
                          env::VehicleMode mode = env::VehicleMode::kinematic) {
  const TempScenario file(scenario_extra);
  return runScripted(loadSimulatedWorld(env::loadScenario(file.path())), path, mode);
}

TEST(EpisodeRunner, KinematicCrashHappensWithinOneStepOfAnalyticContact) {
  // Hover at (0, 0, 2), then 2 m/s along +x into the wall face at x = 9.6: the 0.35 m sphere
  // touches it when its centre reaches x = 9.25, at t = 4.625 s.
  const EpisodeOutput out =
      runScripted("", constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0), env::VehicleMode::kinematic);
  EXPECT_EQ(out.record.status, "crashed");
  EXPECT_NE(out.record.status_detail.find("wall"), std::string::npos) << out.record.status_detail;
  EXPECT_NEAR(out.record.end_time_s, 4.625, 0.002 + 1e-9);
  EXPECT_GE(out.record.end_time_s, 4.625);
  EXPECT_EQ(out.record.collisions, 1u);
}

// Issue 14: a kinematic vehicle followed a reference that began 67.5 m away in one step,
// through a wall, with no collision.
TEST(EpisodeRunner, ATrajectoryStartingAwayFromTheVehicleIsAPlannerFailure) {
  const EpisodeOutput out =
      runScripted("", constantVelocity({20, 0, 2}, {1, 0, 0}, 10.0), env::VehicleMode::kinematic);
  EXPECT_EQ(out.record.status, "planner_failed");
  EXPECT_NE(out.record.status_detail.find("starts 20"), std::string::npos)
      << out.record.status_detail;
  EXPECT_LT(out.record.end_position.x(), 1.0);
}

TEST(EpisodeRunner, AStepLongerThanTheRadiusIsCheckedAlongItsSegment) {
  // 1500 m/s: 3 m per 2 ms step, so the step ends at x = 9 and then x = 12, both clear of the
  // wall's collision band x in [9.25, 10.75]; the swept check finds the wall in between.
  const EpisodeOutput out =
      runScripted("", constantVelocity({0, 0, 2}, {1500, 0, 0}, 1.0), env::VehicleMode::kinematic);
  EXPECT_EQ(out.record.status, "crashed");
  EXPECT_NE(out.record.status_detail.find("wall"), std::string::npos) << out.record.status_detail;
}

TEST(EpisodeRunner, TheStepThatEndsInACrashCountsInTheDuration) {
  const EpisodeOutput out =
      runScripted("", constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0), env::VehicleMode::kinematic);
  ASSERT_EQ(out.record.status, "crashed");
  EXPECT_EQ(out.record.table3.duration_s, out.record.end_time_s);
}

TEST(EpisodeRunner, VolumeAtTheReferenceTimeIsNullWhenTheEpisodeEndedEarlier) {
  // A crash at 4.6 s, before the paper's 140.24 s: there is no volume "at 140.24 s".
  const EpisodeOutput crash =
      runScripted("", constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0), env::VehicleMode::kinematic);
  EXPECT_FALSE(crash.record.reference_time_reached);
  const std::string json = metrics::episodeJson(crash.record, metrics::currentBuildInfo());
  EXPECT_NE(json.find("\"mapped_volume_at_reference_time_m3\": null"), std::string::npos) << json;
  // With the reference time at 1 s the same flight passes it.
  const EpisodeOutput passed =
      runScripted("reference_time: 1\n", constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0),
                  env::VehicleMode::kinematic);
  EXPECT_TRUE(passed.record.reference_time_reached);
  EXPECT_GT(passed.record.mapped_volume_at_reference_time_m3, 0.0);
  EXPECT_LE(passed.record.mapped_volume_at_reference_time_m3,
            passed.record.table3.mapped_volume_m3);
}

// The tree field (env/scenarios/tree_field.yaml): 1.6 m gaps between trunks all round the start.
EpisodeOutput treeField(const planners::PeacockParams& params) {
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(
      std::filesystem::path(PEACOCK_SOURCE_DIR) / "env/scenarios/tree_field.yaml"));
  planners::PeacockPlanner planner(params);
  return runEpisode(world, planner, {});
}

double counterTotal(const metrics::EpisodeRecord& r, const std::string& name) {
  for (const metrics::CounterSummary& c : r.planner_counters)
    if (c.name == name) return c.total;
  return -1.0;
}

TEST(EpisodeRunner, TreeFieldEndsNoFeasibleMoveNotExplorationComplete) {
  // At the paper's search depth 15 a 1 m cell between trunks 1.6 m apart always holds a trunk
  // voxel, so every first step is blocked; after a full turn the episode ends
  // no_feasible_move, with 0 m flown.
  const EpisodeOutput stuck = treeField(planners::PeacockParams{});
  EXPECT_EQ(stuck.record.status, "no_feasible_move") << stuck.record.status_detail;
  EXPECT_NE(stuck.record.status_detail.find("first_step_occupied"), std::string::npos);
  EXPECT_EQ(stuck.record.table3.flight_length_m, 0.0);
  EXPECT_GT(counterTotal(stuck.record, "killed_first_step_occupied"), 0.0);
}

TEST(EpisodeRunner, TreeFieldAtVoxelDepthWholeCandidateIsStuckWhereBranchOnlyFlies) {
  // Scoring 0.5 m voxels, the lanes are open, but every candidate has a branch through a
  // trunk (or an unseen first step): the literal whole-candidate rule kills all of them.
  planners::PeacockParams voxels;
  voxels.search_depth = 16;
  const EpisodeOutput stuck = treeField(voxels);
  EXPECT_EQ(stuck.record.status, "no_feasible_move") << stuck.record.status_detail;
  EXPECT_EQ(stuck.record.table3.flight_length_m, 0.0);
  EXPECT_GT(counterTotal(stuck.record, "killed_second_step"), 0.0);
  // Dropping only the blocked branch leaves the straight lane: the vehicle crosses the field.
  voxels.second_step_occupied = planners::SecondStepOccupied::branch_only;
  const EpisodeOutput flew = treeField(voxels);
  EXPECT_EQ(flew.record.status, "goal_reached") << flew.record.status_detail;
  EXPECT_GT(flew.record.table3.flight_length_m, 30.0);
  EXPECT_EQ(counterTotal(flew.record, "killed_second_step"), 0.0);
}

// docs/scenarios.md "A narrow corridor": in the 3 m corridor the straight candidate's second-step
// branches reach the walls, so the literal rule leaves Peacock at the start; branch_only flies down
// the first leg.
TEST(EpisodeRunner, NarrowCorridorPeacockDefaultsAreStuckWhereBranchOnlyFlies) {
  env::Scenario scenario = env::loadScenario(std::filesystem::path(PEACOCK_SOURCE_DIR) /
                                             "env/scenarios/narrow_corridor.yaml");
  scenario.time_limit = 20.0;  // the first leg is flown well before
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  planners::PeacockPlanner literal{planners::PeacockParams{}};
  const EpisodeOutput stuck = runEpisode(world, literal, {});
  EXPECT_EQ(stuck.record.status, "no_feasible_move") << stuck.record.status_detail;
  EXPECT_EQ(stuck.record.table3.flight_length_m, 0.0);
  EXPECT_GT(counterTotal(stuck.record, "killed_second_step"), 0.0);
  planners::PeacockParams branch_only;
  branch_only.second_step_occupied = planners::SecondStepOccupied::branch_only;
  planners::PeacockPlanner flying{branch_only};
  const EpisodeOutput flew = runEpisode(world, flying, {});
  EXPECT_GT(flew.record.table3.flight_length_m, 10.0) << flew.record.status_detail;
  EXPECT_NE(flew.record.status, "crashed") << flew.record.status_detail;
}

// docs/scenarios.md "An open field": from a start at 45 deg the tree grew no edge (the start's free
// cells and the diagonal view cone leave unknown cells between them) and, holding at rest, rrt
// ended no_feasible_move after 2 s with 0 m flown. It turns in place now, and flies.
TEST(EpisodeRunner, OpenFieldRrtFromA45DegreeStartTurnsThenFlies) {
  env::Scenario scenario = env::loadScenario(std::filesystem::path(PEACOCK_SOURCE_DIR) /
                                             "env/scenarios/open_field.yaml");
  scenario.time_limit = 15.0;
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  planners::RrtPlanner planner(planners::RrtParams{}, planners::TreeKind::rrt);
  const EpisodeOutput out = runEpisode(world, planner, {});
  EXPECT_EQ(out.record.status, "time_limit") << out.record.status_detail;
  EXPECT_GT(counterTotal(out.record, "turned"), 0.0);
  EXPECT_GT(out.record.table3.flight_length_m, 5.0);
  // Holding instead, as before: the episode ends where it started.
  planners::RrtParams hold;
  hold.recovery_yaw_step_deg = 0.0;
  planners::RrtPlanner holding(hold, planners::TreeKind::rrt);
  const EpisodeOutput held = runEpisode(world, holding, {});
  EXPECT_EQ(held.record.status, "no_feasible_move") << held.record.status_detail;
  EXPECT_EQ(held.record.table3.flight_length_m, 0.0);
}

// Maze seed 5 (bench/suites/paper.yaml's jitter): the best branch's first edge passes the tree's
// spaced checks but not the trajectory's finer ones. Re-inserting that branch made it the next
// tree's best again, from rest, until no_feasible_move at 2 s with 0 m flown.
TEST(EpisodeRunner, PaperMazeRrtSeed5DoesNotReinsertABranchWhoseFirstEdgeFailed) {
  env::Scenario scenario = env::loadScenario(std::filesystem::path(PEACOCK_SOURCE_DIR) /
                                             "env/scenarios/paper_maze.yaml");
  scenario.time_limit = 8.0;
  scenario.start_jitter_position = 1.0;
  scenario.start_jitter_yaw = 10.0 * std::numbers::pi / 180.0;
  const SimulatedWorld world = loadSimulatedWorld(scenario);
  planners::RrtPlanner planner(planners::RrtParams{}, planners::TreeKind::rrt);
  EpisodeOptions options;
  options.seed = 5;
  const EpisodeOutput out = runEpisode(world, planner, options);
  EXPECT_EQ(out.record.status, "time_limit") << out.record.status_detail;
  EXPECT_GT(out.record.table3.flight_length_m, 1.0);
}

// Each cycle flies 1 m/s from the request's reference, alternating +x and +y, replanning after
// 1 s, for 3 cycles; then exploration_complete.
planners::PlanResult alternatingCycle(const planners::PlanRequest& request, int& cycle) {
  planners::PlanResult result;
  if (cycle == 3) {
    result.status = planners::PlanStatus::no_informative_move;
    return result;
  }
  const Eigen::Vector3d from =
      request.reference ? request.reference->position : request.state.position;
  result.status = planners::PlanStatus::ok;
  result.trajectory = constantVelocity(
      from, cycle % 2 == 0 ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(0, 1, 0), 10.0);
  result.replan_after = 1.0;
  ++cycle;
  return result;
}

TEST(EpisodeRunner, FixedPlanningLatencyDelaysEachNewReferenceByExactlyTheSetTime) {
  const auto run = [](const std::string& latency) {
    const TempScenario file(latency);
    const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
    int cycle = 0;
    FunctionPlanner planner(
        [&cycle](const planners::PlanRequest& r) { return alternatingCycle(r, cycle); });
    return runEpisode(world, planner, {});
  };
  const EpisodeOutput none = run("");
  const EpisodeOutput fixed = run("planning_latency: {mode: fixed, fixed_s: 0.25}\n");
  EXPECT_EQ(none.record.planning_latency_mode, "none");
  EXPECT_EQ(none.record.planning_latency_charged_s, 0.0);
  EXPECT_EQ(fixed.record.planning_latency_mode, "fixed");
  // Three moves; the fourth cycle ends the episode, so nothing is flown on it.
  EXPECT_NEAR(fixed.record.planning_latency_charged_s, 3 * 0.25, 1e-9);
  // The second plan (+y) is requested at t = 1 s. Without latency it flies +y from then on;
  // with 0.25 s the vehicle keeps flying +x until 1.25 s, then the +y plan takes over at its
  // own t = 0.25 s (0.25 m along y), a jump of 0.25 sqrt(2) m.
  ASSERT_FALSE(none.trace.empty());
  const Eigen::Vector3d p0 = none.trace.front().position;
  int during = 0;
  int after = 0;
  for (const EpisodeOutput* out : {&none, &fixed}) {
    for (const TraceSample& s : out->trace) {
      const double t = s.time_s;
      if (t < 1.01 || t > 1.95) continue;
      Eigen::Vector3d expected = p0 + Eigen::Vector3d(1.0, t - 1.0, 0.0);
      if (out == &fixed && t < 1.25) {
        expected = p0 + Eigen::Vector3d(t, 0.0, 0.0);
        ++during;
      } else if (out == &fixed && t > 1.26) {
        ++after;
      }
      EXPECT_LT((s.position - expected).norm(), 1e-9)
          << (out == &fixed ? "fixed" : "none") << " at " << t;
    }
  }
  EXPECT_GE(during, 2);
  EXPECT_GE(after, 5);
  EXPECT_NEAR(fixed.record.planning_latency_max_switch_m, 0.25 * std::sqrt(2.0), 1e-9);
  // The episode is as long: the latency is flown, not added.
  EXPECT_NEAR(fixed.record.table3.duration_s, none.record.table3.duration_s, 1e-9);
}

TEST(EpisodeRunner, FixedLatencyWithoutATimeForThePlannerIsAnInputError) {
  const TempScenario file("planning_latency: {mode: fixed, fixed_s: {rrt: 0.1}}\n");
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  int cycle = 0;
  FunctionPlanner planner(
      [&cycle](const planners::PlanRequest& r) { return alternatingCycle(r, cycle); });
  try {
    runEpisode(world, planner, {});
    ADD_FAILURE() << "ran";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planning_latency.fixed_s");
    EXPECT_NE(std::string(e.what()).find("'function'"), std::string::npos) << e.what();
  }
}

TEST(EpisodeRunner, GoalRegionEndsTheEpisode) {
  const EpisodeOutput out = runScripted("", env::waypointTrajectory({{0, 0, 2}, {0, 9, 2}}, 2.0));
  EXPECT_EQ(out.record.status, "goal_reached");
  EXPECT_GE(out.record.end_position.y(), 8.0);
  EXPECT_GT(out.record.table3.flight_length_m, 7.9);
  EXPECT_GT(out.record.table3.mapped_volume_m3, 0.0);
  EXPECT_EQ(out.record.tracking_error_max_m, 0.0);  // kinematic: exactly on the reference
}

TEST(EpisodeRunner, TimeLimitEndsTheEpisode) {
  const EpisodeOutput out =
      runScripted("time_limit: 1.5\n", constantVelocity({0, 0, 2}, {0, -1, 0}, 5.0));
  EXPECT_EQ(out.record.status, "time_limit");
  EXPECT_NEAR(out.record.table3.duration_s, 1.5, 0.002);
}

TEST(EpisodeRunner, FinishedScriptIsExplorationCompleteAndTakeoffIsNotCounted) {
  const EpisodeOutput out = runScripted("", constantVelocity({0, 0, 2}, {0, -1, 0}, 2.0));
  EXPECT_EQ(out.record.status, "exploration_complete");
  EXPECT_EQ(out.record.status_detail, "scripted path finished");
  EXPECT_GT(out.record.takeoff_duration_s, 1.0);
  EXPECT_NEAR(out.record.table3.duration_s, 2.0, 1e-9);
  EXPECT_NEAR(out.record.table3.flight_length_m, 2.0, 1e-6);
  EXPECT_NEAR(out.record.table3.average_velocity_mps, 1.0, 1e-6);
  EXPECT_EQ(out.record.cycles, 2u);
  // Frames at 10 Hz over 2 s, plus the one at t = 0.
  EXPECT_EQ(out.record.frames, 21u);
  EXPECT_EQ(out.volume_series.front().time_s, 0.0);
}

TEST(EpisodeRunner, NoFeasibleMoveIsItsOwnOutcomeNotExplorationComplete) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  FunctionPlanner planner([](const planners::PlanRequest&) {
    planners::PlanResult result;
    result.status = planners::PlanStatus::no_feasible_move;
    result.message = "81 candidates blocked";
    return result;
  });
  const EpisodeOutput out = runEpisode(world, planner, {});
  EXPECT_EQ(out.record.status, "no_feasible_move");
  EXPECT_EQ(out.record.status_detail, "81 candidates blocked");
}

TEST(EpisodeRunner, FailedPlannerEndsPlannerFailed) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  FunctionPlanner planner([](const planners::PlanRequest&) {
    planners::PlanResult result;
    result.status = planners::PlanStatus::failed;
    result.message = "no path";
    return result;
  });
  const EpisodeOutput out = runEpisode(world, planner, {});
  EXPECT_EQ(out.record.status, "planner_failed");
  EXPECT_EQ(out.record.status_detail, "no path");
  EXPECT_EQ(planner.context_.vehicle_radius, 0.35);
  EXPECT_EQ(planner.context_.map_bounds.max, Eigen::Vector3d(15, 10, 8));
}

TEST(EpisodeRunner, OverflowingReferenceEndsDivergedNotWithGarbage) {
  // z(t) = 2 + 1e308 t^7 overflows to infinity just after t = 1 s.
  env::PolynomialSegment segment;
  segment.duration = 2.0;
  segment.coefficients.col(0) = Eigen::Vector3d(0, 0, 2);
  segment.coefficients(2, 7) = 1e308;
  const EpisodeOutput out = runScripted("", env::Trajectory({segment}));
  EXPECT_EQ(out.record.status, "diverged");
  EXPECT_TRUE(std::isfinite(out.record.table3.flight_length_m));
  EXPECT_TRUE(out.record.end_position.allFinite());
}

TEST(EpisodeRunner, DynamicModeTracksAndReportsError) {
  const EpisodeOutput out =
      runScripted("", env::waypointTrajectory({{0, 0, 2}, {0, -6, 2}, {4, -6, 3}}, 2.0),
                  env::VehicleMode::dynamic);
  EXPECT_EQ(out.record.status, "exploration_complete");
  EXPECT_GT(out.record.tracking_error_max_m, 0.0);
  EXPECT_LT(out.record.tracking_error_rms_m, 0.15);
  EXPECT_LT(out.record.tracking_error_max_m, 0.4);
}

TEST(EpisodeRunner, SameInputsGiveBitIdenticalResultsInBothModes) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  for (const auto mode : {env::VehicleMode::kinematic, env::VehicleMode::dynamic}) {
    const env::Trajectory path = env::waypointTrajectory({{0, 0, 2}, {5, -5, 2}, {0, -8, 3}}, 2.5);
    const EpisodeOutput a = runScripted(world, path, mode);
    const EpisodeOutput b = runScripted(world, path, mode);
    EXPECT_EQ(metrics::episodeJson(a.record, metrics::currentBuildInfo()),
              metrics::episodeJson(b.record, metrics::currentBuildInfo()));
    EXPECT_EQ(a.record.map_hash, b.record.map_hash);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t i = 0; i < a.trace.size(); ++i) {
      ASSERT_EQ(a.trace[i].position, b.trace[i].position) << "sample " << i;
      ASSERT_EQ(a.trace[i].velocity, b.trace[i].velocity) << "sample " << i;
    }
  }
}

TEST(EpisodeRunner, SnapshotCapturesOneCycleAndChangesNothing) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  const env::Trajectory path = env::waypointTrajectory({{0, 0, 2}, {5, -5, 2}, {0, -8, 3}}, 2.5);
  planners::ScriptedPlanner plain_planner(path), snap_planner(path);
  EpisodeOptions options;
  options.mode = env::VehicleMode::dynamic;
  const EpisodeOutput plain = runEpisode(world, plain_planner, options);
  options.snapshot_time = 1.5;
  const EpisodeOutput snapped = runEpisode(world, snap_planner, options);
  EXPECT_FALSE(plain.snapshot.has_value());
  ASSERT_TRUE(snapped.snapshot.has_value());
  EXPECT_EQ(snapped.record.map_hash, plain.record.map_hash);
  EXPECT_EQ(snapped.record.end_time_s, plain.record.end_time_s);
  const PlanSnapshot& s = *snapped.snapshot;
  EXPECT_GE(s.time_s, 1.5);
  EXPECT_TRUE(s.has_reference);
  // The scripted planner's only later cycle comes when its path ends, so here the map then
  // is the final one.
  EXPECT_EQ(s.map_hash, snapped.record.map_hash);
  EXPECT_FALSE(s.map_serialized.empty());
}

TEST(EpisodeRunner, StartJitterMovesTheStartPerSeedWithinItsBounds) {
  // TempScenario appends keys: a second start block would be a duplicate, so build the
  // scenario and set the jitter directly.
  const TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  const env::Trajectory hold = constantVelocity({0, 0, 2}, {0, 0, 0}, 0.5);
  auto startOf = [&](const env::Scenario& s, std::uint64_t seed) {
    const SimulatedWorld world = loadSimulatedWorld(s);
    planners::ScriptedPlanner planner(hold);
    EpisodeOptions options;
    options.seed = seed;
    const EpisodeOutput out = runEpisode(world, planner, options);
    return std::pair{out.record.start_position, out.record.start_yaw};
  };
  // No jitter: every seed starts at the scenario's pose.
  EXPECT_EQ(startOf(scenario, 1).first, scenario.start_position);
  EXPECT_EQ(startOf(scenario, 2).second, scenario.start_yaw);

  scenario.start_jitter_position = 0.5;
  scenario.start_jitter_yaw = 0.2;
  const auto a = startOf(scenario, 1);
  const auto b = startOf(scenario, 2);
  EXPECT_NE(a.first, b.first);
  EXPECT_EQ(startOf(scenario, 1).first, a.first);  // same seed, same start
  for (const auto& [p, yaw] : {a, b}) {
    EXPECT_LE(std::abs(p.x() - scenario.start_position.x()), 0.5);
    EXPECT_LE(std::abs(p.y() - scenario.start_position.y()), 0.5);
    EXPECT_EQ(p.z(), scenario.start_position.z());
    EXPECT_LE(std::abs(yaw - scenario.start_yaw), 0.2);
  }

  // A jitter that can reach the wall at x = 9.6 from x = 9: some seed lands inside it.
  scenario.start_position.x() = 9.0;
  scenario.start_jitter_position = 1.5;
  int errors = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    try {
      startOf(scenario, seed);
    } catch (const env::InputError& e) {
      EXPECT_EQ(e.field(), "start.jitter_position");
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);

  // A hover point outside the flight volume is refused too.
  scenario = env::loadScenario(file.path());
  env::Aabb narrow;
  narrow.min = {-0.2, -10, 1};
  narrow.max = {20, 10, 8};
  scenario.flight_volume = {narrow};
  scenario.start_jitter_position = 1.0;
  const SimulatedWorld boxed = loadSimulatedWorld(scenario);
  int outside = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    try {
      episodeStart(boxed, seed);
    } catch (const env::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("flight volume"), std::string::npos) << e.what();
      ++outside;
    }
  }
  EXPECT_GT(outside, 0);
}

TEST(EpisodeRunner, DerivedSeedsAreDistinctPerStreamAndEpisode) {
  EXPECT_NE(derivedSeed(0, 1), derivedSeed(0, 2));
  EXPECT_NE(derivedSeed(0, 1), derivedSeed(1, 1));
  EXPECT_EQ(derivedSeed(7, 3), derivedSeed(7, 3));
}

}  // namespace
}  // namespace peacock::bench
