#include "planners/frontier/frontier_viewpoints.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/planners/frontier/frontier_test_maps.hpp"

namespace peacock::planners {
namespace {

using frontier_test::handMapParams;
using frontier_test::markFreeBlock;
using frontier_test::markOccupiedBlock;

PlannerContext smallContext() {
  PlannerContext context;
  context.map_bounds = {{0, 0, 0}, {12, 12, 3}};
  context.flight_volume = {context.map_bounds};
  context.camera.max_range = 15.0;
  return context;
}

// A free room (bounds-filling) with a 1-cell unknown column at (6.25, 6.25):
// its free neighbours are one frontier cluster of 4 cells per layer.
struct ColumnRoom {
  env::OccupancyMap map{handMapParams()};
  explicit ColumnRoom(bool wall) {
    for (int x = 0; x < 24; ++x)
      for (int y = 0; y < 24; ++y)
        for (int z = 0; z < 6; ++z) {
          if (x == 12 && y == 12) continue;  // the unknown column
          // Optionally a full-height occupied wall at x in [9, 9.5] for y >= 3.
          if (wall && x == 18 && y >= 6) {
            markOccupiedBlock(map, {x, y, z}, {x, y, z});
          } else {
            markFreeBlock(map, {x, y, z}, {x, y, z});
          }
        }
  }
};

FrontierCluster columnCluster(const env::OccupancyMap& map, const PlannerContext& context) {
  FrontierGrid grid(context.map_bounds, context.flight_volume, 0.5);
  grid.update(map);
  const std::vector<FrontierCluster> clusters = clusterFrontiers(grid, 4, 100.0);
  EXPECT_EQ(clusters.size(), 1u);
  return clusters.front();
}

TEST(FrontierViewpoints, AViewpointBehindAWallSeesNothing) {
  const PlannerContext context = smallContext();
  const ColumnRoom room(true);
  const FrontierCluster cluster = columnCluster(room.map, context);
  ASSERT_EQ(cluster.points.size(), 24u);
  const common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
  // From x = 11 looking west at the column (x = 6.25) through the wall at x
  // = 9..9.5.
  EXPECT_EQ(countVisible(cluster.points, room.map, {11.0, 6.25, 1.5}, std::numbers::pi, frustum),
            0);
  // The same view without the wall sees the column's east side.
  const ColumnRoom open(false);
  EXPECT_GT(countVisible(cluster.points, open.map, {11.0, 6.25, 1.5}, std::numbers::pi, frustum),
            0);
  // Facing away, nothing.
  EXPECT_EQ(countVisible(cluster.points, open.map, {11.0, 6.25, 1.5}, 0.0, frustum), 0);
}

TEST(FrontierViewpoints, RingsGiveValidViewpointsFacingTheCluster) {
  const PlannerContext context = smallContext();
  const ColumnRoom room(true);
  const FrontierCluster cluster = columnCluster(room.map, context);
  const common::VehicleValidity validity(context, {});
  const common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
  FrontierParams p;
  p.viewpoint_radius_min = 2.0;
  p.viewpoint_radius_max = 4.0;
  p.viewpoint_radius_count = 3;
  p.min_visible_cells = 3;
  p.viewpoints_per_cluster = 100;
  p.viewpoint_decay = 0.01;
  const ViewpointSearch search = findViewpoints(cluster, room.map, validity, frustum, p);
  EXPECT_EQ(search.positions_evaluated, 3u * 24u);
  ASSERT_FALSE(search.viewpoints.empty());
  for (std::size_t k = 0; k < search.viewpoints.size(); ++k) {
    const Viewpoint& vp = search.viewpoints[k];
    EXPECT_TRUE(validity.positionValid(room.map, vp.position));
    EXPECT_NEAR(vp.position.z(), cluster.mean.z(), 1e-9);
    EXPECT_GT(vp.visible, 3);
    EXPECT_EQ(vp.visible, countVisible(cluster.points, room.map, vp.position, vp.yaw, frustum));
    if (k > 0) {
      EXPECT_LE(vp.visible, search.viewpoints[k - 1].visible);
    }
    // Nothing east of the wall sees the column.
    EXPECT_LT(vp.position.x(), 9.0);
  }
  // The decay and the count cut the list.
  p.viewpoints_per_cluster = 2;
  EXPECT_EQ(findViewpoints(cluster, room.map, validity, frustum, p).viewpoints.size(), 2u);
  p.viewpoints_per_cluster = 100;
  p.viewpoint_decay = 1.0;
  for (const Viewpoint& vp : findViewpoints(cluster, room.map, validity, frustum, p).viewpoints)
    EXPECT_EQ(vp.visible, search.viewpoints.front().visible);
}

TEST(FrontierViewpoints, AClusterWithNoValidPositionIsDormant) {
  const PlannerContext context = smallContext();
  const ColumnRoom room(false);
  const FrontierCluster cluster = columnCluster(room.map, context);
  const common::VehicleValidity validity(context, {});
  const common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
  FrontierParams p;
  p.viewpoint_radius_min = 20.0;  // every ring outside the bounds
  p.viewpoint_radius_max = 25.0;
  EXPECT_TRUE(findViewpoints(cluster, room.map, validity, frustum, p).viewpoints.empty());
}

}  // namespace
}  // namespace peacock::planners
