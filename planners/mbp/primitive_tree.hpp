#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/mbp_params.hpp"
#include "planners/mbp/motion_primitive.hpp"
#include "planners/mbp/vehicle_check.hpp"

namespace peacock::planners {

/// One vertex of the tree: the end of a primitive from its parent.
struct TreeNode {
  PrimitiveState state;
  int parent = -1;  // -1 for the root
  int level = 0;    // 0 = root
  // The primitive's integrated states after the parent's, the last one being this vertex.
  std::vector<PrimitiveState> steps;
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  // sampled acceleration (children's cone)
  double length = 0.0;                                // m of path from the root
  double yaw = 0.0;  // heading of the edge from the parent (mbtree.cpp: vertex yaw)
  std::vector<int> children;
};

/// How one primitive ended.
enum class PrimitiveEnd { complete, truncated, rejected };

struct PrimitiveRollout {
  PrimitiveEnd end = PrimitiveEnd::rejected;
  Footprint stop = Footprint::free;   // what stopped it (free when complete)
  std::vector<PrimitiveState> steps;  // the kept states (empty when rejected)
};

struct TreeCounts {
  std::uint64_t samples = 0;  // primitives integrated
  std::uint64_t rejected_occupied = 0;
  std::uint64_t rejected_unknown = 0;
  std::uint64_t rejected_outside = 0;
  std::uint64_t rejected_separation = 0;
  std::uint64_t truncated = 0;     // kept, but cut at an occupied or unknown state
  std::uint64_t state_checks = 0;  // VehicleCheck calls
};

/// MBP's tree of constant-acceleration motion primitives (mbtree.cpp buildTree), level by
/// level: the root gets first_level_samples primitives (a quarter along the exploration
/// direction at -10, 0, +10 deg with full magnitude, one along world +x with x_bias, the rest
/// uniform over heading, magnitude and vertical acceleration); each vertex of levels 1 to
/// branch_limit gets later_level_samples children (the first continues its parent's command,
/// the rest are drawn in the heading cone around it), deeper vertices one child from the cone.
/// Each primitive is integrated for primitive_time in step_time steps and every state checked:
/// outside the boxes rejects it; an occupied (or, before the last level, unknown) state within
/// the first min_edge_steps rejects it, later ones truncate it at the last free state; from the
/// third level on an end closer than min_vertex_separation to any vertex rejects it. A rejected
/// draw is redrawn up to max_sampling_iters times per vertex (x4 on the first level).
class PrimitiveTree {
 public:
  PrimitiveTree(const MbpParams& params, double max_speed, double max_acceleration);

  void build(const PrimitiveState& root, double exploration_direction, const LocalCells& cells,
             const VehicleCheck& check, std::mt19937_64& rng);

  /// Integrates one primitive from `from` under command `a` and checks every state.
  PrimitiveRollout rollout(const PrimitiveState& from, const Eigen::Vector3d& a, bool last_level,
                           const LocalCells& cells, const VehicleCheck& check);

  const std::vector<TreeNode>& nodes() const { return nodes_; }
  /// Vertices without children, the root excluded, ascending.
  std::vector<int> leaves() const;
  /// Vertex indices from the root to `node`.
  std::vector<int> branch(int node) const;
  /// Every integrated state from the root to `node` (root first).
  std::vector<PrimitiveState> branchStates(int node) const;
  const TreeCounts& counts() const { return counts_; }

 private:
  Eigen::Vector3d sampleChild(const TreeNode& parent, bool first, bool first_level, int slot,
                              int& exp_dir_left, double& exp_delta, double exploration_direction,
                              std::mt19937_64& rng) const;
  bool tooCloseToAVertex(const Eigen::Vector3d& p) const;

  MbpParams params_;
  double max_speed_;
  double max_acceleration_;  // horizontal command magnitude bound, resolved (> 0)
  int steps_per_primitive_;
  std::vector<TreeNode> nodes_;
  TreeCounts counts_;
};

}  // namespace peacock::planners
