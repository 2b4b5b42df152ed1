#include "planners/peacock/peacock_planner.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "env/core/input_error.hpp"
#include "env/map/occupancy_map.hpp"
#include "tests/planners/plan_counter.hpp"

namespace peacock::planners {
namespace {

using testing::counter;

// The paper's literal reading; tests of an addition switch it on.
PeacockParams literalParams() { return literalAlgorithm1Params(); }

constexpr double kDeg = std::numbers::pi / 180.0;

PlannerContext context() {
  PlannerContext c;
  c.map_bounds.min = Eigen::Vector3d(-100, -100, -10);
  c.map_bounds.max = Eigen::Vector3d(100, 100, 10);
  return c;  // no flight volume: unbounded
}

// A flight volume of +-1 m around p: every candidate leaves it, so everything scores 0.
PlannerContext boxedIn(const Eigen::Vector3d& p) {
  PlannerContext c = context();
  env::Aabb box;
  box.min = p.array() - 1.0;
  box.max = p.array() + 1.0;
  c.flight_volume = {box};
  return c;
}

env::VehicleState stateAt(const Eigen::Vector3d& p, double yaw, double speed) {
  env::VehicleState s;
  s.position = p;
  s.yaw = yaw;
  s.velocity = speed * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  s.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return s;
}

class PeacockPlannerTest : public ::testing::Test {
 protected:
  env::OccupancyMap map{env::MapParams{}};
  Eigen::Vector3d position{3.0, -2.0, 2.0};
  double yaw = 30 * kDeg;
};

TEST_F(PeacockPlannerTest, PlanBeforeSetupFails) {
  PeacockPlanner planner{literalParams()};
  EXPECT_EQ(planner.name(), "peacock");
  EXPECT_THROW(planner.bunch(), std::logic_error);
  const env::VehicleState s = stateAt(position, yaw, 0.0);
  const PlanResult r = planner.plan({s, map, 0.0});
  EXPECT_EQ(r.status, PlanStatus::failed);
  EXPECT_FALSE(r.message.empty());
}

TEST_F(PeacockPlannerTest, FromRestReturnsTheBestFirstStepReAnchored) {
  PeacockPlanner planner{literalParams()};
  planner.setup(context());
  ASSERT_NO_THROW(planner.bunch());
  EXPECT_EQ(planner.bunch().sampleSpacing(), 0.5);  // map resolution
  const env::VehicleState s = stateAt(position, yaw, 0.0);
  const PlanResult r = planner.plan({s, map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::ok) << r.message;
  EXPECT_EQ(counter(r, "from_rest"), 1.0);
  EXPECT_EQ(r.replan_after, 2.0);  // from rest: rest_start_period_factor x T
  EXPECT_EQ(r.trajectory.duration(), 2.0);
  EXPECT_EQ(r.stats.candidates_evaluated, 81u);
  EXPECT_EQ(r.stats.map_lookups, planner.lastScore().lookups);
  EXPECT_GT(r.stats.map_lookups, 0u);

  const ScoreResult& score = planner.lastScore();
  const int best = planner.bunch().index(score.best_row, score.best_col);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const env::ReferenceSample start = r.trajectory.sample(0.0);
  const env::ReferenceSample end = r.trajectory.sample(r.trajectory.duration());
  EXPECT_NEAR((start.position - position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(start.velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR((end.position - (position + rz * planner.bunch().firstStepEnd(best).position)).norm(),
              0.0, 1e-9);
  const double heading = yaw + planner.bunch().yaw(score.best_row);
  EXPECT_NEAR(
      (end.velocity - 5.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0)).norm(), 0.0,
      1e-9);
  EXPECT_FALSE(start.explicit_yaw);
}

TEST_F(PeacockPlannerTest, AtCruiseSpeedUsesTheCruiseBunchTrackedToItsEnd) {
  PeacockParams p = literalParams();
  PeacockPlanner planner{p};
  planner.setup(context());
  const env::VehicleState s = stateAt(position, yaw, 4.8);  // tracking error: still cruise
  const PlanResult r = planner.plan({s, map, 3.0});
  ASSERT_EQ(r.status, PlanStatus::ok);
  EXPECT_EQ(counter(r, "from_rest"), 0.0);
  EXPECT_EQ(r.replan_after, 1.0);  // the whole step: the next one starts where it ends
  const env::ReferenceSample start = r.trajectory.sample(0.0);
  EXPECT_NEAR((start.velocity - 5.0 * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)).norm(), 0.0,
              1e-9);
  // Below v/2 along the heading: from rest.
  EXPECT_EQ(counter(planner.plan({stateAt(position, yaw, 2.4), map, 4.0}), "from_rest"), 1.0);
}

TEST_F(PeacockPlannerTest, RecoveryBrakesThenYawsInPlace) {
  PeacockPlanner planner{literalParams()};
  planner.setup(boxedIn(position));
  const env::VehicleState s = stateAt(position, yaw, 5.0);
  const PlanResult r = planner.plan({s, map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::recovery);
  EXPECT_EQ(planner.lastScore().max_score, 0.0);
  EXPECT_EQ(planner.consecutiveRecoveries(), 1);
  ASSERT_EQ(r.trajectory.segments().size(), 2u);
  // Boxed in, the brake is shortened so the vehicle stops before what lies ahead.
  const double brake = r.trajectory.segments()[0].duration;
  EXPECT_GE(brake, 0.1);
  EXPECT_LT(brake, 1.0);
  EXPECT_DOUBLE_EQ(r.replan_after, brake + 1.0);  // brake + 1 s yaw
  EXPECT_DOUBLE_EQ(r.trajectory.duration(), brake + 1.0);
  EXPECT_FALSE(r.message.empty());

  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const env::ReferenceSample s0 = r.trajectory.sample(0.0);
  EXPECT_NEAR((s0.position - position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s0.velocity - 5.0 * heading).norm(), 0.0, 1e-9);
  // Brake: straight along the heading, never reversing, to rest v Tb / 2 ahead.
  for (int k = 0; k <= 100; ++k) {
    const env::ReferenceSample b = r.trajectory.sample(0.01 * k * brake);
    EXPECT_GE(b.velocity.dot(heading), -1e-9);
    EXPECT_NEAR((b.velocity - b.velocity.dot(heading) * heading).norm(), 0.0, 1e-9);
    EXPECT_TRUE(b.explicit_yaw);
    EXPECT_NEAR(b.yaw, yaw, 1e-12);
  }
  const Eigen::Vector3d rest = position + 0.5 * brake * 5.0 * heading;
  const env::ReferenceSample s1 = r.trajectory.sample(brake);
  EXPECT_NEAR((s1.position - rest).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s1.velocity.norm(), 0.0, 1e-9);
  // Yaw in place: position held, yaw 30 -> 75 deg, rest to rest.
  for (int k = 0; k <= 100; ++k) {
    const env::ReferenceSample y = r.trajectory.sample(brake + 0.01 * k);
    EXPECT_NEAR((y.position - rest).norm(), 0.0, 1e-9);
    EXPECT_TRUE(y.explicit_yaw);
  }
  const env::ReferenceSample s2 = r.trajectory.sample(brake + 1.0);
  EXPECT_NEAR(s2.yaw, yaw + 45 * kDeg, 1e-9);
  EXPECT_NEAR(s2.yaw_rate, 0.0, 1e-9);
  EXPECT_NEAR(r.trajectory.sample(brake + 0.5).yaw, yaw + 22.5 * kDeg, 1e-9);  // symmetric
}

TEST_F(PeacockPlannerTest, RecoveriesUpToTheLimitThenNoFeasibleMoveThenResetOnAMove) {
  PeacockPlanner planner{literalParams()};
  planner.setup(boxedIn(position));
  double heading = yaw;
  for (int k = 1; k <= 8; ++k) {
    const PlanResult r = planner.plan({stateAt(position, heading, 0.0), map, 0.0});
    ASSERT_EQ(r.status, PlanStatus::recovery) << k;
    EXPECT_EQ(planner.consecutiveRecoveries(), k);
    ASSERT_EQ(r.trajectory.segments().size(), 1u);  // at rest: no brake segment
    EXPECT_EQ(r.replan_after, 1.0);
    EXPECT_NEAR((r.trajectory.sample(1.0).position - position).norm(), 0.0, 1e-12);
    heading = r.trajectory.sample(1.0).yaw;
  }
  EXPECT_NEAR(heading, yaw + 2 * std::numbers::pi, 1e-9);  // one full turn
  const PlanResult done = planner.plan({stateAt(position, heading, 0.0), map, 0.0});
  // Every candidate leaves the flight volume: nothing is feasible, which is not the same as
  // nothing informative.
  EXPECT_EQ(done.status, PlanStatus::no_feasible_move);
  EXPECT_NE(done.message.find("81 flight_volume"), std::string::npos) << done.message;
  ASSERT_FALSE(done.trajectory.empty());
  EXPECT_NEAR((done.trajectory.sample(done.trajectory.duration()).position - position).norm(), 0.0,
              1e-12);
  EXPECT_EQ(planner.consecutiveRecoveries(), 8);

  // A new episode (setup) without the box: a move, and the count starts again.
  planner.setup(context());
  EXPECT_EQ(planner.consecutiveRecoveries(), 0);
  const PlanResult moved = planner.plan({stateAt(position, heading, 0.0), map, 0.0});
  EXPECT_EQ(moved.status, PlanStatus::ok);
}

TEST_F(PeacockPlannerTest, AMoveResetsTheRecoveryCount) {
  // Flight volume only on the +x side of the vehicle: facing -x everything leaves it.
  PlannerContext c = context();
  env::Aabb half;
  half.min = Eigen::Vector3d(position.x() - 0.1, -100, -100);
  half.max = Eigen::Vector3d(100, 100, 100);
  c.flight_volume = {half};
  PeacockPlanner planner{literalParams()};
  planner.setup(c);
  EXPECT_EQ(planner.plan({stateAt(position, std::numbers::pi, 0.0), map, 0.0}).status,
            PlanStatus::recovery);
  EXPECT_EQ(planner.plan({stateAt(position, std::numbers::pi, 0.0), map, 0.0}).status,
            PlanStatus::recovery);
  EXPECT_EQ(planner.consecutiveRecoveries(), 2);
  EXPECT_EQ(planner.plan({stateAt(position, 0.0, 0.0), map, 0.0}).status, PlanStatus::ok);
  EXPECT_EQ(planner.consecutiveRecoveries(), 0);

  PeacockParams none;
  none.max_consecutive_recoveries = 0;  // report at once
  PeacockPlanner immediate{none};
  immediate.setup(boxedIn(position));
  EXPECT_EQ(immediate.plan({stateAt(position, yaw, 0.0), map, 0.0}).status,
            PlanStatus::no_feasible_move);
}

// Every cell at a 1 m stride in [lo, hi] known free (a 0.3 m insertion range clears one voxel,
// and each 1 m cell at search depth 15 then reads free).
void markFreeBox(env::OccupancyMap& map, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  for (double x = lo.x(); x <= hi.x(); x += 1.0)
    for (double y = lo.y(); y <= hi.y(); y += 1.0)
      for (double z = lo.z(); z <= hi.z(); z += 1.0) {
        env::ScanFrame f;
        f.origin = ((Eigen::Vector3d(x, y, z) / 0.5).array().floor() + 0.5) * 0.5;
        f.free_ray_ends = {f.origin + Eigen::Vector3d(100.0, 0.0, 0.0)};
        map.insert(f);
      }
}

TEST_F(PeacockPlannerTest, NoInformativeMoveWhenFeasibleCandidatesScoreZero) {
  // Known free all round and free points worth nothing: every candidate is feasible, none is
  // informative.
  env::MapParams short_range;
  short_range.max_range = 0.3;
  env::OccupancyMap known{short_range};
  markFreeBox(known, position - Eigen::Vector3d(12, 12, 5), position + Eigen::Vector3d(12, 12, 5));
  PeacockParams p = literalParams();
  p.score_free = 0.0;
  p.max_consecutive_recoveries = 0;
  PeacockPlanner planner{p};
  planner.setup(context());
  const PlanResult r = planner.plan({stateAt(position, yaw, 0.0), known, 0.0});
  EXPECT_EQ(r.status, PlanStatus::no_informative_move) << r.message;
  EXPECT_EQ(planner.lastScore().killed.total(), 0u);
}

TEST_F(PeacockPlannerTest, EveryCycleReportsTheCandidatesKilledByEachRule) {
  PeacockPlanner planner{literalParams()};
  planner.setup(boxedIn(position));
  const PlanResult r = planner.plan({stateAt(position, yaw, 0.0), map, 0.0});
  const auto value = [&](const std::string& name) { return counter(r, name); };
  EXPECT_EQ(value("killed_flight_volume"), 81.0);
  for (const char* other :
       {"killed_acceleration", "killed_speed", "killed_first_step_occupied",
        "killed_first_step_unknown", "killed_stopping_path", "killed_second_step"})
    EXPECT_EQ(value(other), 0.0) << other;
  EXPECT_NE(r.message.find("killed: 0 acceleration, 0 speed, 81 flight_volume"), std::string::npos)
      << r.message;
}

TEST_F(PeacockPlannerTest, RecoveryBrakeNeverAsksMoreThanMaxAcceleration) {
  // Defaults on an empty map at 5 m/s: every candidate is killed (unknown first steps), and the
  // cell just ahead is unknown, so the brake would be cut to a tenth of a second (about
  // 94 m/s^2); the acceleration limit keeps it at 1.875 v / a_max or longer.
  PeacockPlanner planner{PeacockParams{}};
  PlannerContext c = context();
  c.max_acceleration = 10.0;
  planner.setup(c);
  const PlanResult r = planner.plan({stateAt(position, yaw, 5.0), map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::recovery) << r.message;
  double peak = 0.0;
  for (int k = 0; k <= 2000; ++k)
    peak =
        std::max(peak, r.trajectory.sample(r.trajectory.duration() * k / 2000).acceleration.norm());
  EXPECT_LE(peak, 10.0 * (1.0 + 1e-6));
  EXPECT_GT(peak, 9.9);  // no longer than it must be
  EXPECT_NEAR(r.trajectory.duration(), 1.875 * 5.0 / 10.0, 0.01);
}

TEST_F(PeacockPlannerTest, SetupRejectsAContextThatContradictsTheParams) {
  PeacockPlanner planner{literalParams()};
  PlannerContext slow = context();
  slow.max_speed = 2.5;
  EXPECT_THROW(planner.setup(slow), env::InputError);
  PlannerContext no_resolution = context();
  no_resolution.map_resolution = 0.0;
  EXPECT_THROW(planner.setup(no_resolution), env::InputError);
  PlannerContext bad_radius = context();
  bad_radius.vehicle_radius = -1.0;
  EXPECT_THROW(planner.setup(bad_radius), env::InputError);
}

// planner_params_fuzz: 100 x 10 x 10 branches at 1 cm spacing over 2 s steps, each count
// within its own bound, took 850 MB and 30 s to precompute. The bunch's point count is bounded
// at setup, where the spacing (0 = the map resolution) and the speed are known.
TEST_F(PeacockPlannerTest, SetupRefusesABunchOfMoreThanTwoMillionPoints) {
  PeacockParams huge = literalParams();
  huge.yaw_count = 100;
  huge.pitch_count = 10;
  huge.branch_count = 10;
  huge.sample_spacing = 0.01;
  huge.period = 2.0;
  PeacockPlanner planner{huge};
  try {
    planner.setup(context());
    ADD_FAILURE() << "accepted";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "sample_spacing") << e.what();
  }
  // A long recovery brake alone: its stopping paths.
  PeacockParams long_brake = literalParams();
  long_brake.recovery_brake_duration = 1e9;
  PeacockPlanner braking{long_brake};
  EXPECT_THROW(braking.setup(context()), env::InputError);
  PeacockPlanner paper{literalParams()};
  EXPECT_NO_THROW(paper.setup(context()));
}

TEST_F(PeacockPlannerTest, ConstructorRejectsInvalidParams) {
  PeacockParams p = literalParams();
  p.score_unknown = p.score_free;
  EXPECT_THROW(PeacockPlanner{p}, std::invalid_argument);
}

TEST_F(PeacockPlannerTest, IsDeterministic) {
  PeacockPlanner a{literalParams()}, b{literalParams()};
  a.setup(context());
  b.setup(context());
  const env::VehicleState s = stateAt(position, yaw, 5.0);
  const PlanResult ra = a.plan({s, map, 0.0});
  const PlanResult rb = b.plan({s, map, 0.0});
  ASSERT_EQ(ra.trajectory.segments().size(), rb.trajectory.segments().size());
  for (std::size_t i = 0; i < ra.trajectory.segments().size(); ++i) {
    EXPECT_TRUE((ra.trajectory.segments()[i].coefficients.array() ==
                 rb.trajectory.segments()[i].coefficients.array())
                    .all());
  }
  EXPECT_EQ(ra.stats.map_lookups, rb.stats.map_lookups);
}

}  // namespace
}  // namespace peacock::planners

namespace peacock::planners {
namespace {

TEST_F(PeacockPlannerTest, AnchorsAtTheReferenceWhenGivenElseAtTheState) {
  const env::VehicleState s = stateAt(position, yaw, 5.0);
  env::ReferenceSample reference;
  reference.position = position + Eigen::Vector3d(0.3, -0.2, 0.1);
  reference.velocity = s.velocity;
  for (const bool at_reference : {true, false}) {
    PeacockParams p = literalParams();
    p.anchor_at_reference = at_reference;
    PeacockPlanner planner{p};
    planner.setup(context());
    const PlanResult r = planner.plan({s, map, 1.0, &reference});
    ASSERT_EQ(r.status, PlanStatus::ok);
    const Eigen::Vector3d expected = at_reference ? reference.position : position;
    EXPECT_NEAR((r.trajectory.sample(0.0).position - expected).norm(), 0.0, 1e-9) << at_reference;
  }
}

}  // namespace
}  // namespace peacock::planners

namespace peacock::planners {
namespace {

TEST_F(PeacockPlannerTest, RecoveryBrakeStopsInsideTheFlightVolumeEvenWhenTheWayAheadIsFree) {
  // Clear a cone of free space ahead, so only the flight volume limits the brake.
  env::ScanFrame scan;
  scan.origin = position;
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      const double a = yaw + 0.03 * i;
      const Eigen::Vector3d direction(std::cos(a), std::sin(a), 0.03 * j);
      scan.free_ray_ends.push_back(position + 16.0 * direction.normalized());
    }
  }
  map.insert(scan);
  // +-2.2 m: room to stop from 5 m/s within 10 m/s^2 (2.34 m along the 30 deg heading), so the
  // brake is shortened by the volume yet not below the acceleration limit's 0.94 s.
  PlannerContext boxed = context();
  env::Aabb box;
  box.min = position.array() - 2.2;
  box.max = position.array() + 2.2;
  boxed.flight_volume = {box};
  PeacockPlanner planner{literalParams()};
  planner.setup(boxed);
  const PlanResult r = planner.plan({stateAt(position, yaw, 5.0), map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::recovery);
  const double brake = r.trajectory.segments()[0].duration;
  EXPECT_LT(brake, 1.0);
  EXPECT_GE(brake, 1.875 * 5.0 / 10.0 - 1e-9);
  const Eigen::Vector3d rest = r.trajectory.sample(brake).position;
  EXPECT_TRUE(boxed.flight_volume[0].contains(rest)) << rest.transpose();
}

}  // namespace
}  // namespace peacock::planners

namespace peacock::planners {
namespace {

TEST_F(PeacockPlannerTest, StopFirstBrakesToRestOnceThenYawsFromRest) {
  PeacockParams p = literalParams();
  p.recovery_stop_first = true;
  PeacockPlanner planner{p};
  planner.setup(boxedIn(position));
  const PlanResult brake = planner.plan({stateAt(position, yaw, 5.0), map, 0.0});
  ASSERT_EQ(brake.status, PlanStatus::recovery);
  ASSERT_EQ(brake.trajectory.segments().size(), 1u);  // brake only, no yaw
  EXPECT_EQ(planner.consecutiveRecoveries(), 0);      // not a yaw step
  const env::ReferenceSample end = brake.trajectory.sample(brake.trajectory.duration());
  EXPECT_NEAR(end.velocity.norm(), 0.0, 1e-9);
  EXPECT_NEAR(end.yaw, yaw, 1e-12);
  // Still (slightly) moving on the next cycle, e.g. a tracking residue: no second brake-only,
  // the yaw recovery follows.
  const PlanResult yaw_step = planner.plan({stateAt(end.position, yaw, 0.01), map, 1.0});
  ASSERT_EQ(yaw_step.status, PlanStatus::recovery);
  EXPECT_EQ(planner.consecutiveRecoveries(), 1);
  EXPECT_NEAR(yaw_step.trajectory.sample(yaw_step.trajectory.duration()).yaw, yaw + 45 * kDeg,
              1e-9);
  // Later in the same sequence a residue does not bring the brake-only step back either.
  const PlanResult next = planner.plan({stateAt(end.position, yaw, 0.01), map, 2.0});
  ASSERT_EQ(next.status, PlanStatus::recovery);
  EXPECT_EQ(planner.consecutiveRecoveries(), 2);
}

TEST_F(PeacockPlannerTest, RecoveryTurnsTowardTheSideWithMoreUnknownSpace) {
  // Known free space on the left (+y) of a vehicle facing +x; the right is unknown.
  env::ScanFrame scan;
  scan.origin = position;
  for (int a = 20; a <= 160; a += 2) {
    for (const double dz : {-0.2, 0.0, 0.2}) {
      const Eigen::Vector3d direction(std::cos(a * kDeg), std::sin(a * kDeg), dz);
      scan.free_ray_ends.push_back(position + 16.0 * direction.normalized());
    }
  }
  map.insert(scan);
  PeacockParams p = literalParams();
  p.recovery_toward_unknown = true;
  PeacockPlanner planner{p};
  planner.setup(boxedIn(position));
  EXPECT_EQ(planner.recoverySense(stateAt(position, 0.0, 0.0), map), -1);  // clockwise
  // Facing -x, the same free space is on the right: counter-clockwise.
  EXPECT_EQ(planner.recoverySense(stateAt(position, std::numbers::pi, 0.0), map), 1);
  // The yaw recovery uses it: 0 -> -45 deg.
  const PlanResult r = planner.plan({stateAt(position, 0.0, 0.0), map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::recovery);
  EXPECT_NEAR(r.trajectory.sample(r.trajectory.duration()).yaw, -45 * kDeg, 1e-9);
  // Option off: always counter-clockwise.
  PeacockPlanner fixed{literalParams()};
  fixed.setup(boxedIn(position));
  EXPECT_EQ(fixed.recoverySense(stateAt(position, 0.0, 0.0), map), 1);
}

TEST_F(PeacockPlannerTest, AccelerationCheckKeepsTheChosenStepWithinTheLimit) {
  PeacockParams p = literalParams();
  p.acceleration_check = true;
  p.limit_rule = LimitRule::kill;  // steps above the limit are blocked (time_scale: see below)
  PeacockPlanner planner{p};
  PlannerContext c = context();
  c.max_acceleration = 10.0;
  planner.setup(c);
  const PlanResult r = planner.plan({stateAt(position, yaw, 5.0), map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::ok);
  EXPECT_EQ(counter(r, "from_rest"), 0.0);
  EXPECT_GT(planner.lastScore().infeasible, 0u);
  double peak = 0.0;
  for (int k = 0; k <= 200; ++k)
    peak =
        std::max(peak, r.trajectory.sample(r.trajectory.duration() * k / 200).acceleration.norm());
  EXPECT_LE(peak, 10.0 + 1e-9);
  c.max_acceleration = 0.0;
  EXPECT_THROW(planner.setup(c), env::InputError);
}

// A first step of a time-scaled bunch, re-anchored and flown, continues the reference and stays
// within both limits; a step that ends slower makes the next cycle start from its end speed.
TEST_F(PeacockPlannerTest, TimeScaledStepsChainWithoutStoppingAndWithinTheLimits) {
  PeacockParams p = literalParams();
  p.acceleration_check = true;
  p.speed_check = true;
  PeacockPlanner planner{p};
  planner.setup(context());  // max_speed 5, max_acceleration 10
  // All unknown and no unknown-blocking: the literal score prefers extreme pitches and yaws,
  // exactly the steps the limits used to kill.
  env::VehicleState s = stateAt(position, yaw, 5.0);
  bool slowed = false;
  for (int cycle = 0; cycle < 6; ++cycle) {
    const PlanResult r = planner.plan({s, map, static_cast<double>(cycle)});
    ASSERT_EQ(r.status, PlanStatus::ok) << cycle << " " << r.message;
    EXPECT_GT(planner.lastLevel(), 0);  // never from rest
    const env::ReferenceSample start = r.trajectory.sample(0.0);
    EXPECT_NEAR((start.velocity - s.velocity).norm(), 0.0, 1e-9) << cycle;
    for (int k = 0; k <= 2000; ++k) {
      const env::ReferenceSample q = r.trajectory.sample(r.trajectory.duration() * k / 2000);
      EXPECT_LE(q.velocity.norm(), 5.0 * 1.005) << cycle;
      EXPECT_LE(q.acceleration.norm(), 10.0 * 1.005) << cycle;
    }
    const env::ReferenceSample end = r.trajectory.sample(r.trajectory.duration());
    EXPECT_GT(end.velocity.norm(), 0.5);  // not at rest
    slowed = slowed || end.velocity.norm() < 4.9;
    s = stateAt(end.position, std::atan2(end.velocity.y(), end.velocity.x()), 0.0);
    s.velocity = end.velocity;
  }
  EXPECT_TRUE(slowed);  // the chain went through a slower level and came back
}

// --- Recovery that changes height ------------------------------------------------------------

// A map whose every cell is known (max_range 0.3 m: a frame clears or marks exactly one leaf).
struct WallWorld {
  env::OccupancyMap map{[] {
    env::MapParams m;
    m.max_range = 0.3;
    return m;
  }()};
  static Eigen::Vector3d leaf(const Eigen::Vector3d& p) {
    return ((p / 0.5).array().floor() + 0.5) * 0.5;
  }
  void free(const Eigen::Vector3d& p) {
    env::ScanFrame f;
    f.origin = leaf(p);
    f.free_ray_ends = {f.origin + Eigen::Vector3d(100.0, 0.0, 0.0)};
    map.insert(f);
  }
  void occupy(const Eigen::Vector3d& p) {
    env::ScanFrame f;
    f.origin = leaf(p);
    f.hits = {f.origin};
    for (int i = 0; i < 3; ++i) map.insert(f);
  }
  // Known free space x in [-3, 13], y in [-12, 12], z in [0.5, 8.5] with a wall across it at
  // x in [3, 3.5] from the ground up to wall_top: 4.25 m above a vehicle at 2.25 m, more than
  // the 3.2 m one 40 deg rest step climbs.
  explicit WallWorld(double wall_top) {
    for (double x = -2.75; x < 13; x += 0.5)
      for (double y = -11.75; y < 12; y += 0.5)
        for (double z = 0.75; z < 8.5; z += 0.5) free({x, y, z});
    for (double y = -11.75; y < 12; y += 0.5)
      for (double z = 0.25; z < wall_top; z += 0.5) occupy({3.25, y, z});
  }
};

PlannerContext wallContext() {
  PlannerContext c = context();
  env::Aabb volume;
  volume.min = Eigen::Vector3d(-100, -100, 1.0);
  volume.max = Eigen::Vector3d(100, 100, 8.0);  // the maze's flight volume in z
  c.flight_volume = {volume};
  return c;
}

TEST_F(PeacockPlannerTest, RecoveryClimbsOverAWallTheBunchCannotClimbInOneStep) {
  const WallWorld world(6.0);
  const Eigen::Vector3d start(0.25, 0.25, 2.25);
  const PeacockParams defaults;  // recovery_change_height on
  ASSERT_TRUE(defaults.recovery_change_height);
  PeacockPlanner planner{defaults};
  planner.setup(wallContext());
  const env::VehicleState at_rest = stateAt(start, 0.0, 0.0);
  const PlanResult climb = planner.plan({at_rest, world.map, 0.0});
  ASSERT_EQ(climb.status, PlanStatus::recovery) << climb.message;
  EXPECT_EQ(planner.lastScore().max_score, 0.0);  // the wall blocks every candidate
  const env::ReferenceSample end = climb.trajectory.sample(climb.trajectory.duration());
  EXPECT_NEAR((end.position.head<2>() - start.head<2>()).norm(), 0.0, 1e-9);  // straight up
  // Up to the nearest height (0.5 m steps) from which a rest step climbs over the wall.
  EXPECT_GT(end.position.z(), start.z() + 0.25);
  EXPECT_LE(end.position.z(), 8.0);
  EXPECT_NEAR(end.velocity.norm(), 0.0, 1e-9);
  EXPECT_NEAR(end.yaw, 0.0, 1e-12);               // heading held
  EXPECT_EQ(planner.consecutiveRecoveries(), 0);  // yaws bound the recovery, not height moves
  for (int k = 0; k <= 1000; ++k) {
    const env::ReferenceSample q = climb.trajectory.sample(climb.trajectory.duration() * k / 1000);
    EXPECT_LE(q.velocity.norm(), 5.0 * 1.005);
    EXPECT_LE(q.acceleration.norm(), 10.0 * 1.005);
    EXPECT_NEAR(q.yaw, 0.0, 1e-12);
  }
  // From the new height the way over the wall scores: the vehicle flies on, facing +x.
  const PlanResult over = planner.plan({stateAt(end.position, 0.0, 0.0), world.map, 2.0});
  ASSERT_EQ(over.status, PlanStatus::ok) << over.message;
  const env::ReferenceSample beyond = over.trajectory.sample(over.trajectory.duration());
  EXPECT_GT(beyond.position.x(), 3.5);         // past the wall
  EXPECT_GT(beyond.position.z() - 0.45, 6.0);  // above it, safety ball included

  // The old recovery (switch off) yaws in place at the vehicle's own height.
  PeacockParams old = defaults;
  old.recovery_change_height = false;
  PeacockPlanner yawing{old};
  yawing.setup(wallContext());
  const PlanResult turn = yawing.plan({at_rest, world.map, 0.0});
  ASSERT_EQ(turn.status, PlanStatus::recovery);
  const env::ReferenceSample turned = turn.trajectory.sample(turn.trajectory.duration());
  EXPECT_NEAR((turned.position - start).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(turned.yaw), 45 * kDeg, 1e-9);
}

TEST_F(PeacockPlannerTest, RecoveryDescendsUnderAnUpperBlockedWallAndYawsWhenNoHeightHelps) {
  // An upper-blocked wall (the maze's w205): occupied from 3 m up, free below. A vehicle at
  // 7.25 m must descend 4.5 m to pass under it.
  WallWorld world(0.0);
  for (double y = -11.75; y < 12; y += 0.5)
    for (double z = 3.25; z < 8.5; z += 0.5) world.occupy({3.25, y, z});
  const Eigen::Vector3d start(0.25, 0.25, 7.25);
  PeacockPlanner planner{PeacockParams{}};
  planner.setup(wallContext());
  const PlanResult duck = planner.plan({stateAt(start, 0.0, 0.0), world.map, 0.0});
  ASSERT_EQ(duck.status, PlanStatus::recovery) << duck.message;
  const env::ReferenceSample end = duck.trajectory.sample(duck.trajectory.duration());
  EXPECT_LT(end.position.z(), start.z() - 0.25);
  EXPECT_GE(end.position.z(), 1.0);
  EXPECT_NEAR((end.position.head<2>() - start.head<2>()).norm(), 0.0, 1e-9);
  const PlanResult under = planner.plan({stateAt(end.position, 0.0, 0.0), world.map, 2.0});
  ASSERT_EQ(under.status, PlanStatus::ok) << under.message;
  const env::ReferenceSample beyond = under.trajectory.sample(under.trajectory.duration());
  EXPECT_GT(beyond.position.x(), 3.5);
  EXPECT_LT(beyond.position.z() + 0.45, 3.0);

  // A full-height wall: no height helps, so the recovery yaws (once per heading it probes).
  const WallWorld full(8.5);
  PeacockPlanner blocked{PeacockParams{}};
  blocked.setup(wallContext());
  const PlanResult r =
      blocked.plan({stateAt(Eigen::Vector3d(0.25, 0.25, 2.25), 0.0, 0.0), full.map, 0.0});
  ASSERT_EQ(r.status, PlanStatus::recovery);
  EXPECT_EQ(blocked.consecutiveRecoveries(), 1);
  const env::ReferenceSample turned = r.trajectory.sample(r.trajectory.duration());
  EXPECT_NEAR(turned.position.z(), 2.25, 1e-9);
  EXPECT_NEAR(std::abs(turned.yaw), 45 * kDeg, 1e-9);
  bool probed = false;
  for (const auto& [name, value] : r.stats.counters)
    probed = probed || (name == "height_probes" && value > 0.0);
  EXPECT_TRUE(probed);
}

}  // namespace
}  // namespace peacock::planners
