#include "bench/sim/map_queries.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace peacock::bench {
namespace {

// One ray along +x from (0.25, 0.25, 0.25) hitting at x = 3.25: cells 0..5 free, cell 6
// occupied, every other cell unknown.
env::OccupancyMap oneRay() {
  env::OccupancyMap map{env::MapParams{}};
  env::ScanFrame frame;
  frame.origin = {0.25, 0.25, 0.25};
  frame.hits = {{3.25, 0.25, 0.25}};
  map.insert(frame);
  return map;
}

TEST(MapQueries, CountCellsCountsEveryCellCentreInTheBoxByState) {
  const env::OccupancyMap map = oneRay();
  const CellCounts row = countCells(map, {{0.0, 0.0, 0.0}, {5.0, 0.5, 0.5}});
  EXPECT_EQ(row.free + row.occupied + row.unknown, 10u);
  EXPECT_EQ(row.occupied, 1u);
  EXPECT_EQ(row.free, 6u);
  EXPECT_EQ(row.unknown, 3u);
  // A box that holds no cell centre counts nothing.
  const CellCounts none = countCells(map, {{0.0, 0.0, 0.0}, {0.2, 0.2, 0.2}});
  EXPECT_EQ(none.free + none.occupied + none.unknown, 0u);
}

TEST(MapQueries, CountCellsRefusesAnInvalidOrHugeBox) {
  const env::OccupancyMap map = oneRay();
  EXPECT_THROW(countCells(map, {{1, 1, 1}, {0, 2, 2}}), std::invalid_argument);
  EXPECT_THROW(countCells(map, {{0, 0, 0}, {1000, 1000, 1000}}), std::invalid_argument);
}

TEST(MapQueries, FrontierCellsAreFreeCellsNextToUnknownOnes) {
  const env::OccupancyMap map = oneRay();
  const env::Aabb bounds{{-5, -5, -5}, {5, 5, 5}};
  const std::vector<Eigen::Vector3d> cells = frontierCells(map, bounds, {bounds});
  EXPECT_EQ(cells.size(), 6u);  // every free cell of the ray has unknown neighbours
  for (const Eigen::Vector3d& c : cells) EXPECT_EQ(map.state(c), env::CellState::free);
}

}  // namespace
}  // namespace peacock::bench
