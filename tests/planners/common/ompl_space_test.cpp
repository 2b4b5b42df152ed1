#include "planners/common/ompl_space.hpp"

#include <gtest/gtest.h>

#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners::common {
namespace {

using testing::handMapParams;
using testing::markFreeBox;
using testing::markOccupiedBox;

// A free room [0, 6] x [0, 5] x [0, 2] with a wall at x in [3, 3.5] that leaves a gap at
// y in [3, 5]; outside the room everything is unknown.
struct Room {
  env::OccupancyMap map{handMapParams()};
  PlannerContext context;
  Room() {
    markFreeBox(map, {0.0, 0.0, 0.0}, {6.0, 5.0, 2.0});
    markOccupiedBox(map, {3.0, 0.0, 0.0}, {3.5, 3.0, 2.0});
    context.map_bounds = {Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(7, 6, 3)};
    context.flight_volume = {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 5, 2)}};
  }
};

Eigen::Vector3d at(const ompl::base::State* s) {
  const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

TEST(OmplSpace, SamplingBoxIsTheFlightVolumeWithinTheMapBounds) {
  Room room;
  room.context.flight_volume.push_back({Eigen::Vector3d(5, 3, 1), Eigen::Vector3d(9, 4, 2)});
  const env::Aabb box = samplingBox(room.context);
  EXPECT_EQ(box.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(box.max, Eigen::Vector3d(7, 5, 2));
  room.context.flight_volume.clear();
  EXPECT_EQ(samplingBox(room.context).max, Eigen::Vector3d(7, 6, 3));
}

TEST(OmplSpace, SamplersAreSeededBySeedAndAllocationOrderOnly) {
  Room room;
  const VehicleValidity validity(room.context, {});
  auto draw = [&](std::uint64_t seed, int skip) {
    const auto si = makeSpaceInformation(room.context, validity, room.map, seed);
    for (int i = 0; i < skip; ++i) si->allocStateSampler();
    const auto sampler = si->allocStateSampler();
    ompl::base::ScopedState<> s(si->getStateSpace());
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < 5; ++i) {
      sampler->sampleUniform(s.get());
      out.push_back(at(s.get()));
      EXPECT_TRUE(si->satisfiesBounds(s.get()));
    }
    return out;
  };
  const auto a = draw(42, 0);
  // Unrelated OMPL randomness in between must not matter.
  ompl::RNG unrelated;
  (void)unrelated.uniform01();
  EXPECT_EQ(draw(42, 0), a);
  EXPECT_NE(draw(43, 0), a);
  EXPECT_NE(draw(42, 1), a);  // the second sampler has its own stream
}

TEST(OmplSpace, ValidityAndMotionsFollowTheVehicleValidity) {
  Room room;
  const VehicleValidity validity(room.context, {});
  const auto si = makeSpaceInformation(room.context, validity, room.map, 1);
  ompl::base::ScopedState<> a(si->getStateSpace());
  ompl::base::ScopedState<> b(si->getStateSpace());
  a[0] = 1.0, a[1] = 1.0, a[2] = 1.0;
  b[0] = 5.0, b[1] = 1.0, b[2] = 1.0;
  EXPECT_TRUE(si->isValid(a.get()));
  EXPECT_TRUE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));  // through the wall
  b[0] = 2.5;
  EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

TEST(OmplSpace, CountingTerminationAllowsExactlyTheBudget) {
  const auto ptc = countingTermination(2);
  EXPECT_FALSE(ptc());
  EXPECT_FALSE(ptc());
  EXPECT_TRUE(ptc());
  EXPECT_TRUE(ptc());
}

void expectPathInKnownFreeSpace(const std::vector<Eigen::Vector3d>& path,
                                const VehicleValidity& validity, const env::OccupancyMap& map) {
  ASSERT_GE(path.size(), 2u);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(validity.motionValid(map, path[i], path[i + 1]));
  }
}

TEST(OmplSpace, PlanPathIsDeterministicAndStaysInKnownFreeSpace) {
  Room room;
  const VehicleValidity validity(room.context, {});
  const Eigen::Vector3d from(1.0, 1.0, 1.0);
  const Eigen::Vector3d to(5.0, 1.0, 1.0);
  for (const char* type : {"rrtconnect", "rrtstar"}) {
    PathPlanOptions options;
    options.planner = type;
    options.iterations = 3000;
    const auto si = makeSpaceInformation(room.context, validity, room.map, 5);
    const auto first = planPath(si, from, to, options, 11);
    expectPathInKnownFreeSpace(first, validity, room.map);
    EXPECT_LT((first.front() - from).norm(), 1e-12);
    EXPECT_LT((first.back() - to).norm(), 1e-12);
    // It goes through the gap (y > 3 at the wall).
    bool through_gap = false;
    for (const auto& p : first) through_gap = through_gap || p.y() > 2.9;
    EXPECT_TRUE(through_gap) << type;
    // Same seed, a fresh space and other planning in between: the same path.
    (void)planPath(si, to, from, options, 99);
    const auto again =
        planPath(makeSpaceInformation(room.context, validity, room.map, 5), from, to, options, 11);
    EXPECT_EQ(again, first) << type;
  }
}

TEST(OmplSpace, PlanPathReportsTheIterationsItUsed) {
  Room room;
  const VehicleValidity validity(room.context, {});
  const auto si = makeSpaceInformation(room.context, validity, room.map, 5);
  for (const char* type : {"rrtconnect", "rrtstar"}) {
    PathPlanOptions options;
    options.planner = type;
    options.iterations = 3000;
    PathPlanStats stats;
    stats.iterations = 12345;  // overwritten
    const auto path = planPath(si, {1.0, 1.0, 1.0}, {5.0, 1.0, 1.0}, options, 11, &stats);
    ASSERT_FALSE(path.empty()) << type;
    EXPECT_TRUE(stats.solved);
    EXPECT_GT(stats.iterations, 0u);
    EXPECT_LE(stats.iterations, 3000u);
    if (std::string(type) == "rrtconnect") {
      // RRTConnect stops at its first connection, well before the budget here.
      EXPECT_LT(stats.iterations, 3000u);
    } else {
      EXPECT_EQ(stats.iterations, 3000u);  // RRT* refines until the budget ends
    }
    if (path.size() > 2) {
      EXPECT_GT(stats.shortcut_checks, 0u);
    }
  }
  // A budget too small to go round the wall: every iteration used, no solution.
  PathPlanOptions tiny;
  tiny.iterations = 3;
  tiny.range = 0.5;
  PathPlanStats stats;
  EXPECT_TRUE(planPath(si, {1.0, 1.0, 1.0}, {5.0, 1.0, 1.0}, tiny, 11, &stats).empty());
  EXPECT_FALSE(stats.solved);
  EXPECT_EQ(stats.iterations, 3u);
  // An invalid end: nothing planned, nothing used.
  EXPECT_TRUE(planPath(si, {3.25, 1.0, 1.0}, {5.0, 1.0, 1.0}, tiny, 11, &stats).empty());
  EXPECT_EQ(stats.iterations, 0u);
}

TEST(OmplSpace, PlanPathReturnsNothingForAnInvalidEndOrAnUnknownPlanner) {
  Room room;
  const VehicleValidity validity(room.context, {});
  const auto si = makeSpaceInformation(room.context, validity, room.map, 5);
  EXPECT_TRUE(planPath(si, {3.25, 1.0, 1.0}, {5.0, 1.0, 1.0}, {}, 1).empty());  // in the wall
  EXPECT_TRUE(planPath(si, {1.0, 1.0, 1.0}, {8.0, 1.0, 1.0}, {}, 1).empty());   // outside
  PathPlanOptions bad;
  bad.planner = "prm";
  EXPECT_TRUE(planPath(si, {1.0, 1.0, 1.0}, {2.0, 1.0, 1.0}, bad, 1).empty());
}

}  // namespace
}  // namespace peacock::planners::common
