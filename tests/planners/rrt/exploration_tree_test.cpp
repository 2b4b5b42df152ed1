#include "planners/rrt/exploration_tree.hpp"

#include <gtest/gtest.h>

#include "planners/common/ompl_space.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "tests/planners/rrt/rrt_test_world.hpp"

namespace peacock::planners {
namespace {

using testing::RrtRoom;

class ExplorationTreeTest : public ::testing::TestWithParam<TreeKind> {};

TEST_P(ExplorationTreeTest, EveryVertexAndEdgeIsInKnownFreeSpace) {
  const RrtRoom room;
  const common::VehicleValidity validity(room.context, {});
  const auto si = common::makeSpaceInformation(room.context, validity, room.map, 3);
  ExplorationTree tree(GetParam(), si, 1.5, 1.1);
  ASSERT_TRUE(tree.start({1.0, 1.0, 1.5}));
  const std::uint64_t samples = tree.grow(150, 20000);
  EXPECT_EQ(tree.size(), 150u);
  EXPECT_GE(samples, 149u);
  const std::vector<TreeVertex> vertices = tree.vertices();
  ASSERT_EQ(vertices.size(), 150u);
  EXPECT_EQ(vertices[0].parent, -1);
  EXPECT_EQ(vertices[0].position, Eigen::Vector3d(1.0, 1.0, 1.5));
  bool beyond_wall = false;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const TreeVertex& v = vertices[i];
    ASSERT_GE(v.parent, 0);
    const Eigen::Vector3d& parent = vertices[static_cast<std::size_t>(v.parent)].position;
    EXPECT_TRUE(validity.positionValid(room.map, v.position)) << i;
    EXPECT_TRUE(validity.motionValid(room.map, parent, v.position)) << i;
    EXPECT_LE((v.position - parent).norm(), 1.5 + 1e-9);
    beyond_wall = beyond_wall || v.position.x() > 4.5;
  }
  EXPECT_TRUE(beyond_wall);  // it found the gap
}

TEST_P(ExplorationTreeTest, SameSeedSameTree) {
  const RrtRoom room;
  const common::VehicleValidity validity(room.context, {});
  auto grow = [&](std::uint64_t seed) {
    const auto si = common::makeSpaceInformation(room.context, validity, room.map, seed);
    ExplorationTree tree(GetParam(), si, 1.5, 1.1);
    EXPECT_TRUE(tree.start({1.0, 1.0, 1.5}));
    tree.grow(60, 5000);
    std::vector<Eigen::Vector3d> out;
    for (const TreeVertex& v : tree.vertices()) out.push_back(v.position);
    return out;
  };
  const auto a = grow(8);
  EXPECT_EQ(grow(8), a);
  EXPECT_NE(grow(9), a);
}

TEST_P(ExplorationTreeTest, InsertNearestClampsToTheRangeAndDropsBlockedEdges) {
  const RrtRoom room;
  const common::VehicleValidity validity(room.context, {});
  const auto si = common::makeSpaceInformation(room.context, validity, room.map, 3);
  ExplorationTree tree(GetParam(), si, 1.5, 1.1);
  ASSERT_TRUE(tree.start({1.0, 1.0, 1.5}));
  EXPECT_EQ(tree.insertNearest({2.0, 1.0, 1.5}), 1);
  EXPECT_EQ(tree.insertNearest({5.0, 1.0, 1.5}), 2);  // clamped: 1.5 m from (2, 1, 1.5)
  EXPECT_LT((tree.vertices()[2].position - Eigen::Vector3d(3.5, 1.0, 1.5)).norm(), 1e-12);
  EXPECT_EQ(tree.vertices()[2].parent, 1);
  EXPECT_EQ(tree.insertNearest({4.6, 1.0, 1.5}), -1);  // into the wall
  EXPECT_EQ(tree.size(), 3u);
  // Growth continues from the inserted vertices.
  tree.grow(10, 1000);
  EXPECT_EQ(tree.size(), 10u);
}

TEST_P(ExplorationTreeTest, AnInvalidRootGivesNoTree) {
  const RrtRoom room;
  const common::VehicleValidity validity(room.context, {});
  const auto si = common::makeSpaceInformation(room.context, validity, room.map, 3);
  ExplorationTree tree(GetParam(), si, 1.5, 1.1);
  EXPECT_FALSE(tree.start({4.25, 1.0, 1.5}));
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_EQ(tree.grow(10, 100), 0u);
  EXPECT_EQ(tree.insertNearest({1.0, 1.0, 1.0}), -1);
}

INSTANTIATE_TEST_SUITE_P(Kinds, ExplorationTreeTest,
                         ::testing::Values(TreeKind::rrt, TreeKind::rrtstar),
                         [](const ::testing::TestParamInfo<TreeKind>& kind) {
                           return std::string(toString(kind.param));
                         });

}  // namespace
}  // namespace peacock::planners
