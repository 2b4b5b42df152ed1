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

// The column room, its one frontier cluster, the vehicle check and the 15 m camera frustum.
struct ColumnScene {
  explicit ColumnScene(bool wall)
      : room(wall), cluster(columnCluster(room.map, context)), validity(context, {}) {}
  PlannerContext context = smallContext();
  ColumnRoom room;
  FrontierCluster cluster;
  common::VehicleValidity validity;
  common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
};

TEST(FrontierViewpoints, AViewpointBehindAWallSeesNothing) {
  const PlannerContext context = smallContext();
  const ColumnRoom room(true);
  const FrontierCluster cluster = columnCluster(room.map, context);
  ASSERT_EQ(cluster.points.size(), 24u);
  const common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
  // From x = 11 looking west at the column (x = 6.25) through the wall at x
  // = 9..9.5.
  EXPECT_EQ(countVisible(cluster.points, room.map, {11.0, 6.25, 1.5}, std::numbers::pi, frustum,
                         common::UnknownCells::transparent),
            0);
  // The same view without the wall sees the column's east side.
  const ColumnRoom open(false);
  EXPECT_GT(countVisible(cluster.points, open.map, {11.0, 6.25, 1.5}, std::numbers::pi, frustum,
                         common::UnknownCells::transparent),
            0);
  // Facing away, nothing.
  EXPECT_EQ(countVisible(cluster.points, open.map, {11.0, 6.25, 1.5}, 0.0, frustum,
                         common::UnknownCells::transparent),
            0);
}

// ColumnRoom without the wall, but with the slab x in [9, 9.5], y >= 3 left unknown.
struct UnknownSlabRoom {
  env::OccupancyMap map{handMapParams()};
  UnknownSlabRoom() {
    for (int x = 0; x < 24; ++x)
      for (int y = 0; y < 24; ++y)
        for (int z = 0; z < 6; ++z) {
          if ((x == 12 && y == 12) || (x == 18 && y >= 6)) continue;
          markFreeBlock(map, {x, y, z}, {x, y, z});
        }
  }
};

TEST(FrontierViewpoints, UnknownCellsOnTheWayBlockAViewOnlyWhenAsked) {
  const PlannerContext context = smallContext();
  const ColumnRoom open(false);
  const FrontierCluster cluster = columnCluster(open.map, context);
  const UnknownSlabRoom slab;
  const common::Frustum frustum = common::Frustum::fromCamera(context.camera, 15.0);
  const Eigen::Vector3d east(11.0, 6.25, 1.5);
  const int through = countVisible(cluster.points, slab.map, east, std::numbers::pi, frustum,
                                   common::UnknownCells::transparent);
  EXPECT_GT(through, 0);
  EXPECT_EQ(through, countVisible(cluster.points, open.map, east, std::numbers::pi, frustum,
                                  common::UnknownCells::transparent));
  EXPECT_EQ(countVisible(cluster.points, slab.map, east, std::numbers::pi, frustum,
                         common::UnknownCells::blocking),
            0);
  // The viewpoint search: east of the slab only when unknown cells do not block (FUEL: they do).
  const common::VehicleValidity validity(context, {});
  FrontierParams p;
  p.viewpoint_radius_min = 3.0;
  p.viewpoint_radius_max = 5.0;
  p.viewpoint_radius_count = 3;
  p.min_visible_cells = 3;
  p.viewpoints_per_cluster = 100;
  p.viewpoint_decay = 0.01;
  EXPECT_TRUE(FrontierParams{}.viewpoint_unknown_blocks);
  auto eastOfSlab = [&](bool unknown_blocks) {
    p.viewpoint_unknown_blocks = unknown_blocks;
    int count = 0;
    for (const Viewpoint& vp : findViewpoints(cluster, slab.map, validity, frustum, p).viewpoints) {
      if (vp.position.x() > 9.5 && vp.position.y() > 3.5) ++count;
    }
    return count;
  };
  EXPECT_GT(eastOfSlab(false), 0);
  EXPECT_EQ(eastOfSlab(true), 0);
}

TEST(FrontierViewpoints, RingsGiveValidViewpointsFacingTheCluster) {
  const ColumnScene scene(true);
  FrontierParams p;
  p.viewpoint_radius_min = 2.0;
  p.viewpoint_radius_max = 4.0;
  p.viewpoint_radius_count = 3;
  p.min_visible_cells = 3;
  p.viewpoints_per_cluster = 100;
  p.viewpoint_decay = 0.01;
  const ViewpointSearch search =
      findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, p);
  EXPECT_EQ(search.positions_evaluated, 3u * 24u);
  ASSERT_FALSE(search.viewpoints.empty());
  for (std::size_t k = 0; k < search.viewpoints.size(); ++k) {
    const Viewpoint& vp = search.viewpoints[k];
    EXPECT_TRUE(scene.validity.positionValid(scene.room.map, vp.position));
    EXPECT_NEAR(vp.position.z(), scene.cluster.mean.z(), 1e-9);
    EXPECT_GT(vp.visible, 3);
    EXPECT_EQ(vp.visible, countVisible(scene.cluster.points, scene.room.map, vp.position, vp.yaw,
                                       scene.frustum, common::UnknownCells::blocking));
    if (k > 0) {
      EXPECT_LE(vp.visible, search.viewpoints[k - 1].visible);
    }
    // Nothing east of the wall sees the column.
    EXPECT_LT(vp.position.x(), 9.0);
  }
  // The decay and the count cut the list.
  p.viewpoints_per_cluster = 2;
  EXPECT_EQ(findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, p)
                .viewpoints.size(),
            2u);
  p.viewpoints_per_cluster = 100;
  p.viewpoint_decay = 1.0;
  for (const Viewpoint& vp :
       findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, p).viewpoints)
    EXPECT_EQ(vp.visible, search.viewpoints.front().visible);
}

TEST(FrontierViewpoints, AClusterWithNoValidPositionIsDormant) {
  const ColumnScene scene(false);
  FrontierParams p;
  p.viewpoint_radius_min = 20.0;  // every ring outside the bounds
  p.viewpoint_radius_max = 25.0;
  p.viewpoint_fallback_radius_max = 0.0;  // and no fallback
  const ViewpointSearch search =
      findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, p);
  EXPECT_TRUE(search.viewpoints.empty());
  EXPECT_EQ(search.positions_valid, 0u);
  EXPECT_FALSE(search.used_fallback_rings);
}

// Where the scaled rings give nothing (a corridor's walls), FUEL's own 1.5-2.5 m rings are tried.
TEST(FrontierViewpoints, AClusterWithNoViewpointOnTheRingsGetsThemOnTheFallbackRings) {
  const ColumnScene scene(false);
  FrontierParams p;
  p.viewpoint_radius_min = 20.0;
  p.viewpoint_radius_max = 25.0;
  const ViewpointSearch search =
      findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, p);
  EXPECT_TRUE(search.used_fallback_rings);
  ASSERT_FALSE(search.viewpoints.empty());
  EXPECT_GT(search.positions_valid, 0u);
  EXPECT_EQ(search.positions_evaluated, 2u * 4u * 24u);  // both ring sets
  for (const Viewpoint& vp : search.viewpoints) {
    const double r = (vp.position - scene.cluster.mean).head<2>().norm();
    EXPECT_GE(r, 1.5 - 1e-9);
    EXPECT_LE(r, 2.5 + 1e-9);
  }
  // Found on the main rings: the fallback is not searched.
  FrontierParams defaults;
  const ViewpointSearch main =
      findViewpoints(scene.cluster, scene.room.map, scene.validity, scene.frustum, defaults);
  EXPECT_FALSE(main.used_fallback_rings);
}

}  // namespace
}  // namespace peacock::planners
