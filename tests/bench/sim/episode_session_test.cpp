#include "bench/sim/episode_session.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bench/sim/episode_runner.hpp"
#include "metrics/io/episode_json.hpp"
#include "planners/scripted_planner.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::constantVelocity;
using testing::TempScenario;

// 1 m/s along +y toward the goal region at y >= 8, from the hover point.
env::Trajectory towardTheGoal() { return constantVelocity({0, 0, 2}, {0, 1, 0}, 20.0); }

TEST(EpisodeSession, SteppedByHandEqualsRunEpisode) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EpisodeOptions options;
  options.seed = 3;
  planners::ScriptedPlanner by_runner(towardTheGoal());
  const EpisodeOutput ran = runEpisode(world, by_runner, options);

  planners::ScriptedPlanner by_hand(towardTheGoal());
  EpisodeSession session(world, options, by_hand.name());
  session.reset();
  ASSERT_TRUE(session.running());
  by_hand.setup(session.plannerContext());
  session.start(by_hand.effectiveLimits());
  while (session.running()) session.planWith(by_hand);
  const EpisodeOutput stepped = session.finish();

  EXPECT_EQ(stepped.record.status, "goal_reached");
  EXPECT_EQ(stepped.record.map_hash, ran.record.map_hash);
  EXPECT_EQ(stepped.record.cycles, ran.record.cycles);
  EXPECT_EQ(stepped.record.end_time_s, ran.record.end_time_s);
  EXPECT_EQ(stepped.record.table3.flight_length_m, ran.record.table3.flight_length_m);
  EXPECT_EQ(stepped.trace.size(), ran.trace.size());
}

TEST(EpisodeSession, FollowTrajectoryFliesToTheNextPlanningTimeAndRecordsSoFar) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EpisodeSession session(world, {}, "python");
  session.reset();
  session.start({5.0, 10.0});
  EXPECT_EQ(session.time(), 0.0);
  const Eigen::Vector3d hover = session.state().position;
  session.followTrajectory(constantVelocity(hover, {0, 1, 0}, 5.0), 0.5);
  EXPECT_NEAR(session.time(), 0.5, 1e-9);
  EXPECT_NEAR(session.state().position.y() - hover.y(), 0.5, 1e-6);
  EXPECT_EQ(session.cycles(), 1u);
  EXPECT_EQ(session.status(), "");
  const metrics::EpisodeRecord so_far = session.recordSoFar();
  EXPECT_NEAR(so_far.table3.flight_length_m, 0.5, 1e-6);
  EXPECT_EQ(so_far.planner, "python");
  EXPECT_GT(session.lastFrame().width, 0);
}

TEST(EpisodeSession, AResetWithAnotherSeedStartsAFreshEpisode) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EpisodeSession session(world, {}, "python");
  session.reset();
  session.start({5.0, 10.0});
  session.followTrajectory(constantVelocity(session.state().position, {0, 1, 0}, 5.0), 1.0);
  session.reset(7);
  EXPECT_EQ(session.options().seed, 7u);
  EXPECT_EQ(session.cycles(), 0u);
  EXPECT_EQ(session.time(), 0.0);
  EXPECT_TRUE(session.running());
}

TEST(EpisodeSession, AJumpingTrajectoryEndsPlannerFailedAndAnEndedEpisodeRefusesMore) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EpisodeSession session(world, {}, "python");
  session.reset();
  session.start({5.0, 10.0});
  session.followTrajectory(constantVelocity({0, -5, 2}, {0, 1, 0}, 5.0), 0.5);
  EXPECT_FALSE(session.running());
  EXPECT_EQ(session.status(), "planner_failed");
  EXPECT_THROW(session.request(), std::logic_error);
  EXPECT_EQ(session.finish().record.status, "planner_failed");
  EXPECT_THROW(session.time(), std::logic_error);  // finish() needs a reset() before reuse
}

}  // namespace
}  // namespace peacock::bench
