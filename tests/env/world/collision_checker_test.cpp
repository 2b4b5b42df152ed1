#include "env/world/collision_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

constexpr double kEps = 1e-6;

Shape box(const std::string& model, const Eigen::Vector3d& size, const Eigen::Vector3d& at,
          double yaw = 0.0) {
  Shape s;
  s.model = model;
  s.type = ShapeType::box;
  s.box_size = size;
  s.pose = Eigen::Translation3d(at) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return s;
}

Shape cylinder(const std::string& model, double radius, double length, const Eigen::Vector3d& at) {
  Shape s;
  s.model = model;
  s.type = ShapeType::cylinder;
  s.radius = radius;
  s.length = length;
  s.pose = Eigen::Translation3d(at) * Eigen::Isometry3d::Identity();
  return s;
}

Shape sphere(const std::string& model, double radius, const Eigen::Vector3d& at) {
  Shape s;
  s.model = model;
  s.type = ShapeType::sphere;
  s.radius = radius;
  s.pose = Eigen::Translation3d(at) * Eigen::Isometry3d::Identity();
  return s;
}

Shape plane(const std::string& model, const Eigen::Isometry3d& pose, const Eigen::Vector3d& n) {
  Shape s;
  s.model = model;
  s.type = ShapeType::plane;
  s.pose = pose;
  s.plane_normal = n;
  return s;
}

// One of each primitive, far apart: a 2 m cube at the origin, a 4 x 1 x 1 bar turned 90 deg
// at (10,0,0), a cylinder r=1 h=2 at (0,10,0), a sphere r=1 at (0,-10,0).
World primitives() {
  World w;
  w.shapes = {box("cube", {2, 2, 2}, {0, 0, 0}),
              box("bar", {4, 1, 1}, {10, 0, 0}, std::numbers::pi / 2),
              cylinder("post", 1.0, 2.0, {0, 10, 0}), sphere("ball", 1.0, {0, -10, 0})};
  return w;
}

bool hits(const CollisionChecker& checker, const Eigen::Vector3d& c, double r) {
  return checker.sphereCollides(c, r).has_value();
}

TEST(CollisionChecker, BoxFaceTouchingAndClear) {
  const CollisionChecker checker(primitives());
  EXPECT_EQ(checker.shapeCount(), 4u);
  // Face at x = 1: a 0.5 sphere at x = 1.5 touches it.
  EXPECT_TRUE(hits(checker, {1.5 - kEps, 0.2, -0.3}, 0.5));
  EXPECT_FALSE(hits(checker, {1.5 + kEps, 0.2, -0.3}, 0.5));
  // Towards the edge at (1,1,z): distance sqrt(0.3^2 + 0.3^2) = 0.424264.
  EXPECT_TRUE(hits(checker, {1.3, 1.3, 0}, 0.4243));
  EXPECT_FALSE(hits(checker, {1.3, 1.3, 0}, 0.4242));
  // Inside counts.
  EXPECT_TRUE(hits(checker, {0, 0, 0}, 0.01));
}

TEST(CollisionChecker, RotatedBox) {
  const CollisionChecker checker(primitives());
  // The bar spans y in [-2, 2], x in [9.5, 10.5] after its quarter turn.
  const auto hit = checker.sphereCollides({10, 2.3, 0}, 0.35);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->model, "bar");
  EXPECT_EQ(hit->shape_index, 1u);
  // Unrotated it would reach x = 12; turned, x = 11 is 0.5 away from its face.
  EXPECT_FALSE(hits(checker, {11.0, 0, 0}, 0.49));
  EXPECT_TRUE(hits(checker, {11.0, 0, 0}, 0.51));
}

TEST(CollisionChecker, Cylinder) {
  const CollisionChecker checker(primitives());
  // Side: axis at (0,10), radius 1 -> 0.5 away from (0,11.5).
  EXPECT_FALSE(hits(checker, {0, 11.5, 0}, 0.49));
  const auto side = checker.sphereCollides({0, 11.5, 0}, 0.51);
  ASSERT_TRUE(side);
  EXPECT_EQ(side->model, "post");
  // Cap at z = 1: 0.4 above it.
  EXPECT_FALSE(hits(checker, {0.2, 10, 1.4}, 0.39));
  EXPECT_TRUE(hits(checker, {0.2, 10, 1.4}, 0.41));
  // Rim: (0, 11.3, 1.3) is sqrt(0.18) = 0.424264 from the rim circle.
  EXPECT_FALSE(hits(checker, {0, 11.3, 1.3}, 0.4242));
  EXPECT_TRUE(hits(checker, {0, 11.3, 1.3}, 0.4243));
  // A box of the cylinder's bounds would be hit here; the round cylinder is not.
  EXPECT_FALSE(hits(checker, {0.9, 10.9, 0}, 0.2));  // 0.2728 from the surface
}

TEST(CollisionChecker, Sphere) {
  const CollisionChecker checker(primitives());
  // Centres 1.5 apart, radii 1 + r.
  EXPECT_FALSE(hits(checker, {0, -8.5, 0}, 0.5 - kEps));
  const auto hit = checker.sphereCollides({0, -8.5, 0}, 0.5 + kEps);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->model, "ball");
  EXPECT_EQ(hit->shape_index, 3u);
  // Diagonal: (0.6, -9.2, 0.6) is sqrt(0.36+0.64+0.36) = 1.16619 from the centre.
  EXPECT_FALSE(hits(checker, {0.6, -9.2, 0.6}, 0.166));
  EXPECT_TRUE(hits(checker, {0.6, -9.2, 0.6}, 0.167));
}

TEST(CollisionChecker, PlaneIsAHalfspace) {
  World w;
  // A plane through (0,0,1) turned 90 deg about x: its normal (0,0,1) becomes (0,-1,0) and
  // the solid side (behind the normal) is y >= 0.
  const Eigen::Isometry3d pose = Eigen::Translation3d(0, 0, 1) *
                                 Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  w.shapes = {plane("wall", pose, {0, 0, 1})};
  const CollisionChecker checker(w);
  EXPECT_FALSE(hits(checker, {5, -0.36, -3}, 0.35));
  EXPECT_TRUE(hits(checker, {5, -0.34, -3}, 0.35));
  EXPECT_TRUE(hits(checker, {5, 20, 7}, 0.35));  // deep in the solid side
  EXPECT_NEAR(checker.distanceToNearest({5, -2, 0}, 0.5), 1.5, 1e-12);
}

TEST(CollisionChecker, ReportsLowestIndexWhenSeveralAreHit) {
  World w;
  w.shapes = {box("first", {1, 1, 1}, {0, 0, 0}), box("second", {1, 1, 1}, {1, 0, 0}),
              box("third", {1, 1, 1}, {2, 0, 0})};
  // Centre at x=1.5 with r=0.6 touches the second and third only.
  const auto a = CollisionChecker(w).sphereCollides({1.5, 0, 0}, 0.6);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->shape_index, 1u);
  EXPECT_EQ(a->model, "second");
  // Reversed order in the world: the third box (now index 0) wins.
  std::swap(w.shapes[0], w.shapes[2]);
  const auto b = CollisionChecker(w).sphereCollides({1.5, 0, 0}, 0.6);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->shape_index, 0u);
  EXPECT_EQ(b->model, "third");
}

TEST(CollisionChecker, DistanceToNearest) {
  const CollisionChecker checker(primitives());
  // Cube face at x = 1: a 0.5 sphere at x = 2.5 has clearance 1.0; the cylinder and sphere
  // are 10 m away.
  EXPECT_NEAR(checker.distanceToNearest({2.5, 0, 0}, 0.5), 1.0, 1e-9);
  // Nearest is the ball: |(0,-7,0) - (0,-10,0)| - 1 - 0.25.
  EXPECT_NEAR(checker.distanceToNearest({0, -7, 0}, 0.25), 1.75, 1e-9);
  EXPECT_EQ(checker.distanceToNearest({0, 0, 0}, 0.5), 0.0);
  EXPECT_EQ(CollisionChecker(World{}).distanceToNearest({0, 0, 0}, 0.5),
            std::numeric_limits<double>::infinity());
}

TEST(CollisionChecker, EmptyWorldNeverCollides) {
  const CollisionChecker checker(World{});
  EXPECT_FALSE(hits(checker, {0, 0, 0}, 100.0));
}

TEST(CollisionChecker, RejectsNonPositiveRadius) {
  const CollisionChecker checker(primitives());
  EXPECT_THROW(checker.sphereCollides({0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(checker.sphereCollides({0, 0, 0}, std::nan("")), std::invalid_argument);
}

TEST(CollisionCheckerMaze, HitsWallsAndGroundMissesExitAndCorridors) {
  const World maze = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world", {});
  const CollisionChecker checker(maze);
  constexpr double r = 0.35;
  // Above the take-off pad, well clear.
  EXPECT_FALSE(hits(checker, {-37.5, -37.5, 1.0}, r));
  // The outer wall at x = +45 (w7, y in [-45, -15]) and its gap, the exit.
  const auto wall = checker.sphereCollides({45, -20, 4}, r);
  ASSERT_TRUE(wall);
  EXPECT_EQ(wall->model, "easy_maze_3d::w7");
  EXPECT_FALSE(hits(checker, {45, 0, 4}, r));
  // Low wall w101 (x = 0, y in [-45, -30], z in [0, 4]): blocked below, free above.
  const auto low = checker.sphereCollides({0, -37.5, 3}, r);
  ASSERT_TRUE(low);
  EXPECT_EQ(low->model, "easy_maze_3d::w101");
  EXPECT_FALSE(hits(checker, {0, -37.5, 4.5}, r));
  // High wall w207 (y = -15, x in [-45, -30], z in [4, 8]): free below.
  EXPECT_FALSE(hits(checker, {-37.5, -15, 3.5}, r));
  EXPECT_EQ(checker.sphereCollides({-37.5, -15, 4.5}, r)->model, "easy_maze_3d::w207");
  // Ground top at z = 0.05.
  EXPECT_EQ(checker.sphereCollides({20, 0, 0.3}, r)->model, "grass_plane");
  EXPECT_FALSE(hits(checker, {20, 0, 0.41}, r));
  // Side of a wall: w1 face at y = -44.6 (x = -35 is 4.6 m from w201); 0.35 sphere at y = -44.2 is
  // 0.05 clear.
  EXPECT_FALSE(hits(checker, {-35, -44.2, 4}, r));
  EXPECT_NEAR(checker.distanceToNearest({-35, -44.2, 4}, r), 0.05, 1e-9);
}

TEST(CollisionCheckerMaze, RepeatedQueriesAgreeExactly) {
  const World maze = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world", {});
  const CollisionChecker a(maze);
  const CollisionChecker b(maze);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(-45.0 + 0.45 * i, -44.0 + 0.44 * i, 0.04 * i);
    const auto ha = a.sphereCollides(p, 0.35);
    const auto hb = b.sphereCollides(p, 0.35);
    ASSERT_EQ(ha.has_value(), hb.has_value()) << i;
    if (ha) {
      EXPECT_EQ(ha->shape_index, hb->shape_index);
    }
    EXPECT_EQ(a.distanceToNearest(p, 0.35), b.distanceToNearest(p, 0.35));
  }
}

}  // namespace
}  // namespace peacock::env
