#include "env/world/free_volume.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

Shape box(const Eigen::Vector3d& size, const Eigen::Vector3d& at, double yaw = 0.0) {
  Shape s;
  s.model = "box";
  s.type = ShapeType::box;
  s.box_size = size;
  s.pose = Eigen::Translation3d(at) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return s;
}

TEST(FreeVolume, OneBoxInBounds) {
  // 10 x 10 x 4 bounds, 1 m cells (400). The box spans x [3.9, 6.1], y [3.4, 6.6],
  // z [-0.1, 2.1]: cell centres x 4.5, 5.5; y 3.5 .. 6.5 (4); z 0.5, 1.5 -> 16 cells.
  World w;
  w.shapes = {box({2.2, 3.2, 2.2}, {5, 5, 1})};
  EXPECT_EQ(trueFreeVolume(w, Aabb{{0, 0, 0}, {10, 10, 4}}, 1.0), 400.0 - 16.0);
  // Half-metre cells: x centres 4.25 .. 5.75 (4), y 3.75 .. 6.25 (6), z 0.25 .. 1.75 (4).
  EXPECT_EQ(trueFreeVolume(w, Aabb{{0, 0, 0}, {10, 10, 4}}, 0.5), 400.0 - 96 * 0.125);
}

TEST(FreeVolume, RotatedBoxSphereCylinderAndPlane) {
  World w;
  // A 3 x 0.6 x 0.6 bar at cell centre (5.5, 5.5, 0.5) turned 90 deg: cells (5.5, 4.5..6.5).
  w.shapes = {box({3, 0.6, 0.6}, {5.5, 5.5, 0.5}, std::numbers::pi / 2)};
  const Aabb b = Aabb{{0, 0, 0}, {10, 10, 2}};
  EXPECT_EQ(trueFreeVolume(w, b, 1.0), 200.0 - 3.0);

  // A sphere r = 1.2 on a cell centre covers it and its 6 face neighbours (diagonals 1.41).
  Shape ball;
  ball.type = ShapeType::sphere;
  ball.radius = 1.2;
  ball.pose = Eigen::Translation3d(2.5, 2.5, 2.5) * Eigen::Isometry3d::Identity();
  EXPECT_EQ(trueFreeVolume(World{"", {ball}}, Aabb{{0, 0, 0}, {5, 5, 5}}, 1.0), 125.0 - 7.0);

  // A flat cylinder r = 1.05, length 0.9 on a cell centre: one layer, centre + 4 neighbours.
  Shape post;
  post.type = ShapeType::cylinder;
  post.radius = 1.05;
  post.length = 0.9;
  post.pose = Eigen::Translation3d(2.5, 2.5, 2.5) * Eigen::Isometry3d::Identity();
  EXPECT_EQ(trueFreeVolume(World{"", {post}}, Aabb{{0, 0, 0}, {5, 5, 5}}, 1.0), 125.0 - 5.0);

  // A plane at z = 1 facing up: everything with centre z <= 1 is solid (one layer of four).
  Shape ground;
  ground.type = ShapeType::plane;
  ground.pose = Eigen::Translation3d(0, 0, 1) * Eigen::Isometry3d::Identity();
  EXPECT_EQ(trueFreeVolume(World{"", {ground}}, Aabb{{0, 0, 0}, {3, 3, 4}}, 1.0), 27.0);
}

TEST(FreeVolume, ClipsTheLastCell) {
  // 2.5 m along x with 1 m cells: widths 1, 1, 0.5; an empty world is all free.
  EXPECT_EQ(trueFreeVolume(World{}, Aabb{{0, 0, 0}, {2.5, 1, 1}}, 1.0), 2.5);
  // A box over x >= 2.1 holds only the clipped cell's centre (2.25).
  World w;
  w.shapes = {box({0.8, 2, 2}, {2.5, 0.5, 0.5})};
  EXPECT_EQ(trueFreeVolume(w, Aabb{{0, 0, 0}, {2.5, 1, 1}}, 1.0), 2.0);
}

TEST(FreeVolume, PointInsideAnyShapeIsClosed) {
  World w;
  w.shapes = {box({2, 2, 2}, {0, 0, 0})};
  EXPECT_TRUE(pointInsideAnyShape(w, {1, 0.5, -1}));  // on a face and an edge
  EXPECT_FALSE(pointInsideAnyShape(w, {1 + 1e-12, 0, 0}));
  EXPECT_TRUE(pointInsideAnyShape(w, {0, 0, 0}));
  EXPECT_FALSE(pointInsideAnyShape(World{}, {0, 0, 0}));
  // The prepared form agrees, point for point.
  const ShapeContainment prepared(w);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 0.5, -1), Eigen::Vector3d(1 + 1e-12, 0, 0),
                                   Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 3, 3)})
    EXPECT_EQ(prepared.contains(p), pointInsideAnyShape(w, p)) << p.transpose();
  EXPECT_FALSE(ShapeContainment(World{}).contains({0, 0, 0}));
}

TEST(FreeVolume, RejectsBadCellAndBounds) {
  const Aabb good = Aabb{{0, 0, 0}, {1, 1, 1}};
  try {
    trueFreeVolume(World{}, good, 0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cell");
  }
  try {
    trueFreeVolume(World{}, Aabb{{0, 0, 0}, {1, 0, 1}}, 0.5);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bounds");
  }
}

// 518,400 cells of 0.5 m in 90 x 90 x 8 m; 37,360 have their centre in a wall (none in the
// ground, whose top is z = 0.05, or the pad, top z = 0.1): 481,040 free cells. Counted
// independently of this code by a plain Python loop over the same wall table (box tests in
// each wall's frame with cos/sin of the file's yaw).
constexpr double kMazeFreeVolume = 481040 * 0.125;  // 60,130 m^3

TEST(FreeVolumeMaze, TrueFreeVolumeOfThePaperMaze) {
  const World maze = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world", {});
  const Aabb map = Aabb{{-45, -45, 0}, {45, 45, 8}};
  const double free = trueFreeVolume(maze, map, 0.5);
  // Exit and corridors are free, walls are not.
  EXPECT_FALSE(pointInsideAnyShape(maze, {45, 0, 4}));
  EXPECT_TRUE(pointInsideAnyShape(maze, {45, -20, 4}));
  EXPECT_TRUE(pointInsideAnyShape(maze, {0, -37.5, 3.9}));       // low wall w101
  EXPECT_FALSE(pointInsideAnyShape(maze, {0, -37.5, 4.1}));      // above it
  EXPECT_TRUE(pointInsideAnyShape(maze, {-37.5, -37.5, 0.09}));  // take-off pad
  RecordProperty("maze_true_free_volume_m3", std::to_string(free));
  std::printf("maze true free volume (90 x 90 x 8 m, 0.5 m cells): %.3f m^3\n", free);
  EXPECT_EQ(free, kMazeFreeVolume);
}

// ShapeContainment finds candidate shapes through its x-y bins: it must agree with the plain
// test over every shape, on the maze (long thin walls over many bins) and on a world of rotated
// boxes, spheres, cylinders and a plane, at points on and near shape boundaries too.
TEST(ShapeContainment, AgreesWithTestingEveryShape) {
  World mixed;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d at(40 * unit(rng) - 20, 40 * unit(rng) - 20, 4 * unit(rng));
    Shape s = box(Eigen::Vector3d(0.2 + 6 * unit(rng), 0.2 + unit(rng), 0.5 + 3 * unit(rng)), at,
                  6.3 * unit(rng));
    if (i % 3 == 1) {
      s.type = ShapeType::sphere;
      s.radius = 0.2 + 2 * unit(rng);
    } else if (i % 3 == 2) {
      s.type = ShapeType::cylinder;
      s.radius = 0.2 + unit(rng);
      s.length = 0.5 + 4 * unit(rng);
      s.pose.linear() =
          Eigen::AngleAxisd(unit(rng), Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    }
    mixed.shapes.push_back(s);
  }
  Shape ground;
  ground.type = ShapeType::plane;
  ground.pose = Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.5));
  mixed.shapes.push_back(ground);
  const World maze = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world", {});
  for (const World* world : std::vector<const World*>{&mixed, &maze}) {
    const ShapeContainment containment(*world);
    int inside = 0;
    for (int i = 0; i < 200000; ++i) {
      Eigen::Vector3d p(100 * unit(rng) - 50, 100 * unit(rng) - 50, 10 * unit(rng) - 1);
      if (i % 2 == 0) p = 0.5 * (p / 0.5).array().round();  // on the 0.5 m grid of wall faces
      const bool expected = pointInsideAnyShape(*world, p);
      ASSERT_EQ(containment.contains(p), expected) << p.transpose();
      inside += expected ? 1 : 0;
    }
    EXPECT_GT(inside, 1000);
    EXPECT_LT(inside, 190000);
  }
}

// An episode computes the free volume from the containment it already built for its checks;
// that gives the world overload's volume exactly, and a containment of another band is refused.
TEST(FreeVolume, FromAPreparedContainmentEqualsFromTheWorld) {
  const World maze = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world", {});
  const Aabb map = Aabb{{-45, -45, 0}, {45, 45, 8}};
  EXPECT_EQ(trueFreeVolume(ShapeContainment(maze, 0.25), map, 0.5), kMazeFreeVolume);
  EXPECT_THROW(trueFreeVolume(ShapeContainment(maze, 0.0), map, 0.5), std::invalid_argument);
  EXPECT_THROW(trueFreeVolume(ShapeContainment(maze, 0.25), map, 0.0), InputError);
}

}  // namespace
}  // namespace peacock::env
