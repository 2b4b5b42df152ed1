#include "planners/frontier/frontier_grid.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "tests/planners/frontier/frontier_test_maps.hpp"

namespace peacock::planners {
namespace {

using frontier_test::cellCentre;
using frontier_test::handMapParams;
using frontier_test::markFreeBlock;
using frontier_test::markOccupied;

const env::Aabb kBounds{{0.0, 0.0, 0.0}, {4.0, 4.0, 4.0}};  // 8 x 8 x 8 cells of 0.5 m

std::set<std::size_t> frontierSet(const FrontierGrid& grid) {
  return {grid.frontierCells().begin(), grid.frontierCells().end()};
}

TEST(FrontierGrid, CellsAreTheMapCellsWhoseCentresAreInTheBounds) {
  const FrontierGrid grid(kBounds, {}, 0.5);
  EXPECT_EQ(grid.dims(), Eigen::Vector3i(8, 8, 8));
  EXPECT_EQ(grid.cellCount(), 512u);
  const std::size_t i = grid.index({1, 2, 3});
  EXPECT_EQ(grid.coordinates(i), Eigen::Vector3i(1, 2, 3));
  EXPECT_TRUE(grid.centre(i).isApprox(Eigen::Vector3d(0.75, 1.25, 1.75)));
  EXPECT_EQ(grid.indexOf({0.8, 1.4, 1.9}), i);
  EXPECT_FALSE(grid.indexOf({-0.1, 1.0, 1.0}).has_value());
  EXPECT_FALSE(grid.indexOf({1.0, 4.1, 1.0}).has_value());
  // Bounds off the cell lattice keep only cells whose centres are inside.
  const FrontierGrid shifted({{-0.3, 0.0, 0.0}, {1.3, 1.0, 1.0}}, {}, 0.5);
  EXPECT_EQ(shifted.dims(), Eigen::Vector3i(4, 2, 2));  // x centres -0.25 .. 1.25
  EXPECT_THROW(FrontierGrid(kBounds, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(FrontierGrid({{1, 1, 1}, {0, 0, 0}}, {}, 0.5), std::invalid_argument);
}

TEST(FrontierGrid, AFreeBlockInUnknownSpaceHasItsSurfaceAsFrontier) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {2, 2, 2}, {5, 5, 5});  // 4 x 4 x 4 free cells
  FrontierGrid grid(kBounds, {}, 0.5);
  grid.update(map);
  std::set<std::size_t> expected;
  for (int x = 2; x <= 5; ++x)
    for (int y = 2; y <= 5; ++y)
      for (int z = 2; z <= 5; ++z) {
        const bool surface = x == 2 || x == 5 || y == 2 || y == 5 || z == 2 || z == 5;
        if (surface) expected.insert(grid.index({x, y, z}));
        EXPECT_EQ(grid.state(grid.index({x, y, z})), env::CellState::free);
      }
  EXPECT_EQ(expected.size(), 56u);
  EXPECT_EQ(frontierSet(grid), expected);
  EXPECT_EQ(grid.state(grid.index({1, 2, 2})), env::CellState::unknown);
}

TEST(FrontierGrid, OccupiedNeighboursDoNotMakeFrontiers) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {2, 2, 2}, {2, 2, 2});
  for (const Eigen::Vector3i& n :
       {Eigen::Vector3i(1, 2, 2), Eigen::Vector3i(3, 2, 2), Eigen::Vector3i(2, 1, 2),
        Eigen::Vector3i(2, 3, 2), Eigen::Vector3i(2, 2, 1), Eigen::Vector3i(2, 2, 3)}) {
    markOccupied(map, n);
  }
  // Diagonal neighbours stay unknown: only the 6 face neighbours count.
  FrontierGrid grid(kBounds, {}, 0.5);
  grid.update(map);
  EXPECT_TRUE(grid.frontierCells().empty());
  EXPECT_EQ(grid.state(grid.index({3, 2, 2})), env::CellState::occupied);
}

TEST(FrontierGrid, UnknownSpaceOutsideTheMapBoundsMakesNoFrontier) {
  env::OccupancyMap map(handMapParams());
  // A free slab x in [0, 2) m over the bounds' whole y, z extent. Every cell outside the bounds
  // is unknown, yet only the x = 1.75 m face, next to unknown cells inside the bounds, is
  // frontier.
  markFreeBlock(map, {0, 0, 0}, {3, 7, 7});
  FrontierGrid grid(kBounds, {}, 0.5);
  grid.update(map);
  std::set<std::size_t> expected;
  for (int y = 0; y < 8; ++y)
    for (int z = 0; z < 8; ++z) expected.insert(grid.index({3, y, z}));
  EXPECT_EQ(frontierSet(grid), expected);
}

TEST(FrontierGrid, CellsOutsideTheFlightVolumeAreNotFrontiers) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {2, 2, 2}, {5, 5, 5});
  // The flight volume starts at z = 2 m: layers 2 and 3 (centres 1.25, 1.75 m) are outside.
  FrontierGrid grid(kBounds, {{{0.0, 0.0, 2.0}, {4.0, 4.0, 4.0}}}, 0.5);
  grid.update(map);
  std::set<std::size_t> expected;
  for (int x = 2; x <= 5; ++x)
    for (int y = 2; y <= 5; ++y) {
      expected.insert(grid.index({x, y, 5}));  // top face: all 16
      if (x == 2 || x == 5 || y == 2 || y == 5) expected.insert(grid.index({x, y, 4}));  // ring
    }
  EXPECT_EQ(expected.size(), 28u);
  EXPECT_EQ(frontierSet(grid), expected);
  for (std::size_t i : grid.frontierCells()) EXPECT_GE(grid.centre(i).z(), 2.0);
}

TEST(FrontierGrid, PrunedLeavesFillEveryCellTheyCover) {
  env::OccupancyMap map(handMapParams());
  // An aligned 2 x 2 x 2 block of free leaves is pruned to one leaf at depth 15.
  markFreeBlock(map, {4, 4, 4}, {5, 5, 5});
  FrontierGrid grid(kBounds, {}, 0.5);
  grid.update(map);
  EXPECT_EQ(grid.leavesRead(), 1u);
  EXPECT_EQ(grid.frontierCells().size(), 8u);
  for (std::size_t i : grid.frontierCells()) {
    EXPECT_EQ(map.state(grid.centre(i), 16), env::CellState::free);
  }
}

TEST(FrontierGrid, UpdateForgetsThePreviousMap) {
  env::OccupancyMap first(handMapParams()), second(handMapParams());
  markFreeBlock(first, {2, 2, 2}, {5, 5, 5});
  markFreeBlock(second, {0, 0, 0}, {0, 0, 0});
  FrontierGrid grid(kBounds, {}, 0.5);
  grid.update(first);
  grid.update(second);
  EXPECT_EQ(frontierSet(grid), std::set<std::size_t>{grid.index({0, 0, 0})});
  EXPECT_EQ(grid.state(grid.index({3, 3, 3})), env::CellState::unknown);
  EXPECT_TRUE(cellCentre({0, 0, 0}).isApprox(grid.centre(grid.index({0, 0, 0}))));
}

TEST(FrontierGrid, RejectsAMapOfAnotherResolution) {
  env::MapParams p = handMapParams();
  p.resolution = 0.25;
  const env::OccupancyMap map(p);
  FrontierGrid grid(kBounds, {}, 0.5);
  EXPECT_THROW(grid.update(map), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::planners
