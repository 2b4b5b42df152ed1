#include "env/sensors/depth_camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

Shape box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  Shape s;
  s.model = "m";
  s.type = ShapeType::box;
  s.pose = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  s.box_size = size;
  return s;
}

// A wall whose face is the plane x = face_x, 200 m wide and tall.
World wallWorld(double face_x) {
  World w;
  w.shapes.push_back(box({face_x + 0.5, 0, 0}, {1, 200, 200}));
  return w;
}

Eigen::Matrix3d yaw(double rad) {
  return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

DepthCameraParams smallParams() {
  DepthCameraParams p;
  p.pixel_stride = 4;  // 160 x 120
  return p;
}

TEST(DepthCamera, DefaultsAreTable2) {
  const DepthCameraParams p;
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  EXPECT_EQ(p.hfov_deg, 60.0);
  EXPECT_EQ(p.vfov_deg, 45.0);
  EXPECT_EQ(p.min_range, 0.11);
  EXPECT_EQ(p.max_range, 15.0);
  EXPECT_EQ(p.imageWidth(), 640 / p.pixel_stride);
  EXPECT_NO_THROW(p.validate());
}

TEST(DepthCamera, PixelDirectionsFollowThePinholeModel) {
  const EmbreeScene scene(World{});
  DepthCameraParams p;
  p.pixel_stride = 1;
  const DepthCamera camera(p, scene);
  // Top-left pixel centre (0.5, 0.5) of 640 x 480: left and up of the axis.
  const Eigen::Vector3d d = camera.pixelDirection(0, 0);
  const double t30 = std::tan(std::numbers::pi / 6);
  const double t225 = std::tan(std::numbers::pi / 8);
  EXPECT_DOUBLE_EQ(d.x(), 1.0);
  EXPECT_NEAR(d.y(), (319.5 / 320.0) * t30, 1e-15);   // left is +y
  EXPECT_NEAR(d.z(), (239.5 / 240.0) * t225, 1e-15);  // up is +z
  const Eigen::Vector3d e = camera.pixelDirection(479, 639);
  EXPECT_NEAR(e.y(), -(319.5 / 320.0) * t30, 1e-15);
  EXPECT_NEAR(e.z(), -(239.5 / 240.0) * t225, 1e-15);
  // Stride 4 samples the centres of 4x4 blocks: pixel (0, 0) is at sensor (2, 2).
  p.pixel_stride = 4;
  const DepthCamera coarse(p, scene);
  EXPECT_NEAR(coarse.pixelDirection(0, 0).y(), (318.0 / 320.0) * t30, 1e-15);
  EXPECT_NEAR(coarse.pixelDirection(0, 0).z(), (238.0 / 240.0) * t225, 1e-15);
}

TEST(DepthCamera, DepthIsZDepthToAWall) {
  const EmbreeScene scene(wallWorld(9.5));
  DepthCamera camera(smallParams(), scene);
  const Eigen::Vector3d position(0.0, 0.0, 2.0);
  const DepthFrame frame = camera.capture(position, Eigen::Matrix3d::Identity());
  ASSERT_EQ(frame.width, 160);
  ASSERT_EQ(frame.height, 120);
  // A wall perpendicular to the optical axis has the same z-depth in every pixel, even in the
  // corners where the Euclidean distance is 9.5 * |d| = 11.4 m.
  for (int r = 0; r < frame.height; ++r) {
    for (int c = 0; c < frame.width; ++c) ASSERT_NEAR(frame.at(r, c), 9.5, 1e-3) << r << "," << c;
  }
  EXPECT_EQ(frame.scan.hits.size(), 160u * 120u);
  EXPECT_TRUE(frame.scan.free_ray_ends.empty());
  EXPECT_EQ(frame.scan.origin, position);
  for (const auto& hit : frame.scan.hits) ASSERT_NEAR(hit.x(), 9.5, 1e-3);
}

TEST(DepthCamera, RangeModelDecidesWhetherAWallWithinDepthRangeIsMapped) {
  // A wall 14 m ahead: every pixel's z-depth is within the 15 m range, but corner rays are
  // up to 17.2 m long. By Euclidean range most hits only clear their ray; by depth, each marks
  // its cell occupied.
  const EmbreeScene scene(wallWorld(14.0));
  DepthCamera camera(smallParams(), scene);
  const DepthFrame frame = camera.capture({0.1, 0.1, 2.1}, Eigen::Matrix3d::Identity());
  ASSERT_EQ(frame.scan.hits.size(), 160u * 120u);
  const DepthFrame turned = camera.capture({0.1, 0.1, 2.1}, yaw(0.3));
  EXPECT_NEAR((turned.scan.axis - yaw(0.3) * Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  const auto occupied = [&](RangeModel model) {
    MapParams params;
    params.range_model = model;
    OccupancyMap map(params);
    map.insert(frame.scan);
    int n = 0;
    for (const Eigen::Vector3d& p : frame.scan.hits) n += map.state(p, 16) == CellState::occupied;
    return n;
  };
  EXPECT_LT(occupied(RangeModel::euclidean), static_cast<int>(frame.scan.hits.size()) / 2);
  EXPECT_EQ(occupied(RangeModel::depth), static_cast<int>(frame.scan.hits.size()));
}

TEST(DepthCamera, OffCentrePixelsOfAYawedCamera) {
  // Yawed 20 deg to the left, the wall is oblique: pixel (r, c) with world direction
  // w = R d (d.x = 1) meets x = 9.5 at t = 9.5 / w.x, and t is its z-depth.
  const EmbreeScene scene(wallWorld(9.5));
  DepthCamera camera(smallParams(), scene);
  const Eigen::Matrix3d rot = yaw(20.0 * std::numbers::pi / 180.0);
  const Eigen::Vector3d position(0.0, 1.0, 2.0);
  const DepthFrame frame = camera.capture(position, rot);
  double worst = 0.0;
  for (int r = 0; r < frame.height; ++r) {
    for (int c = 0; c < frame.width; ++c) {
      const Eigen::Vector3d w = rot * camera.pixelDirection(r, c);
      const double expected = 9.5 / w.x();
      worst = std::max(worst, std::abs(static_cast<double>(frame.at(r, c)) - expected));
    }
  }
  EXPECT_LT(worst, 1e-3);
  // Far right column looks more to the right (less yaw): nearer than the left column.
  EXPECT_LT(frame.at(60, 159), frame.at(60, 0));
}

TEST(DepthCamera, ImageOrientation) {
  // A small box up and to the left of the axis appears in the top-left quadrant.
  World w;
  w.shapes.push_back(box({5, 1.0, 1.0}, {0.2, 1.0, 1.0}));
  const EmbreeScene scene(w);
  DepthCamera camera(smallParams(), scene);
  const DepthFrame frame = camera.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  int top_left = 0;
  int others = 0;
  for (int r = 0; r < frame.height; ++r) {
    for (int c = 0; c < frame.width; ++c) {
      if (std::isnan(frame.at(r, c))) continue;
      (r < frame.height / 2 && c < frame.width / 2) ? ++top_left : ++others;
    }
  }
  EXPECT_GT(top_left, 50);
  EXPECT_EQ(others, 0);
}

TEST(DepthCamera, NoHitRaysBecomeFreeRayEndsBeyondMaxRange) {
  // Wall at 20 m: beyond the 15 m range, like empty space.
  for (const double face : {20.0, 1000.0}) {
    const EmbreeScene scene(wallWorld(face));
    DepthCamera camera(smallParams(), scene);
    const Eigen::Vector3d position(1.0, 2.0, 3.0);
    const DepthFrame frame = camera.capture(position, yaw(0.3));
    EXPECT_TRUE(frame.scan.hits.empty());
    ASSERT_EQ(frame.scan.free_ray_ends.size(), 160u * 120u);
    for (const float d : frame.depth) ASSERT_TRUE(std::isnan(d));
    for (const auto& end : frame.scan.free_ray_ends) {
      ASSERT_NEAR((end - position).norm(), 15.0 + 1.0, 1e-9);  // max_range + free_ray_margin
    }
  }
}

TEST(DepthCamera, WallJustInsideAndOutsideMaxRange) {
  // Centre pixels see the wall at 14.9 m z-depth; the same wall at 15.1 m is out of range.
  for (const double face : {14.9, 15.1}) {
    const EmbreeScene scene(wallWorld(face));
    DepthCamera camera(smallParams(), scene);
    const DepthFrame frame = camera.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    if (face < 15.0) {
      EXPECT_NEAR(frame.at(60, 80), face, 1e-3);
      EXPECT_EQ(frame.scan.hits.size(), 160u * 120u);
    } else {
      EXPECT_TRUE(std::isnan(frame.at(60, 80)));
      EXPECT_TRUE(frame.scan.hits.empty());
    }
  }
}

TEST(DepthCamera, HitsCloserThanMinRangeAreDropped) {
  const EmbreeScene scene(wallWorld(0.05));
  DepthCamera camera(smallParams(), scene);
  const DepthFrame frame = camera.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_TRUE(frame.scan.hits.empty());
  EXPECT_TRUE(frame.scan.free_ray_ends.empty());
  for (const float d : frame.depth) ASSERT_TRUE(std::isnan(d));

  // With min_range lowered below the wall the same pixels are hits.
  DepthCameraParams p = smallParams();
  p.min_range = 0.01;
  DepthCamera near_camera(p, scene);
  const DepthFrame near = near_camera.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(near.at(0, 0), 0.05, 1e-4);
  EXPECT_EQ(near.scan.hits.size(), 160u * 120u);
}

TEST(DepthCamera, MountOffsetAndRotation) {
  const EmbreeScene scene(wallWorld(9.5));
  DepthCameraParams p = smallParams();
  p.mount_translation = Eigen::Vector3d(0.2, 0.0, 0.1);
  DepthCamera camera(p, scene);
  // Body yawed 90 deg: body +x is world +y, so the mount offset moves the camera along +y
  // and the camera looks along +y, where there is no wall.
  const DepthFrame side = camera.capture(Eigen::Vector3d::Zero(), yaw(std::numbers::pi / 2));
  EXPECT_TRUE(side.scan.origin.isApprox(Eigen::Vector3d(0.0, 0.2, 0.1)));
  EXPECT_TRUE(side.scan.hits.empty());
  const DepthFrame front = camera.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(front.at(60, 80), 9.3, 1e-3);

  // Camera pitched down 10 deg on the mount (rotation about body +y by +10 deg).
  p.mount_translation.setZero();
  p.mount_rotation =
      Eigen::AngleAxisd(10.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  DepthCamera pitched(p, scene);
  const DepthFrame down = pitched.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const Eigen::Vector3d w = p.mount_rotation * pitched.pixelDirection(60, 80);
  EXPECT_LT(w.z(), 0.0);
  EXPECT_NEAR(down.at(60, 80), 9.5 / w.x(), 1e-3);
}

TEST(DepthCamera, RefusesBadParams) {
  const EmbreeScene scene(World{});
  DepthCameraParams bad;
  bad.rate_hz = -1.0;
  EXPECT_THROW(DepthCamera(bad, scene), InputError);
}

bool sameFrame(const DepthFrame& a, const DepthFrame& b) {
  auto same_points = [](const std::vector<Eigen::Vector3d>& x,
                        const std::vector<Eigen::Vector3d>& y) {
    return x.size() == y.size() &&
           (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return a.width == b.width && a.height == b.height && a.depth.size() == b.depth.size() &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0 &&
         a.scan.origin == b.scan.origin && same_points(a.scan.hits, b.scan.hits) &&
         same_points(a.scan.free_ray_ends, b.scan.free_ray_ends);
}

World clutteredWorld() {
  World w;
  w.shapes.push_back(box({6, 0, 0}, {1, 3, 3}));
  w.shapes.push_back(box({9, -2, 1}, {1, 2, 5}));
  Shape cyl;
  cyl.type = ShapeType::cylinder;
  cyl.pose = Eigen::Translation3d(4, 2, 0) * Eigen::Isometry3d::Identity();
  cyl.radius = 0.5;
  cyl.length = 3.0;
  w.shapes.push_back(cyl);
  return w;
}

TEST(DepthCamera, FramesAreBitIdenticalForIdenticalInputs) {
  const EmbreeScene scene(clutteredWorld());
  DepthCamera a(smallParams(), scene);
  DepthCamera b(smallParams(), scene);
  const Eigen::Vector3d position(0.3, -0.1, 0.5);
  const Eigen::Matrix3d rot = yaw(0.1);
  const DepthFrame fa = a.capture(position, rot);
  DepthFrame fb;
  b.capture(position, rot, fb);
  EXPECT_TRUE(sameFrame(fa, fb));
  EXPECT_FALSE(fa.scan.hits.empty());
  EXPECT_FALSE(fa.scan.free_ray_ends.empty());
  // Reusing the output buffer gives the same frame again.
  b.capture(position, rot, fb);
  EXPECT_TRUE(sameFrame(fa, fb));
  // A different pose gives a different frame.
  b.capture(position, yaw(0.2), fb);
  EXPECT_FALSE(sameFrame(fa, fb));
}

TEST(DepthCamera, NoiseIsSeededAndReproducible) {
  const EmbreeScene scene(wallWorld(9.5));
  DepthCameraParams p = smallParams();
  p.noise_stddev = 0.02;
  p.seed = 42;
  DepthCamera a(p, scene);
  DepthCamera b(p, scene);
  const DepthFrame fa = a.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const DepthFrame fb = b.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_TRUE(sameFrame(fa, fb));
  // The noise has the requested spread around the true 9.5 m.
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const float d : fa.depth) {
    sum += static_cast<double>(d) - 9.5;
    sum_sq += (static_cast<double>(d) - 9.5) * (static_cast<double>(d) - 9.5);
  }
  const double n = static_cast<double>(fa.depth.size());
  EXPECT_NEAR(sum / n, 0.0, 0.001);  // 5 sigma of the mean
  EXPECT_NEAR(std::sqrt(sum_sq / n - (sum / n) * (sum / n)), 0.02, 0.001);
  // The next frame continues the sequence; reseeding restarts it; another seed differs.
  const DepthFrame second = a.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_FALSE(sameFrame(fa, second));
  a.reseed(42);
  EXPECT_TRUE(sameFrame(fa, a.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity())));
  p.seed = 43;
  DepthCamera c(p, scene);
  EXPECT_FALSE(sameFrame(fa, c.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity())));
}

TEST(DepthCamera, FrameFeedsTheOccupancyMap) {
  // End to end: a wall face at 5.1 m makes cell [5, 5.5] occupied, the space in front free, behind
  // unknown.
  const EmbreeScene scene(wallWorld(5.1));
  DepthCamera camera(smallParams(), scene);
  OccupancyMap map{MapParams{}};
  map.insert(camera.capture(Eigen::Vector3d(0.25, 0.25, 0.25), Eigen::Matrix3d::Identity()).scan);
  EXPECT_EQ(map.state(Eigen::Vector3d(5.25, 0.25, 0.25), 16), CellState::occupied);
  EXPECT_EQ(map.state(Eigen::Vector3d(2.25, 0.25, 0.25), 16), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(6.25, 0.25, 0.25), 16), CellState::unknown);
}

}  // namespace
}  // namespace peacock::env

namespace peacock::env {
namespace {

// Stride fidelity on the paper's maze: ~40 poses along the first corridor (y = -37.5, between
// the walls at y = -45 and y = -30), at z = 2 under the high wall w201 at x = -30 and stopping
// short of the low wall w101 at x = 0, with a yaw sweep so the walls are seen obliquely.
double mazeVolume(const EmbreeScene& scene, int stride) {
  DepthCameraParams p;
  p.pixel_stride = stride;
  DepthCamera camera(p, scene);
  OccupancyMap map{MapParams{}};
  DepthFrame frame;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d position(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i), 2.0);
    camera.capture(position, yaw(0.6 * std::sin(0.35 * i)), frame);
    map.insert(frame.scan);
  }
  const Aabb bounds{Eigen::Vector3d(-45, -45, 0), Eigen::Vector3d(45, 45, 8)};
  return map.knownVolume(bounds);
}

TEST(DepthCameraMaze, DefaultStrideMapsWithinOnePercentOfFullResolution) {
  const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  const double full = mazeVolume(scene, 1);
  const double decimated = mazeVolume(scene, DepthCameraParams{}.pixel_stride);
  RecordProperty("full_m3", std::to_string(full));
  RecordProperty("default_stride_m3", std::to_string(decimated));
  EXPECT_GT(full, 1000.0);  // the corridor really was mapped
  EXPECT_LT(std::abs(decimated - full) / full, 0.01) << "full " << full << " vs " << decimated;
}

}  // namespace
}  // namespace peacock::env
