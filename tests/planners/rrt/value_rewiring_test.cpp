#include "planners/rrt/value_rewiring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "planners/rrt/branch_value.hpp"

namespace peacock::planners {
namespace {

const auto kAlwaysValid = [](const Eigen::Vector3d&, const Eigen::Vector3d&) { return true; };

// Root at the origin; A 2 m east with a large gain; then V 1 m north of A's midpoint, which OMPL
// (shortest path) hung from the root.
std::vector<TreeVertex> rootAndA() { return {{{0, 0, 0}, -1}, {{2, 0, 0}, 0}}; }

TEST(ValueRewiring, ANewVertexTakesTheParentOfHighestValueNotTheNearest) {
  ValueRewiring rewiring(3.0, 10, 0.1);
  std::vector<TreeVertex> tree = rootAndA();
  std::vector<double> gains{0.0, 100.0};
  rewiring.update(tree, gains, kAlwaysValid);
  tree.push_back({{1, 1, 0}, 0});  // OMPL: from the root (1.41 m; via A it is 3.41 m)
  gains.push_back(1.0);
  rewiring.update(tree, gains, kAlwaysValid);
  EXPECT_EQ(rewiring.vertices()[2].parent, 1);  // under A: A's value carries over
  EXPECT_EQ(rewiring.rewired(), 1u);
  // With the motion from A refused, OMPL's parent stays.
  ValueRewiring blocked(3.0, 10, 0.1);
  blocked.update(tree, gains, [](const Eigen::Vector3d& a, const Eigen::Vector3d&) {
    return a.x() < 1.0;  // only motions from the root
  });
  EXPECT_EQ(blocked.vertices()[2].parent, 0);
  EXPECT_EQ(blocked.rewired(), 0u);
}

TEST(ValueRewiring, ANeighbourMovesUnderTheNewVertexWhenThatRaisesItsValue) {
  // Root, B (gain 0) 2.5 m east, C (gain 1) 2.5 m north of the root, then N (gain 50) between
  // the root and C: C is worth more behind N (N's value carries over).
  ValueRewiring rewiring(3.0, 10, 0.1);
  std::vector<TreeVertex> tree{{{0, 0, 0}, -1}, {{2.5, 0, 0}, 0}, {{0, 2.5, 0}, 0}};
  std::vector<double> gains{0.0, 0.0, 1.0};
  rewiring.update(tree, gains, kAlwaysValid);
  tree.push_back({{0, 1.0, 0}, 0});
  gains.push_back(50.0);
  rewiring.update(tree, gains, kAlwaysValid);
  EXPECT_EQ(rewiring.vertices()[3].parent, 0);
  EXPECT_EQ(rewiring.vertices()[2].parent, 3);  // C rewired under N
  // B too: NBVP's value is cumulative, so behind N even a gain of 0 is worth N's value.
  EXPECT_EQ(rewiring.vertices()[1].parent, 3);
  // Still one tree (discountedValues throws otherwise), and C's value rose from e^-0.25 to
  // 50 e^-0.1 + e^-0.25.
  const std::vector<BranchValue> values = discountedValues(rewiring.vertices(), gains, 0.1);
  EXPECT_NEAR(values[2].value, 50.0 * std::exp(-0.1) + std::exp(-0.25), 1e-9);
  // Refused motions keep B where it was.
  ValueRewiring blocked(3.0, 10, 0.1);
  std::vector<TreeVertex> three(tree.begin(), tree.end() - 1);
  blocked.update(three, {0.0, 0.0, 1.0}, kAlwaysValid);
  blocked.update(tree, gains, [](const Eigen::Vector3d&, const Eigen::Vector3d& b) {
    return b.x() < 1.0;  // nothing may end at B
  });
  EXPECT_EQ(blocked.vertices()[1].parent, 0);
  EXPECT_EQ(blocked.vertices()[2].parent, 3);
}

TEST(ValueRewiring, NeverMakesACycleAndKeepsEarlierChoices) {
  // A chain root -> P -> Q; a new vertex under Q must not take P or Q as its child.
  ValueRewiring rewiring(5.0, 10, 0.0);
  std::vector<TreeVertex> tree{{{0, 0, 0}, -1}, {{1, 0, 0}, 0}, {{2, 0, 0}, 1}};
  std::vector<double> gains{0.0, 1.0, 1.0};
  rewiring.update(tree, gains, kAlwaysValid);
  tree.push_back({{2.5, 0, 0}, 2});
  gains.push_back(100.0);
  rewiring.update(tree, gains, kAlwaysValid);
  EXPECT_NO_THROW(discountedValues(rewiring.vertices(), gains, 0.0));
  EXPECT_EQ(rewiring.vertices()[1].parent, 0);
  EXPECT_EQ(rewiring.vertices()[2].parent, 1);
  // A tree that shrank or gains of another size are refused.
  tree.pop_back();
  EXPECT_THROW(rewiring.update(tree, {0.0, 1.0, 1.0}, kAlwaysValid), std::invalid_argument);
  EXPECT_THROW(rewiring.update(tree, {0.0}, kAlwaysValid), std::invalid_argument);
}

TEST(ValueRewiring, ANewVertexWhoseOmplParentCameLaterIsProcessedAfterIt) {
  // OMPL's RRT* rewiring can hang an earlier vertex from a later one within one growth.
  ValueRewiring rewiring(3.0, 10, 0.1);
  std::vector<TreeVertex> tree{{{0, 0, 0}, -1}};
  std::vector<double> gains{0.0};
  rewiring.update(tree, gains, kAlwaysValid);
  tree.push_back({{2, 0, 0}, 2});  // parent: the next vertex
  tree.push_back({{1, 0, 0}, 0});
  gains = {0.0, 1.0, 1.0};
  EXPECT_NO_THROW(rewiring.update(tree, gains, kAlwaysValid));
  EXPECT_NO_THROW(discountedValues(rewiring.vertices(), gains, 0.1));
  // Parents that form no tree are refused.
  ValueRewiring loop(3.0, 10, 0.1);
  EXPECT_THROW(
      loop.update({{{0, 0, 0}, -1}, {{1, 0, 0}, 2}, {{2, 0, 0}, 1}}, {0.0, 1.0, 1.0}, kAlwaysValid),
      std::invalid_argument);
}

TEST(ValueRewiring, OnlyTheNearestNeighboursWithinTheRadiusAreCandidates) {
  // A far (4 m) high-gain vertex is outside a 3 m radius: the new vertex keeps OMPL's parent.
  ValueRewiring rewiring(3.0, 10, 0.1);
  std::vector<TreeVertex> tree{{{0, 0, 0}, -1}, {{4, 0, 0}, 0}};
  std::vector<double> gains{0.0, 100.0};
  rewiring.update(tree, gains, kAlwaysValid);
  tree.push_back({{0, -1.0, 0}, 0});
  gains.push_back(1.0);
  rewiring.update(tree, gains, kAlwaysValid);
  EXPECT_EQ(rewiring.vertices()[2].parent, 0);
}

}  // namespace
}  // namespace peacock::planners
