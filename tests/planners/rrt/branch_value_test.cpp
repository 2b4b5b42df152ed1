#include "planners/rrt/branch_value.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace peacock::planners {
namespace {

// root (0,0,0) -> a (1,0,0) -> b (1,2,0); root -> c (0,0,3). Vertex order puts b's parent
// after it, as RRT* rewiring can.
std::vector<TreeVertex> handTree() {
  return {{{0, 0, 0}, -1}, {{1, 2, 0}, 2}, {{1, 0, 0}, 0}, {{0, 0, 3}, 0}};
}

TEST(BranchValue, MatchesNbvpsDiscountedSum) {
  const std::vector<double> gains{100.0, 4.0, 2.0, 5.0};  // the root's gain is ignored
  const double lambda = 0.5;
  const std::vector<BranchValue> v = discountedValues(handTree(), gains, lambda);
  EXPECT_EQ(v[0].value, 0.0);
  EXPECT_DOUBLE_EQ(v[2].distance, 1.0);
  EXPECT_DOUBLE_EQ(v[2].value, 2.0 * std::exp(-0.5 * 1.0));
  EXPECT_DOUBLE_EQ(v[1].distance, 3.0);
  EXPECT_DOUBLE_EQ(v[1].value, 2.0 * std::exp(-0.5) + 4.0 * std::exp(-0.5 * 3.0));
  EXPECT_DOUBLE_EQ(v[3].distance, 3.0);
  EXPECT_DOUBLE_EQ(v[3].value, 5.0 * std::exp(-1.5));
  // b: 1.2131 + 0.8925 = 2.106 > c: 1.1157.
  EXPECT_EQ(bestVertex(v, handTree()), 1);
  EXPECT_EQ(branchTo(handTree(), 1), (std::vector<int>{0, 2, 1}));
  // lambda 0: plain sums.
  const std::vector<BranchValue> flat = discountedValues(handTree(), gains, 0.0);
  EXPECT_DOUBLE_EQ(flat[1].value, 6.0);
}

TEST(BranchValue, NoPositiveValueMeansNoBestVertexAndTiesTakeTheLowerIndex) {
  const std::vector<BranchValue> zero = discountedValues(handTree(), {9, 0, 0, 0}, 0.5);
  EXPECT_EQ(bestVertex(zero, handTree()), -1);
  const std::vector<TreeVertex> twins{{{0, 0, 0}, -1}, {{1, 0, 0}, 0}, {{-1, 0, 0}, 0}};
  EXPECT_EQ(bestVertex(discountedValues(twins, {0, 1, 1}, 0.5), twins), 1);
}

TEST(BranchValue, RejectsAnythingButOneTree) {
  EXPECT_THROW(discountedValues(handTree(), {0, 1}, 0.5), std::invalid_argument);
  const std::vector<TreeVertex> two_roots{{{0, 0, 0}, -1}, {{1, 0, 0}, -1}};
  EXPECT_THROW(discountedValues(two_roots, {0, 0}, 0.5), std::invalid_argument);
  const std::vector<TreeVertex> cycle{{{0, 0, 0}, -1}, {{1, 0, 0}, 2}, {{2, 0, 0}, 1}};
  EXPECT_THROW(discountedValues(cycle, {0, 0, 0}, 0.5), std::invalid_argument);
  const std::vector<TreeVertex> dangling{{{0, 0, 0}, -1}, {{1, 0, 0}, 7}};
  EXPECT_THROW(discountedValues(dangling, {0, 0}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::planners
