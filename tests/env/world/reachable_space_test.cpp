#include "env/world/reachable_space.hpp"

#include <gtest/gtest.h>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

// A 10 x 10 x 1 grid of 1 m cells split by a wall at x in [4, 5] (one cell column), with a
// gap at y in [7, 8] when `gap` is set.
ReachableSpace splitRoom(bool gap) {
  return ReachableSpace(Aabb{{0, 0, 0}, {10, 10, 1}}, 1.0, {1.5, 1.5, 0.5},
                        [gap](const Eigen::Vector3d& c) {
                          const bool in_wall = c.x() > 4.0 && c.x() < 5.0;
                          const bool in_gap = gap && c.y() > 7.0 && c.y() < 8.0;
                          return !in_wall || in_gap;
                        });
}

TEST(ReachableSpace, WallStopsTheFlood) {
  const ReachableSpace space = splitRoom(false);
  EXPECT_EQ(space.reachedCount(), 40u);  // x cells 0..3, every y
  EXPECT_TRUE(space.reached({3.5, 9.5, 0.5}));
  EXPECT_FALSE(space.reached({4.5, 7.5, 0.5}));
  EXPECT_FALSE(space.reached({8.5, 1.5, 0.5}));
  EXPECT_FALSE(space.reachesAny(Aabb{{6, 0, 0}, {10, 10, 1}}));
  EXPECT_EQ(space.reachedVolumeIn(Aabb{{0, 0, 0}, {10, 10, 1}}), 40.0);
  EXPECT_EQ(space.reachedVolumeIn(Aabb{{0, 0, 0}, {2, 10, 1}}), 20.0);
  EXPECT_EQ(space.surfaceVolumeIn(Aabb{{0, 0, 0}, {10, 10, 1}}), 10.0);  // the wall's cells
  EXPECT_FALSE(space.reached({4.9, 5.5, 0.5}));
  EXPECT_TRUE(space.reachedNear({4.9, 5.5, 0.5}));   // beside a reached cell
  EXPECT_FALSE(space.reachedNear({6.5, 5.5, 0.5}));  // two cells past the wall
}

TEST(ReachableSpace, GapLetsTheFloodThrough) {
  const ReachableSpace space = splitRoom(true);
  EXPECT_EQ(space.reachedCount(), 91u);  // every cell but the nine wall cells
  EXPECT_TRUE(space.reached({8.5, 1.5, 0.5}));
  EXPECT_TRUE(space.reachesAny(Aabb{{6, 0, 0}, {10, 10, 1}}));
}

TEST(ReachableSpace, SeedInABlockedCellStartsFromPassableNeighbours) {
  // Seed inside the wall column, next to the left room: the flood starts beside it.
  const ReachableSpace space(Aabb{{0, 0, 0}, {10, 10, 1}}, 1.0, {4.2, 5.5, 0.5},
                             [](const Eigen::Vector3d& c) { return c.x() < 4.0; });
  EXPECT_EQ(space.reachedCount(), 40u);
  // A seed with no passable cell around it reaches nothing.
  const ReachableSpace none(Aabb{{0, 0, 0}, {10, 10, 1}}, 1.0, {8.5, 5.5, 0.5},
                            [](const Eigen::Vector3d& c) { return c.x() < 4.0; });
  EXPECT_EQ(none.reachedCount(), 0u);
  EXPECT_FALSE(none.reachesAny(Aabb{{0, 0, 0}, {10, 10, 1}}));
}

TEST(ReachableSpace, SeedOutsideTheGridReachesNothing) {
  const ReachableSpace space(Aabb{{0, 0, 0}, {10, 10, 1}}, 1.0, {50, 50, 50},
                             [](const Eigen::Vector3d&) { return true; });
  EXPECT_EQ(space.reachedCount(), 0u);
  EXPECT_FALSE(space.reached({50, 50, 50}));
}

TEST(ReachableSpace, EachCellIsTestedOnce) {
  int tests = 0;
  const ReachableSpace space(Aabb{{0, 0, 0}, {4, 3, 2}}, 1.0, {0.5, 0.5, 0.5},
                             [&tests](const Eigen::Vector3d&) {
                               ++tests;
                               return true;
                             });
  EXPECT_EQ(space.reachedCount(), 24u);
  EXPECT_EQ(tests, 24);
}

TEST(ReachableSpace, BadGridIsAnInputError) {
  const auto always = [](const Eigen::Vector3d&) { return true; };
  for (const double cell : {0.0, -1.0, std::nan("")}) {
    try {
      ReachableSpace(Aabb{{0, 0, 0}, {1, 1, 1}}, cell, {0.5, 0.5, 0.5}, always);
      FAIL() << "expected an InputError for cell " << cell;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "cell");
    }
  }
  try {
    ReachableSpace(Aabb{{0, 0, 0}, {1, 0, 1}}, 0.5, {0.5, 0.5, 0.5}, always);
    FAIL() << "expected an InputError for empty bounds";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bounds");
  }
  EXPECT_THROW(ReachableSpace(Aabb{{0, 0, 0}, {1, 1, 1}}, 2.0, {0.5, 0.5, 0.5}, always),
               InputError);
}

}  // namespace
}  // namespace peacock::env
