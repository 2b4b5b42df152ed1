#include "planners/mbp/global_graph.hpp"

#include <gtest/gtest.h>

#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

// The hall with a wall across it at x in [10, 10.5] except where the tests go round it: the
// wall stands for y < 6, so the way from x < 10 to x > 10.5 is through y in [6, 8].
struct WalledHall {
  env::OccupancyMap map{common::testing::handMapParams()};
  PlannerContext context = testing::mbpContext({-10, -10, 0}, {30, 18, 4});
  WalledHall() {
    for (double x = 0.25; x < 20.0; x += 0.5)
      for (double y = 0.25; y < 8.0; y += 0.5)
        for (double z = 0.25; z < 4.0; z += 0.5) {
          if (x > 10.0 && x < 10.5 && y < 6.0) {
            common::testing::markOccupied(map, {x, y, z});
          } else {
            common::testing::markFree(map, {x, y, z});
          }
        }
  }
};

TEST(GlobalGraph, LinksOnlyFreeSegmentsAndFindsTheBestFrontierByDiscountedGain) {
  const WalledHall hall;
  LocalCells cells;
  cells.reset(hall.map, hall.context.map_bounds, 0.5);
  const VehicleCheck check(hall.context.flight_volume, hall.context.map_bounds, 0.7, 0.25, 0.5);
  GlobalGraph graph(6.0, 0.25);
  const int a = graph.addVertex({6.0, 3.0, 2.25}, false, std::nullopt, {}, cells, check);
  // Behind the wall, 8.7 m away: no straight link (too far, and through the wall).
  const int behind = graph.addVertex({14.0, 6.5, 2.25}, true, std::nullopt, {}, cells, check);
  EXPECT_EQ(graph.edgeCount(), 0u);
  // Round the wall through the gap: linked along a known path to a, and straight to behind.
  const int gap = graph.addVertex({10.25, 7.0, 2.25}, false, a, {{8.0, 6.5, 2.25}}, cells, check);
  EXPECT_EQ(graph.edgeCount(), 2u);
  // A near frontier with a small gain.
  const int near = graph.addVertex({4.0, 3.0, 2.25}, true, std::nullopt, {}, cells, check);
  EXPECT_EQ(graph.nearest({4.6, 3.2, 2.0}), near);
  auto gain = [&](int v) { return v == behind ? 100.0 : (v == near ? 90.0 : 0.0); };
  // With no discount the larger gain wins, via the gap; with a steep one the near one wins.
  const auto far = graph.bestFrontier(a, 0.0, gain);
  ASSERT_TRUE(far);
  EXPECT_EQ(far->vertex, behind);
  ASSERT_EQ(far->waypoints.size(), 3u);  // via point, gap vertex, target
  EXPECT_EQ(far->waypoints[0], Eigen::Vector3d(8.0, 6.5, 2.25));
  EXPECT_EQ(far->waypoints[1], graph.position(gap));
  EXPECT_EQ(far->waypoints[2], graph.position(behind));
  const double expected = (Eigen::Vector3d(8.0, 6.5, 2.25) - graph.position(a)).norm() +
                          (graph.position(gap) - Eigen::Vector3d(8.0, 6.5, 2.25)).norm() +
                          (graph.position(behind) - graph.position(gap)).norm();
  EXPECT_NEAR(far->length, expected, 1e-12);
  const auto close = graph.bestFrontier(a, 0.5, gain);
  ASSERT_TRUE(close);
  EXPECT_EQ(close->vertex, near);
  // A frontier whose gain is gone stops being one; none left: nullopt.
  EXPECT_FALSE(graph.bestFrontier(a, 0.0, [](int) { return 0.0; }));
  EXPECT_FALSE(graph.isFrontier(behind));
  EXPECT_FALSE(graph.isFrontier(near));
}

}  // namespace
}  // namespace peacock::planners
