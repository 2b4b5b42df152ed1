#include "planners/mbp/sensor_gain.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/planners/common/hand_map.hpp"
#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

// One gain ray along -x from (5.25, 0.25, 2.25) over 3 m crosses x-cells 10 down to 5 (the end
// point's cell 4 excluded). Cells 8..10 are free, 7 is unknown or occupied, 5..6 unknown.
struct LineMap {
  env::OccupancyMap map{common::testing::handMapParams()};
  explicit LineMap(bool wall) {
    for (double x = 4.25; x < 5.5; x += 0.5) common::testing::markFree(map, {x, 0.25, 2.25});
    if (wall) common::testing::markOccupied(map, {3.25, 0.25, 2.25});
  }
};

MbpParams oneRayParams() {
  MbpParams p;
  p.gain_range = 3.0;
  p.gain_azimuth_step_deg = 360.0;   // one azimuth: -180 deg (MBP's loop starts there)
  p.gain_elevation_step_deg = 30.0;  // one elevation
  return p;
}

TEST(SensorGain, LidarRaysFollowTheBeamSpanAtMbpResolution) {
  PlannerContext c = testing::mbpContext({0, 0, 0}, {10, 10, 4});
  const GainRays rays = gainRays(c, MbpParams{});
  EXPECT_EQ(rays.directions.size(), 72u * 10u);  // 360/5 azimuths x (-15..12 by 3) elevations
  EXPECT_EQ(rays.range, 20.0);
  EXPECT_FALSE(rays.follows_yaw);
  c.sensor = env::SensorKind::camera;
  const GainRays cam = gainRays(c, MbpParams{});
  EXPECT_EQ(cam.directions.size(), 12u * 15u);  // 60/5 x 45/3
  EXPECT_EQ(cam.range, 15.0);
  EXPECT_TRUE(cam.follows_yaw);
}

TEST(SensorGain, EqualsTheHandCountForTheLidar) {
  PlannerContext c = testing::mbpContext({-10, -10, 0}, {10, 10, 4});
  c.lidar.beams = 1;
  c.lidar.min_elevation_deg = c.lidar.max_elevation_deg = 0.0;
  const MbpParams p = oneRayParams();
  const GainRays rays = gainRays(c, p);
  ASSERT_EQ(rays.directions.size(), 1u);
  EXPECT_NEAR(rays.directions[0].x(), -1.0, 1e-12);
  const env::Aabb bounds = c.map_bounds;
  for (const bool wall : {false, true}) {
    const LineMap m(wall);
    LocalCells cells;
    cells.reset(m.map, bounds, 0.5);
    const VertexGain g = vertexGain(cells, {5.25, 0.25, 2.25}, 0.0, rays, bounds, p);
    if (!wall) {
      EXPECT_EQ(g.free, 3u);
      EXPECT_EQ(g.unknown, 3u);
      EXPECT_EQ(g.occupied, 0u);
      EXPECT_DOUBLE_EQ(g.gain, 3 * 50.0 + 3 * 1.0);
    } else {  // the ray stops at the wall cell (6), counted as occupied (weight 0)
      EXPECT_EQ(g.free, 3u);
      EXPECT_EQ(g.unknown, 1u);
      EXPECT_EQ(g.occupied, 1u);
      EXPECT_DOUBLE_EQ(g.gain, 50.0 + 3.0);
    }
    // Cells outside the bounds are not counted: bounds ending at x = 4 drop cells 5..7.
    env::Aabb cut = bounds;
    cut.min.x() = 4.0;
    EXPECT_EQ(vertexGain(cells, {5.25, 0.25, 2.25}, 0.0, rays, cut, p).unknown, 0u);
  }
}

TEST(SensorGain, EqualsTheHandCountForTheCameraFacingTheRay) {
  PlannerContext c = testing::mbpContext({-10, -10, 0}, {10, 10, 4});
  c.sensor = env::SensorKind::camera;
  c.camera.hfov_deg = 2.0;  // one ray at (-1 deg, -1 deg): within the cell row over 3 m
  c.camera.vfov_deg = 2.0;
  const MbpParams p = oneRayParams();
  const GainRays rays = gainRays(c, p);
  ASSERT_EQ(rays.directions.size(), 1u);
  const LineMap m(false);
  LocalCells cells;
  cells.reset(m.map, c.map_bounds, 0.5);
  // Facing -x (yaw pi) it sees the line; facing +x it sees only unknown cells 10..15 but 10.
  const VertexGain back =
      vertexGain(cells, {5.25, 0.25, 2.25}, std::numbers::pi, rays, c.map_bounds, p);
  EXPECT_EQ(back.free, 3u);
  EXPECT_EQ(back.unknown, 3u);
  EXPECT_DOUBLE_EQ(back.gain, 153.0);
  const VertexGain ahead = vertexGain(cells, {5.25, 0.25, 2.25}, 0.0, rays, c.map_bounds, p);
  EXPECT_EQ(ahead.free, 1u);
  EXPECT_EQ(ahead.unknown, 5u);
}

TEST(SensorGain, IsHigherTowardUnknownSpace) {
  const testing::MbpHall hall(-1.0, 12.0);  // x > 12 unknown
  LocalCells cells;
  cells.reset(hall.map, hall.context.map_bounds, 0.5);
  const GainRays rays = gainRays(hall.context, MbpParams{});
  const double near_unknown =
      vertexGain(cells, {10.25, 4.25, 2.25}, 0.0, rays, hall.context.map_bounds, MbpParams{}).gain;
  const double far =
      vertexGain(cells, {2.25, 4.25, 2.25}, 0.0, rays, hall.context.map_bounds, MbpParams{}).gain;
  EXPECT_GT(near_unknown, far);
}

}  // namespace
}  // namespace peacock::planners
