#include "planners/mbp/local_cells.hpp"

#include <gtest/gtest.h>

#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners {
namespace {

TEST(LocalCells, MatchesTheMapAndReadsEachCachedCellOnce) {
  env::OccupancyMap map(common::testing::handMapParams());
  common::testing::markFree(map, {1.25, 1.25, 1.25});
  common::testing::markOccupied(map, {1.75, 1.25, 1.25});
  LocalCells cells;
  cells.reset(map, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 4)}, 0.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(cells.state(Eigen::Vector3d(1.1, 1.4, 1.0)), env::CellState::free);
    EXPECT_EQ(cells.state(Eigen::Vector3d(1.6, 1.1, 1.4)), env::CellState::occupied);
    EXPECT_EQ(cells.state(Eigen::Vector3d(3.0, 3.0, 3.0)), env::CellState::unknown);
  }
  EXPECT_EQ(cells.queries(), 9u);
  EXPECT_EQ(cells.octreeLookups(), 3u);
  // Outside the box: read from the map every time.
  EXPECT_EQ(cells.state(Eigen::Vector3d(-3, 0, 0)), env::CellState::unknown);
  EXPECT_EQ(cells.state(Eigen::Vector3d(-3, 0, 0)), env::CellState::unknown);
  EXPECT_EQ(cells.octreeLookups(), 5u);
  EXPECT_EQ(cells.cellOf(Eigen::Vector3d(-0.1, 0.6, 1.0)), Eigen::Vector3i(-1, 1, 2));
  EXPECT_EQ(cells.cellCentre(Eigen::Vector3i(-1, 1, 2)), Eigen::Vector3d(-0.25, 0.75, 1.25));
  // A reset forgets: the map's change is seen.
  common::testing::markOccupied(map, {1.25, 1.25, 1.25});
  cells.reset(map, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 4)}, 0.5);
  EXPECT_EQ(cells.state(Eigen::Vector3d(1.1, 1.4, 1.0)), env::CellState::occupied);
}

}  // namespace
}  // namespace peacock::planners
