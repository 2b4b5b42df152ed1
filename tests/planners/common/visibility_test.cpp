#include "planners/common/visibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners::common {
namespace {

using testing::handMapParams;
using testing::markFree;
using testing::markOccupied;

env::DepthCameraParams camera(double hfov, double vfov) {
  env::DepthCameraParams c;
  c.hfov_deg = hfov;
  c.vfov_deg = vfov;
  c.min_range = 0.1;
  return c;
}

TEST(Frustum, ContainsPointsAheadWithinTheFieldOfViewAndRange) {
  const Frustum f = Frustum::fromCamera(camera(60.0, 45.0), 5.0);
  const Eigen::Vector3d origin(1.0, 2.0, 3.0);
  EXPECT_TRUE(f.contains(origin, 0.0, origin + Eigen::Vector3d(3.0, 0.0, 0.0)));
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(-3.0, 0.0, 0.0)));  // behind
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(5.1, 0.0, 0.0)));   // too far
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(0.05, 0.0, 0.0)));  // too close
  // Half hfov 30 deg: tan = 0.577 at depth 2 -> 1.155 m sideways.
  EXPECT_TRUE(f.contains(origin, 0.0, origin + Eigen::Vector3d(2.0, 1.1, 0.0)));
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(2.0, 1.2, 0.0)));
  // Half vfov 22.5 deg: tan = 0.414 at depth 2 -> 0.83 m up.
  EXPECT_TRUE(f.contains(origin, 0.0, origin + Eigen::Vector3d(2.0, 0.0, 0.8)));
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(2.0, 0.0, 0.9)));
  // Yaw 90 deg looks along +y.
  EXPECT_TRUE(f.contains(origin, std::numbers::pi / 2, origin + Eigen::Vector3d(0.0, 3.0, 0.0)));
  EXPECT_FALSE(f.contains(origin, std::numbers::pi / 2, origin + Eigen::Vector3d(3.0, 0.0, 0.0)));
}

TEST(Frustum, MountRotationTiltsTheAxisAndBoundsHoldTheFrustum) {
  env::DepthCameraParams c = camera(60.0, 45.0);
  // Pitched down 30 deg about body y (positive pitch about y turns +x towards -z).
  const double pitch = 30.0 * std::numbers::pi / 180.0;
  c.mount_rotation << std::cos(pitch), 0.0, std::sin(pitch), 0.0, 1.0, 0.0, -std::sin(pitch), 0.0,
      std::cos(pitch);
  const Frustum f = Frustum::fromCamera(c, 5.0);
  const Eigen::Vector3d axis(std::cos(pitch), 0.0, -std::sin(pitch));
  EXPECT_TRUE(f.contains(Eigen::Vector3d::Zero(), 0.0, 3.0 * axis));
  EXPECT_FALSE(f.contains(Eigen::Vector3d::Zero(), 0.0, {3.0, 0.0, 1.5}));
  const env::Aabb box = f.bounds(Eigen::Vector3d::Zero(), 0.7);
  for (double x = -5; x <= 5; x += 0.25)
    for (double y = -5; y <= 5; y += 0.25)
      for (double z = -5; z <= 5; z += 0.25)
        if (f.contains(Eigen::Vector3d::Zero(), 0.7, {x, y, z})) {
          ASSERT_TRUE(box.contains({x, y, z})) << x << " " << y << " " << z;
        }
}

TEST(Frustum, RejectsARangeNotBeyondTheMinimum) {
  EXPECT_THROW(Frustum::fromCamera(camera(60, 45), 0.05), std::invalid_argument);
  EXPECT_THROW(Frustum::fromCamera(camera(60, 45), std::nan("")), std::invalid_argument);
}

TEST(Frustum, TheLidarSeesEveryAzimuthWithinItsBeamsElevationsAndRange) {
  env::LidarParams lidar;  // VLP-16: -15 .. +15 deg, 0.4 .. 20 m
  const Frustum f = Frustum::fromLidar(lidar, 10.0);
  const Eigen::Vector3d origin(1.0, 2.0, 3.0);
  for (const double yaw : {0.0, 1.0, -2.5}) {
    for (double azimuth = -3.1; azimuth < 3.2; azimuth += 0.5) {
      const Eigen::Vector3d level(std::cos(azimuth), std::sin(azimuth), 0.0);
      EXPECT_TRUE(f.contains(origin, yaw, origin + 5.0 * level));    // behind the body too
      EXPECT_FALSE(f.contains(origin, yaw, origin + 10.5 * level));  // beyond the range
      EXPECT_FALSE(f.contains(origin, yaw, origin + 0.3 * level));   // inside min_range
      // tan 15 deg = 0.268: at 4 m out, 1.0 m up is inside, 1.2 m is above the top beam.
      EXPECT_TRUE(f.contains(origin, yaw, origin + 4.0 * level + Eigen::Vector3d(0, 0, 1.0)));
      EXPECT_FALSE(f.contains(origin, yaw, origin + 4.0 * level + Eigen::Vector3d(0, 0, 1.2)));
      EXPECT_FALSE(f.contains(origin, yaw, origin + 4.0 * level - Eigen::Vector3d(0, 0, 1.2)));
    }
  }
  EXPECT_FALSE(f.contains(origin, 0.0, origin + Eigen::Vector3d(0.0, 0.0, 2.0)));  // overhead
  const env::Aabb box = f.bounds(origin, 0.3);
  for (double x = -11; x <= 11; x += 0.5)
    for (double y = -11; y <= 11; y += 0.5)
      for (double z = -11; z <= 11; z += 0.25)
        if (f.contains(origin, 0.3, origin + Eigen::Vector3d(x, y, z))) {
          ASSERT_TRUE(box.contains(origin + Eigen::Vector3d(x, y, z))) << x << " " << y << " " << z;
        }
  EXPECT_NEAR(box.max.z() - origin.z(), 10.0 * std::sin(15.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_THROW(Frustum::fromLidar(lidar, 0.3), std::invalid_argument);
}

TEST(Frustum, FromSensorFollowsTheScenariosSensorAndSensorRangeItsMaxRange) {
  PlannerContext context;
  context.camera = camera(60.0, 45.0);
  context.camera.max_range = 5.0;
  context.lidar.max_range = 20.0;
  const Eigen::Vector3d behind(-3.0, 0.0, 0.0);
  context.sensor = env::SensorKind::camera;
  EXPECT_FALSE(Frustum::fromSensor(context, 5.0).panoramic);
  EXPECT_FALSE(Frustum::fromSensor(context, 5.0).contains(Eigen::Vector3d::Zero(), 0.0, behind));
  EXPECT_EQ(sensorRange(context), 5.0);
  context.sensor = env::SensorKind::lidar;
  EXPECT_TRUE(Frustum::fromSensor(context, 5.0).panoramic);
  EXPECT_TRUE(Frustum::fromSensor(context, 5.0).contains(Eigen::Vector3d::Zero(), 0.0, behind));
  EXPECT_EQ(sensorRange(context), 20.0);
}

TEST(LineOfSight, AnOccupiedCellBetweenBlocksUnknownAndTheTargetDoNot) {
  env::OccupancyMap map(handMapParams());
  markOccupied(map, {2.25, 0.25, 0.25});
  const Eigen::Vector3d from(0.25, 0.25, 0.25);
  EXPECT_FALSE(lineOfSight(map, from, {4.25, 0.25, 0.25}));
  EXPECT_TRUE(lineOfSight(map, from, {2.25, 0.25, 0.25}));  // the target itself may be occupied
  EXPECT_TRUE(lineOfSight(map, from, {4.25, 2.25, 0.25}));  // around it, through unknown
  EXPECT_FALSE(lineOfSight(map, {4.1, 0.3, 0.2}, {0.4, 0.1, 0.3}));  // the other way
  std::uint64_t lookups = 0;
  EXPECT_TRUE(lineOfSight(map, from, {1.75, 0.25, 0.25}, &lookups));
  EXPECT_EQ(lookups, 3u);  // cells 0.25, 0.75, 1.25 before the target cell 1.75
}

TEST(LineOfSight, UnknownCellsBlockOnlyWhenAskedTo) {
  env::OccupancyMap map(handMapParams());
  // Free along y = 0.25 from x = 0 to 3, except an unknown gap at x = 1.25; the target cell at
  // x = 2.75 is unknown itself.
  for (double x : {0.25, 0.75, 1.75, 2.25}) markFree(map, {x, 0.25, 0.25});
  const Eigen::Vector3d from(0.25, 0.25, 0.25);
  EXPECT_TRUE(lineOfSight(map, from, {2.75, 0.25, 0.25}, UnknownCells::transparent));
  EXPECT_TRUE(lineOfSight(map, from, {2.75, 0.25, 0.25}));  // the default: NBVP's
  EXPECT_FALSE(lineOfSight(map, from, {2.75, 0.25, 0.25}, UnknownCells::blocking));
  // Up to the gap (the unknown target cell itself does not block), and after filling it.
  EXPECT_TRUE(lineOfSight(map, from, {1.25, 0.25, 0.25}, UnknownCells::blocking));
  markFree(map, {1.25, 0.25, 0.25});
  std::uint64_t lookups = 0;
  EXPECT_TRUE(lineOfSight(map, from, {2.75, 0.25, 0.25}, UnknownCells::blocking, &lookups));
  EXPECT_EQ(lookups, 5u);
  // Occupied still blocks.
  markOccupied(map, {1.75, 0.25, 0.25});
  EXPECT_FALSE(lineOfSight(map, from, {2.75, 0.25, 0.25}, UnknownCells::blocking));
}

// The hand-built scene: the camera at (0.25, 0.25, 0.25) looks along +x; inside the bounds
// everything is free except an unknown block of two cells in view, an occupied wall at x = 3.25
// and one unknown cell behind it.
struct Scene {
  env::OccupancyMap map{handMapParams()};
  env::Aabb bounds{Eigen::Vector3d(0.5, -1.0, -1.0), Eigen::Vector3d(4.5, 1.5, 1.5)};
  Eigen::Vector3d position{0.25, 0.25, 0.25};

  Scene() {
    for (double x = 0.75; x < 4.5; x += 0.5)
      for (double y = -0.75; y < 1.5; y += 0.5)
        for (double z = -0.75; z < 1.5; z += 0.5) {
          const bool block_in_view = x == 2.25 && z == 0.25 && (y == 0.25 || y == 0.75);
          const bool block_behind = x == 4.25 && y == 0.25 && z == 0.25;
          if (x == 3.25) {
            markOccupied(map, {x, y, z});
          } else if (!block_in_view && !block_behind) {
            markFree(map, {x, y, z});
          }
        }
  }
};

TEST(VisibilityGain, CountsTheUnknownCellsInViewAndNotThoseBehindAWall) {
  const Scene scene;
  const Frustum f = Frustum::fromCamera(camera(90.0, 90.0), 6.0);
  ASSERT_TRUE(f.contains(scene.position, 0.0, {4.25, 0.25, 0.25}));  // in the frustum, blocked
  const GainResult r = visibilityGain(scene.map, scene.position, 0.0, f, scene.bounds, {});
  EXPECT_EQ(r.unknown_cells, 2u);
  EXPECT_DOUBLE_EQ(r.gain, 2 * 0.125);
  EXPECT_EQ(r.rays_cast, 3u);  // the three unknown cells in the frustum
  EXPECT_GT(r.cells_visited, 3u);
  EXPECT_GT(r.map_lookups, r.cells_visited);
  // Weights scale per kind: occupied cells in view are the wall cells in the frustum.
  GainWeights weights;
  weights.unknown = 2.0;
  weights.occupied = 1.0;
  const GainResult w = visibilityGain(scene.map, scene.position, 0.0, f, scene.bounds, weights);
  EXPECT_EQ(w.unknown_cells, 2u);
  EXPECT_GT(w.occupied_cells, 0u);
  EXPECT_DOUBLE_EQ(w.gain, (2.0 * 2 + 1.0 * static_cast<double>(w.occupied_cells)) * 0.125);
  // Looking away sees none of it.
  EXPECT_EQ(visibilityGain(scene.map, scene.position, std::numbers::pi, f, scene.bounds, {}).gain,
            0.0);
}

TEST(VisibilityGain, TheGainRangeAndTheBoundsLimitTheCount) {
  const Scene scene;
  // Range 1.9 m: the block's nearer cell centre (2.25, 0.25) is 2.0 m away.
  EXPECT_EQ(visibilityGain(scene.map, scene.position, 0.0, Frustum::fromCamera(camera(90, 90), 1.9),
                           scene.bounds, {})
                .gain,
            0.0);
  env::Aabb narrow = scene.bounds;
  narrow.max.y() = 0.5;  // keeps (2.25, 0.25) only
  EXPECT_DOUBLE_EQ(visibilityGain(scene.map, scene.position, 0.0,
                                  Frustum::fromCamera(camera(90, 90), 6.0), narrow, {})
                       .gain,
                   0.125);
}

}  // namespace
}  // namespace peacock::planners::common
