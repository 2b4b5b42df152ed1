#include "planners/mbp/primitive_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

// mbplanner_config.yaml's ay_max, with its v_max-scale speeds: the tree's shape as MBP's.
constexpr double kMbpAcceleration = 2.0;

struct Fixture {
  testing::MbpHall hall;
  LocalCells cells;
  VehicleCheck check;
  explicit Fixture(double wall_x = -1.0, double free_to_x = 20.0)
      : hall(wall_x, free_to_x),
        check(hall.context.flight_volume, hall.context.map_bounds, 0.7, 0.25, 0.5) {
    cells.reset(hall.map, hall.context.map_bounds, 0.5);
  }
};

PrimitiveState movingAt(double x) {
  PrimitiveState s;
  s.position = Eigen::Vector3d(x, 4.25, 2.25);
  s.velocity = Eigen::Vector3d(2.5, 0, 0);
  return s;
}

TEST(PrimitiveTree, APrimitiveIntoAWallIsTruncatedAtItsLastFreeStateOrRejectedWhenShort) {
  Fixture f(6.0);  // wall cells x in [6, 6.5]: a 0.7 m sphere touches them from x > 5.3
  PrimitiveTree tree(MbpParams{}, 2.5, kMbpAcceleration);
  const Eigen::Vector3d a(2, 0, 0);  // at 2.5 m/s already: 0.625 m per step
  const PrimitiveRollout r = tree.rollout(movingAt(2.0), a, false, f.cells, f.check);
  EXPECT_EQ(r.end, PrimitiveEnd::truncated);
  EXPECT_EQ(r.stop, Footprint::occupied);
  ASSERT_EQ(r.steps.size(), 5u);  // 2.625 ... 5.125; 5.75 meets the wall
  EXPECT_NEAR(r.steps.back().position.x(), 5.125, 1e-12);
  EXPECT_EQ(tree.rollout(movingAt(3.0), a, false, f.cells, f.check).steps.size(), 3u);
  const PrimitiveRollout short_one = tree.rollout(movingAt(3.5), a, false, f.cells, f.check);
  EXPECT_EQ(short_one.end, PrimitiveEnd::rejected);  // 2 free steps < min_edge_steps 3
  EXPECT_TRUE(short_one.steps.empty());
  EXPECT_EQ(tree.rollout(movingAt(3.5), a, true, f.cells, f.check).end, PrimitiveEnd::rejected);
}

TEST(PrimitiveTree, APrimitiveIntoUnknownSpaceIsTruncatedAndOnlyTheLastLevelKeepsShortOnes) {
  Fixture f(-1.0, 6.0);  // unknown from x = 6: within unknown_radius 0.25 from x >= 5.75
  PrimitiveTree tree(MbpParams{}, 2.5, kMbpAcceleration);
  const Eigen::Vector3d a(2, 0, 0);
  const PrimitiveRollout r = tree.rollout(movingAt(2.0), a, false, f.cells, f.check);
  EXPECT_EQ(r.end, PrimitiveEnd::truncated);
  EXPECT_EQ(r.stop, Footprint::unknown);
  EXPECT_NEAR(r.steps.back().position.x(), 5.125, 1e-12);
  EXPECT_EQ(tree.rollout(movingAt(4.0), a, false, f.cells, f.check).end, PrimitiveEnd::rejected);
  const PrimitiveRollout last = tree.rollout(movingAt(4.0), a, true, f.cells, f.check);
  EXPECT_EQ(last.end, PrimitiveEnd::truncated);
  EXPECT_EQ(last.steps.size(), 2u);
  // A complete primitive in free space: 6 steps of 0.25 s.
  EXPECT_EQ(tree.rollout(movingAt(0.5), Eigen::Vector3d(0, 0.5, 0), false, f.cells, f.check).end,
            PrimitiveEnd::complete);
}

TEST(PrimitiveTree, LevelsBranchAsMbpAndEveryStateIsFreeWithinTheLimits) {
  Fixture f;
  const MbpParams p;
  PrimitiveTree tree(p, 2.5, kMbpAcceleration);
  std::mt19937_64 rng(5);
  PrimitiveState root;
  root.position = Eigen::Vector3d(10.25, 4.25, 2.25);
  tree.build(root, 0.0, f.cells, f.check, rng);
  const auto& nodes = tree.nodes();
  ASSERT_GT(nodes.size(), 30u);
  int first_level = 0;
  int deepest = 0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const TreeNode& n = nodes[i];
    deepest = std::max(deepest, n.level);
    if (n.level == 1) ++first_level;
    const std::size_t max_children = n.level == 0 ? 15u : (n.level <= 4 ? 2u : 1u);
    EXPECT_LE(n.children.size(), max_children) << "level " << n.level;
    EXPECT_LE(n.command.head<2>().norm(), kMbpAcceleration + 1e-12);
    EXPECT_LE(std::abs(n.command.z()), p.max_vertical_acceleration + 1e-12);
    if (n.level >= 2) {  // the heading stays in the cone around the parent's command
      const Eigen::Vector3d& pc = nodes[static_cast<std::size_t>(n.parent)].command;
      const double d =
          std::remainder(std::atan2(n.command.y(), n.command.x()) - std::atan2(pc.y(), pc.x()),
                         2.0 * std::numbers::pi);
      if (n.command.head<2>().norm() > 1e-9) {
        EXPECT_LE(std::abs(d), p.acceleration_cone + 1e-9);
      }
    }
    ASSERT_FALSE(n.steps.empty());
    for (const PrimitiveState& s : n.steps) {
      EXPECT_LE(s.velocity.norm(), 2.5 + 1e-12);
      EXPECT_LE(s.acceleration.norm(), n.command.norm() + 1e-12);
      EXPECT_EQ(f.check.check(f.cells, s.position), Footprint::free);
    }
  }
  EXPECT_LE(first_level, 15);
  EXPECT_GE(first_level, 10);
  EXPECT_EQ(deepest, 7);
  // The first child of a branching vertex continues its parent's command (unless that draw
  // was rejected and redrawn in the cone), the second never does.
  int continued = 0, branching = 0;
  for (const TreeNode& n : nodes) {
    if (n.level < 1 || n.level > 4 || n.children.empty()) continue;
    ++branching;
    if (nodes[static_cast<std::size_t>(n.children[0])].command == n.command) ++continued;
    if (n.children.size() > 1) {
      EXPECT_NE(nodes[static_cast<std::size_t>(n.children[1])].command, n.command);
    }
  }
  EXPECT_GT(continued, branching / 2);
  // Branch states run from the root through every primitive step.
  const int leaf = tree.leaves().front();
  const std::vector<PrimitiveState> states = tree.branchStates(leaf);
  EXPECT_EQ(states.front().position, root.position);
  EXPECT_EQ(states.back().position, nodes[static_cast<std::size_t>(leaf)].state.position);
}

TEST(PrimitiveTree, SameSeedSameTree) {
  Fixture f;
  PrimitiveState root;
  root.position = Eigen::Vector3d(10.25, 4.25, 2.25);
  auto grow = [&](std::uint64_t seed) {
    PrimitiveTree tree(MbpParams{}, 2.5, kMbpAcceleration);
    std::mt19937_64 rng(seed);
    tree.build(root, 0.3, f.cells, f.check, rng);
    std::vector<Eigen::Vector3d> ends;
    for (const TreeNode& n : tree.nodes()) ends.push_back(n.state.position);
    return ends;
  };
  EXPECT_EQ(grow(9), grow(9));
  EXPECT_NE(grow(9), grow(10));
}

}  // namespace
}  // namespace peacock::planners
