#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planners/mbp/global_graph.hpp"
#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/mbp_params.hpp"
#include "planners/mbp/primitive_tree.hpp"
#include "planners/mbp/sensor_gain.hpp"
#include "planners/mbp/vehicle_check.hpp"
#include "planners/planner.hpp"

namespace peacock::planners {

/// MBP (Dharmadhikari et al., ICRA 2020; ntnu-arl/mbplanner_ros), compact: each cycle grows a
/// tree of motion primitives (PrimitiveTree) from the end of the segment being flown, values
/// every vertex by ray-cast volumetric gain of the scenario's sensor (vertexGain), scores each
/// branch by the sum of its vertex gains, keeps branches whose braking from the leaf and from
/// the end of the part that would be flown stays in known free space, and flies the first
/// max_traverse_length metres of the best as the exact primitive trajectory. The next cycle
/// runs replan_lead_time before that segment ends and plans from its end; when no branch is
/// acceptable the vehicle brakes at the end of the current segment (a stop checked when it was
/// chosen) and replans from rest. Deterministic: each cycle's draws come from (seed, cycle).
class MbpPlanner final : public Planner {
 public:
  explicit MbpPlanner(const MbpParams& params);

  std::string name() const override { return "mbp"; }
  void setup(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  PlannerLimits effectiveLimits() const override;

  /// What the last cycle did, for tests and benchmarks.
  struct CycleRecord {
    PrimitiveState root;
    bool from_rest = true;
    std::vector<TreeNode> nodes;
    std::vector<VertexGain> gains;  // per node (root: zero)
    std::vector<double> scores;     // per node: branch score if it is a candidate leaf, else -1
    int best_leaf = -1;
    std::vector<PrimitiveState> executed;  // states flown (root first)
    std::uint64_t best_unknown = 0;        // unknown cells seen along the best branch
    std::uint64_t braking_rejected = 0;    // candidate leaves failing a braking test
    std::size_t positive_branches = 0;     // candidate leaves with a positive score
    bool braked = false;
    bool held = false;
    bool bare_clearance = false;               // the root needed the bare vehicle sphere
    bool global = false;                       // flew a global re-positioning path
    std::vector<Eigen::Vector3d> global_path;  // its waypoints (the start excluded)
  };
  const CycleRecord& lastCycle() const { return last_; }
  const MbpParams& params() const { return params_; }
  const GlobalGraph& graph() const { return *graph_; }

 private:
  PlanResult fail(PlanResult result, const PlanRequest& request, bool tree_grew);
  PlanResult brake(PlanResult result, const std::string& why);
  // Records this cycle's root and its best leaves in the global graph.
  void growGraph(const std::vector<std::pair<double, int>>& ranked,
                 const std::vector<VertexGain>& gains);
  // From rest: Dijkstra to the best frontier vertex and a smooth path there. When none is
  // left: no_feasible_move if a frontier that still sees unknown cells was unreachable, else
  // no_informative_move.
  PlanResult reposition(PlanResult result, const PlanRequest& request);
  void updateExploringDirection(const Eigen::Vector3d& position);

  MbpParams params_;
  PlannerContext context_;
  // The limits it plans with: the scenario's, or the parameters' when they lower them.
  double max_speed_ = 1.0;
  double max_acceleration_ = 1.0;
  double braking_deceleration_ = 2.0;
  GainRays rays_;
  LocalCells cells_;
  std::optional<VehicleCheck> check_;
  // The bare vehicle sphere (no clearance): a cycle whose root is within the clearance of an
  // occupied cell (seen only after the segment was chosen) plans with it, as rrt does.
  std::optional<VehicleCheck> bare_check_;
  std::optional<PrimitiveTree> tree_;
  std::uint64_t cycle_ = 0;
  // The trajectory handed over last, the time into it at which this cycle runs, and the state
  // at the end of its executed primitives (the next root) while it ends moving.
  env::Trajectory current_;
  double elapsed_ = 0.0;
  bool moving_ = false;
  PrimitiveState pending_end_;
  // mbtree.cpp timerCallback: exploration direction, smoothed over the vehicle's motion.
  bool has_direction_ = false;
  double exploring_direction_ = 0.0;
  Eigen::Vector3d last_direction_position_ = Eigen::Vector3d::Zero();
  int zero_unknown_cycles_ = 0;
  std::optional<GlobalGraph> graph_;
  std::vector<double> graph_yaw_;  // per graph vertex: the yaw its gain is evaluated at
  int last_root_vertex_ = -1;
  std::vector<Eigen::Vector3d> last_flown_;  // waypoints of the last executed segment
  int failed_cycles_ = 0;
  // Frontier vertices dropped because no smooth path reached them: while one still sees
  // unknown cells, running out of frontiers is "infeasible", not "nothing left to explore".
  std::vector<int> unreachable_frontiers_;
  CycleRecord last_;
};

}  // namespace peacock::planners
