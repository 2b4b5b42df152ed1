#include "env/sensors/lidar.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/sensor_params/sensor_kind.hpp"

namespace peacock::env {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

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

TEST(Lidar, DefaultsAreAVlp16WithMbpRange) {
  const LidarParams p;
  EXPECT_EQ(p.beams, 16);
  EXPECT_EQ(p.columns(), 1800);
  EXPECT_EQ(p.rayCount(), 16 * 1800);
  EXPECT_EQ(p.max_range, 20.0);
  EXPECT_EQ(p.rate_hz, 10.0);
  EXPECT_NO_THROW(p.validate());
  EXPECT_STREQ(toString(SensorKind::lidar), "lidar");
  EXPECT_STREQ(toString(SensorKind::camera), "camera");
}

TEST(Lidar, BeamPatternIsEvenInElevationAndAzimuth) {
  const EmbreeScene scene(World{});
  LidarParams p;
  p.azimuth_step_deg = 1.0;
  const Lidar lidar(p, scene);
  EXPECT_EQ(p.columns(), 360);
  EXPECT_NEAR(p.beamElevation(0), -15.0 * kDeg, 1e-12);
  EXPECT_NEAR(p.beamElevation(15), 15.0 * kDeg, 1e-12);
  EXPECT_NEAR(p.beamElevation(1) - p.beamElevation(0), 2.0 * kDeg, 1e-12);  // 30 deg / 15
  EXPECT_NEAR(p.columnAzimuth(90), 90.0 * kDeg, 1e-12);
  for (int b = 0; b < p.beams; ++b) {
    for (int c = 0; c < p.columns(); c += 37) {
      const Eigen::Vector3d d = lidar.rayDirection(b, c);
      EXPECT_NEAR(d.norm(), 1.0, 1e-12);
      EXPECT_NEAR(std::asin(d.z()), p.beamElevation(b), 1e-9);
      if (std::abs(d.z()) < 0.999) {
        double az = std::atan2(d.y(), d.x());
        if (az < 0.0) az += 2.0 * std::numbers::pi;
        EXPECT_NEAR(az, p.columnAzimuth(c), 1e-9);
      }
    }
  }
}

TEST(Lidar, EmptyWorldGivesOneFreeRayPerBeamAtRangePlusMargin) {
  const EmbreeScene scene(World{});
  LidarParams p;
  p.azimuth_step_deg = 2.0;
  const Lidar lidar(p, scene);
  const Eigen::Vector3d origin(1, 2, 3);
  const ScanFrame frame = lidar.capture(origin, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(frame.hits.empty());
  ASSERT_EQ(frame.free_ray_ends.size(), static_cast<std::size_t>(16 * 180));
  for (const Eigen::Vector3d& e : frame.free_ray_ends) EXPECT_NEAR((e - origin).norm(), 21.0, 1e-5);
}

TEST(Lidar, ForwardBeamsHitAWallAtTheRightDistance) {
  const EmbreeScene scene(wallWorld(9.5));
  LidarParams p;
  p.azimuth_step_deg = 1.0;
  const Lidar lidar(p, scene);
  const ScanFrame frame = lidar.capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  // Column 0 looks along +x: range = 9.5 / cos(elevation) (<= 9.84 m, all within 20 m).
  for (int b = 0; b < p.beams; ++b) {
    const float r = lidar.ranges()[static_cast<std::size_t>(b * p.columns())];
    EXPECT_NEAR(r, 9.5 / std::cos(p.beamElevation(b)), 1e-4) << "beam " << b;
  }
  // Column 60 (azimuth 60 deg), the level-most beam (-1 deg): 9.5 / (cos 1 cos 60) = 19.0 m.
  const float r60 = lidar.ranges()[static_cast<std::size_t>(7 * p.columns() + 60)];
  EXPECT_NEAR(r60, 9.5 / (std::cos(1.0 * kDeg) * std::cos(60.0 * kDeg)), 1e-4);
  // Beyond 20 m (azimuth 70 deg: 27.8 m) and backwards: no return.
  EXPECT_TRUE(std::isinf(lidar.ranges()[static_cast<std::size_t>(7 * p.columns() + 70)]));
  EXPECT_TRUE(std::isinf(lidar.ranges()[static_cast<std::size_t>(7 * p.columns() + 180)]));
  for (const Eigen::Vector3d& h : frame.hits) EXPECT_NEAR(h.x(), 9.5, 1e-4);
  EXPECT_EQ(frame.hits.size() + frame.free_ray_ends.size(), static_cast<std::size_t>(p.rayCount()));
}

TEST(Lidar, YawRotatesTheScanAndTheMountOffsetMovesIt) {
  const EmbreeScene scene(wallWorld(9.5));
  LidarParams p;
  p.azimuth_step_deg = 1.0;
  p.mount_translation = Eigen::Vector3d(0.5, 0, 0);
  const Lidar lidar(p, scene);
  // Body yawed +90 deg: body +x is world +y, the sensor sits at world (0, 0.5, 0), and column 270
  // (body -y) looks along world +x.
  const Eigen::Matrix3d yaw90 =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const ScanFrame frame = lidar.capture(Eigen::Vector3d::Zero(), yaw90);
  EXPECT_NEAR(frame.origin.y(), 0.5, 1e-12);
  const float r = lidar.ranges()[static_cast<std::size_t>(7 * p.columns() + 270)];
  EXPECT_NEAR(r, 9.5 / std::cos(p.beamElevation(7)), 1e-4);
}

TEST(Lidar, ReturnsOutsideMinAndMaxRangeAreNotHits) {
  LidarParams p;
  p.azimuth_step_deg = 90.0;
  p.beams = 1;
  p.min_elevation_deg = p.max_elevation_deg = 0.0;
  {
    const EmbreeScene scene(wallWorld(0.3));  // closer than min_range 0.4: dropped entirely
    const ScanFrame f =
        Lidar(p, scene).capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    EXPECT_TRUE(f.hits.empty());
    EXPECT_EQ(f.free_ray_ends.size(), 3u);  // the other three azimuths see nothing
  }
  {
    const EmbreeScene scene(wallWorld(20.5));  // beyond 20 m: a free ray
    const ScanFrame f =
        Lidar(p, scene).capture(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    EXPECT_TRUE(f.hits.empty());
    EXPECT_EQ(f.free_ray_ends.size(), 4u);
  }
}

TEST(Lidar, ScansAreBitIdenticalForIdenticalInputs) {
  const EmbreeScene scene(wallWorld(7.3));
  const Lidar a(LidarParams{}, scene);
  const Lidar b(LidarParams{}, scene);
  const Eigen::Vector3d pos(0.1, -0.2, 1.7);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const ScanFrame fa = a.capture(pos, rot);
  const ScanFrame fb = b.capture(pos, rot);
  ASSERT_EQ(fa.hits.size(), fb.hits.size());
  ASSERT_EQ(fa.free_ray_ends.size(), fb.free_ray_ends.size());
  for (std::size_t i = 0; i < fa.hits.size(); ++i) EXPECT_EQ(fa.hits[i], fb.hits[i]);
  for (std::size_t i = 0; i < fa.free_ray_ends.size(); ++i)
    EXPECT_EQ(fa.free_ray_ends[i], fb.free_ray_ends[i]);
}

TEST(Lidar, MapsAHandBuiltRoom) {
  // A room with inner faces at x, y = +-5.2 (off the 0.5 m cell boundaries), walls 2 m tall,
  // no roof; the LiDAR at the centre, 1.25 m up. The level beams mark every wall occupied, the
  // room between is free, behind the walls stays unknown, and the beams above 7.8 deg pass
  // over the walls and clear the space beyond at their height.
  World w;
  w.shapes.push_back(box({5.7, 0, 1}, {1, 12.4, 2}));
  w.shapes.push_back(box({-5.7, 0, 1}, {1, 12.4, 2}));
  w.shapes.push_back(box({0, 5.7, 1}, {12.4, 1, 2}));
  w.shapes.push_back(box({0, -5.7, 1}, {12.4, 1, 2}));
  const EmbreeScene scene(w);
  LidarParams p;
  p.azimuth_step_deg = 1.0;
  const Lidar lidar(p, scene);
  MapParams mp;
  mp.max_range = 20.0;
  OccupancyMap map(mp);
  const Eigen::Vector3d origin(0.25, 0.25, 1.25);
  map.insert(lidar.capture(origin, Eigen::Matrix3d::Identity()));
  for (const Eigen::Vector3d& wall :
       {Eigen::Vector3d(5.25, 0.25, 1.25), Eigen::Vector3d(-5.25, 0.25, 1.25),
        Eigen::Vector3d(0.25, 5.25, 1.25), Eigen::Vector3d(0.25, -5.25, 1.25)}) {
    EXPECT_EQ(map.state(wall), CellState::occupied) << wall.transpose();
    EXPECT_EQ(map.state(0.5 * (wall + origin)), CellState::free) << wall.transpose();
    EXPECT_EQ(map.state(wall + (wall - origin).normalized()), CellState::unknown)
        << wall.transpose();
  }
  // The top beam (+15 deg) westward is at z 6.14..6.27 over x in [-18.5, -18] (19.2 m away).
  EXPECT_EQ(map.state(Eigen::Vector3d(-18.25, 0.25, 6.25)), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(0.25, 0.25, 7.25)), CellState::unknown);  // above the FoV
}

}  // namespace
}  // namespace peacock::env
