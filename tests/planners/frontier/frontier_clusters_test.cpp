#include "planners/frontier/frontier_clusters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tests/planners/frontier/frontier_test_maps.hpp"

namespace peacock::planners {
namespace {

using frontier_test::handMapParams;
using frontier_test::markFree;
using frontier_test::markFreeBlock;

std::set<std::size_t> cellsOf(const std::vector<FrontierCluster>& clusters) {
  std::set<std::size_t> all;
  for (const FrontierCluster& c : clusters) all.insert(c.cells.begin(), c.cells.end());
  return all;
}

double widest(const FrontierCluster& c) {
  double d = 0.0;
  for (const Eigen::Vector3d& p : c.points) d = std::max(d, (p - c.mean).head<2>().norm());
  return d;
}

TEST(FrontierClusters, SeparateBlocksAreSeparateClustersAndSmallOnesAreDropped) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {1, 1, 1}, {3, 3, 3});      // 26 surface cells
  markFreeBlock(map, {10, 10, 1}, {11, 11, 2});  // 8 cells, all surface
  markFree(map, {1, 12, 5});                     // a lone frontier cell
  FrontierGrid grid({{0, 0, 0}, {8, 8, 4}}, {}, 0.5);
  grid.update(map);
  ASSERT_EQ(grid.frontierCells().size(), 26u + 8u + 1u);

  const std::vector<FrontierCluster> clusters = clusterFrontiers(grid, 4, 100.0);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].cells.size(), 26u);
  EXPECT_EQ(clusters[1].cells.size(), 8u);
  EXPECT_TRUE(clusters[0].mean.isApprox(Eigen::Vector3d(1.25, 1.25, 1.25)));
  EXPECT_TRUE(clusters[1].mean.isApprox(Eigen::Vector3d(5.5, 5.5, 1.0)));
  // With a minimum of 1 the lone cell is a cluster of its own.
  EXPECT_EQ(clusterFrontiers(grid, 1, 100.0).size(), 3u);
  // Above every size nothing is left.
  EXPECT_TRUE(clusterFrontiers(grid, 27, 100.0).empty());
}

TEST(FrontierClusters, CellsTouchingAtACornerAreOneCluster) {
  env::OccupancyMap map(handMapParams());
  markFree(map, {2, 2, 2});
  markFree(map, {3, 3, 3});  // 26-connected only through the shared corner
  markFree(map, {5, 3, 3});  // two cells away: not connected
  FrontierGrid grid({{0, 0, 0}, {4, 4, 4}}, {}, 0.5);
  grid.update(map);
  const std::vector<FrontierCluster> clusters = clusterFrontiers(grid, 1, 100.0);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].cells.size(), 2u);
  EXPECT_EQ(clusters[1].cells.size(), 1u);
}

TEST(FrontierClusters, ALongClusterIsSplitAlongItsLength) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {4, 0, 4}, {4, 19, 4});  // a 10 m line of cells along y
  FrontierGrid grid({{0, 0, 0}, {4, 10, 4}}, {}, 0.5);
  grid.update(map);
  ASSERT_EQ(grid.frontierCells().size(), 20u);

  // Unsplit it is one cluster reaching 4.75 m from its mean.
  const std::vector<FrontierCluster> whole = clusterFrontiers(grid, 1, 100.0);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_NEAR(widest(whole[0]), 4.75, 1e-9);

  // Split at 2 m: 10 m -> two halves (2.25 m from their means) -> four quarters of 5 cells.
  const std::vector<FrontierCluster> pieces = clusterFrontiers(grid, 1, 2.0);
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(cellsOf(pieces), cellsOf(whole));
  for (const FrontierCluster& piece : pieces) {
    EXPECT_EQ(piece.cells.size(), 5u);
    EXPECT_LE(widest(piece), 2.0);
    // Cut across the line (along its principal axis): each piece is a contiguous run in y.
    double lo = 1e9, hi = -1e9;
    for (const Eigen::Vector3d& p : piece.points) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
      EXPECT_DOUBLE_EQ(p.x(), 2.25);
    }
    EXPECT_NEAR(hi - lo, 2.0, 1e-9);
  }
}

TEST(FrontierClusters, SplitFollowsADiagonalPrincipalAxis) {
  env::OccupancyMap map(handMapParams());
  for (int k = 0; k < 12; ++k) markFree(map, {k, k, 2});  // a diagonal line, 26-connected
  FrontierGrid grid({{0, 0, 0}, {6, 6, 2}}, {}, 0.5);
  grid.update(map);
  const std::vector<FrontierCluster> pieces = clusterFrontiers(grid, 1, 2.0);
  ASSERT_EQ(pieces.size(), 2u);  // 12 cells 0.707 m apart: halves reach 1.77 m from the mean
  for (const FrontierCluster& piece : pieces) {
    EXPECT_EQ(piece.cells.size(), 6u);
    EXPECT_LE(widest(piece), 2.0);
  }
  // Cut across the diagonal: the halves are k = 0..5 and k = 6..11, six cells (3 m) apart.
  EXPECT_NEAR(std::abs(pieces[0].mean.x() - pieces[1].mean.x()), 3.0, 1e-9);
  EXPECT_NEAR(std::abs(pieces[0].mean.y() - pieces[1].mean.y()), 3.0, 1e-9);
}

TEST(FrontierClusters, ACompactClusterIsNotSplit) {
  env::OccupancyMap map(handMapParams());
  markFreeBlock(map, {0, 0, 0}, {3, 3, 0});
  FrontierGrid grid({{0, 0, 0}, {4, 4, 4}}, {}, 0.5);
  grid.update(map);
  const std::vector<FrontierCluster> clusters = clusterFrontiers(grid, 1, 2.0);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 16u);
}

}  // namespace
}  // namespace peacock::planners
