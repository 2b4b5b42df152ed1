#include "planners/mbp/global_path.hpp"

#include <gtest/gtest.h>

#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

env::MotionLimits limits() {
  env::MotionLimits l;
  l.max_speed = 2.5;
  l.max_acceleration = 2.0;
  return l;
}

bool everyStateFree(const env::Trajectory& path, const LocalCells& cells, VehicleCheck check) {
  check.clearLocalBox();
  for (double t = 0.0; t <= path.duration(); t += 0.01)
    if (check.check(cells, path.sample(t).position) != Footprint::free) return false;
  return true;
}

TEST(GlobalPath, SubdividedCutsEveryLegIntoPiecesNoLongerThanTheSpacingAndKeepsThePoints) {
  const std::vector<Eigen::Vector3d> points{{2.5, 0, 0}, {2.5, 0.4, 0}};
  const std::vector<Eigen::Vector3d> out = subdivided(Eigen::Vector3d::Zero(), points, 1.0);
  ASSERT_EQ(out.size(), 4u);  // 3 pieces of 0.83 m, then one of 0.4 m
  EXPECT_TRUE(out[2].isApprox(points[0]));
  EXPECT_TRUE(out[3].isApprox(points[1]));
  EXPECT_TRUE(out[0].isApprox(Eigen::Vector3d(2.5 / 3.0, 0, 0)));
}

TEST(GlobalPath, FliesThroughTheVerticesWhenThatCurveIsFreeEvenBeyondTheLocalBox) {
  const testing::MbpHall hall;  // known free hall [0, 20] x [0, 8] x [0, 4]
  LocalCells cells;
  cells.reset(hall.map, hall.context.map_bounds, 0.5);
  VehicleCheck check(hall.context.flight_volume, hall.context.map_bounds, 0.7, 0.25, 0.5);
  // The cycle's local box ends at x = 6: a global path is flown to its end regardless, so its
  // check must not call the rest "outside" (and must not let it through as not occupied).
  check.setLocalBox({{0, 0, 0}, {6, 8, 4}});
  const std::vector<Eigen::Vector3d> route{{8.0, 4.0, 2.25}, {16.0, 4.0, 2.25}};
  const std::optional<env::Trajectory> path =
      globalPath({2.0, 4.0, 2.25}, 0.0, route, limits(), 1.0, cells, check);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->segments().size(), 2u);  // the vertices, not 1 m pieces
  EXPECT_TRUE(path->sample(path->duration()).position.isApprox(route.back()));
  EXPECT_TRUE(everyStateFree(*path, cells, check));
  const env::TrajectoryPeaks peaks = env::samplePeaks(*path, 0.01);
  EXPECT_LE(peaks.speed, 2.5 * 1.02);
  EXPECT_LE(peaks.acceleration, 2.0 * 1.02);
}

TEST(GlobalPath, FallsBackToFineWaypointsWhenTheCurveThroughTheVerticesCutsIntoUnknownSpace) {
  // Known free: an L of corridors, x in [0, 12] at y in [0, 2] and y in [0, 12] at x in
  // [10, 12]; the rest of the square is unknown. A fast curve through the corner vertex
  // swings wide; 1 m pieces keep to the corridors.
  env::OccupancyMap map(common::testing::handMapParams());
  for (double x = 0.25; x < 12.0; x += 0.5)
    for (double y = 0.25; y < 12.0; y += 0.5)
      for (double z = 0.25; z < 4.0; z += 0.5)
        if (y < 2.0 || x > 10.0) common::testing::markFree(map, {x, y, z});
  const PlannerContext context = testing::mbpContext({-10, -10, 0}, {30, 18, 4});
  LocalCells cells;
  cells.reset(map, context.map_bounds, 0.5);
  const VehicleCheck check(context.flight_volume, context.map_bounds, 0.7, 0.25, 0.5);
  const Eigen::Vector3d start(1.0, 1.0, 2.25);
  const std::vector<Eigen::Vector3d> route{{11.0, 1.0, 2.25}, {11.0, 11.0, 2.25}};
  env::BoundaryState from;
  from.position = start;
  ASSERT_FALSE(
      everyStateFree(env::smoothPath(route, from, 0.0, std::nullopt, limits()), cells, check))
      << "the test needs a coarse curve that leaves the corridors";
  const std::optional<env::Trajectory> path =
      globalPath(start, 0.0, route, limits(), 1.0, cells, check);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->segments().size(), 20u);  // 10 + 10 pieces of 1 m
  EXPECT_TRUE(everyStateFree(*path, cells, check));
}

TEST(GlobalPath, NoPathWhenTheRouteCrossesUnknownSpaceOrLeavesTheFlightVolume) {
  const testing::MbpHall hall(-1.0, 12.0);  // unknown from x = 12
  LocalCells cells;
  cells.reset(hall.map, hall.context.map_bounds, 0.5);
  const VehicleCheck check(hall.context.flight_volume, hall.context.map_bounds, 0.7, 0.25, 0.5);
  EXPECT_FALSE(globalPath({2.0, 4.0, 2.25}, 0.0, {{16.0, 4.0, 2.25}}, limits(), 1.0, cells, check));
  // The flight volume ends 0.5 m below the map's top (z = 3.5).
  EXPECT_FALSE(globalPath({2.0, 4.0, 2.25}, 0.0, {{6.0, 4.0, 3.75}}, limits(), 1.0, cells, check));
  EXPECT_FALSE(globalPath({2.0, 4.0, 2.25}, 0.0, {}, limits(), 1.0, cells, check));
}

}  // namespace
}  // namespace peacock::planners
