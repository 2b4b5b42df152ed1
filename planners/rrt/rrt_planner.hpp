#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "env/trajectory/smooth_path.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "planners/common/visibility.hpp"
#include "planners/common/waypoint_execution.hpp"
#include "planners/planner.hpp"
#include "planners/rrt/branch_value.hpp"
#include "planners/rrt/exploration_tree.hpp"
#include "planners/rrt/rrt_params.hpp"

namespace peacock::planners {

/// Receding-horizon next-best-view exploration (NBVP, Bircher et al. ICRA 2016) on OMPL's RRT
/// or RRTstar. Each cycle: root a tree at the vehicle (its reference), re-insert the rest of
/// the previous best branch (rechecking each edge, recomputing gains), grow through known free
/// space until initial_nodes with a positive value (or cutoff_nodes: no_informative_move),
/// value each vertex by its discounted visibility gain, and fly the best branch's first edge
/// (or first execute_length metres) as a smooth trajectory, turning toward the yaw sampled at
/// its end; with the continuous executor (the default) the trajectory goes on past that edge
/// and the next cycle plans from the moving reference as it passes the edge's end. Deterministic:
/// every random draw comes from (context.seed, cycle).
class RrtPlanner final : public Planner {
 public:
  RrtPlanner(const RrtParams& params, TreeKind kind);

  std::string name() const override { return toString(kind_); }
  void setup(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  PlannerLimits effectiveLimits() const override;

  /// One remembered vertex of the previous best branch.
  struct BranchNode {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;
  };
  /// What the last cycle did, for tests and benchmarks.
  struct CycleRecord {
    std::vector<TreeVertex> vertices;
    std::vector<double> yaws;
    std::vector<double> gains;
    std::vector<double> values;
    std::vector<int> best_branch;
    std::size_t reseeded = 0;    // remembered vertices re-inserted
    std::size_t remembered = 0;  // remembered vertices offered
    std::uint64_t samples = 0;
    bool bare_clearance = false;    // the start needed the bare vehicle sphere
    bool kept_previous = false;     // the cycle kept flying the previous trajectory
    bool braked = false;            // the cycle braked to rest (no acceptable move while moving)
    bool held = false;              // the cycle held at rest (no acceptable move from rest)
    bool turned = false;            // the cycle turned in place (no edge from rest)
    bool unchecked = false;         // no checked stop: kept stopping along the previous plan
    bool escaped = false;           // from rest at an invalid start: a short move to a valid one
    bool rest_at_waypoint = false;  // the move rests at the executed prefix's end
    bool look_ahead = false;        // it continues past the prefix along a straight look-ahead
    std::size_t value_rewired = 0;  // rrtstar: vertices given another parent than OMPL's
  };

  const RrtParams& params() const { return params_; }
  const std::vector<BranchNode>& rememberedBranch() const { return remembered_; }
  const CycleRecord& lastCycle() const { return last_; }

 private:
  // One cycle's start and counters, shared by the steps planCycle takes.
  struct Cycle {
    explicit Cycle(const PlanRequest& r) : request(r) {}
    const PlanRequest& request;
    env::BoundaryState start;
    double start_yaw = 0.0;
    bool at_rest = false;
    common::VehicleValidity* validity = nullptr;  // the clearance's sphere, or the bare one
    std::uint64_t lookups_before = 0;
    std::uint64_t gain_lookups = 0;
    std::uint64_t cells_visited = 0;
    std::uint64_t rays_cast = 0;
    std::uint64_t gain_evaluations = 0;
  };
  // One cycle's tree with each vertex's yaw, gain and discounted value.
  struct GrownTree {
    std::vector<TreeVertex> vertices;
    std::vector<double> yaws;
    std::vector<double> gains;
    std::vector<BranchValue> values;
    int best = -1;  // the vertex of the best positive value, -1 for none
  };
  // The part of the best branch a cycle flies.
  struct Prefix {
    std::vector<Eigen::Vector3d> waypoints;
    std::size_t executed_end = 0;  // branch index of the last vertex the flight reaches
    std::size_t final_vertex = 1;  // branch index of the vertex whose sampled yaw it turns to
  };

  PlanResult planCycle(const PlanRequest& request);
  Cycle beginCycle(const PlanRequest& request);
  void finish(const Cycle& c, PlanResult& r, double best_value, std::size_t nodes) const;
  bool acceptable(const Cycle& c, const env::Trajectory& t) const;
  PlanResult hand(const Cycle& c, env::Trajectory t, PlanStatus status, std::string message,
                  double best_value = 0.0, std::size_t nodes = 0);
  PlanResult noMove(const Cycle& c, const std::string& why, double best_value, std::size_t nodes,
                    bool look_around = false);
  PlanResult noMoveWhileMoving(const Cycle& c, const std::string& why, double best_value,
                               std::size_t nodes);
  std::optional<PlanResult> escape(const Cycle& c);
  GrownTree growTree(Cycle& c, ExplorationTree& tree, std::uint64_t cycle);
  Prefix executedPrefix(const GrownTree& g, const std::vector<int>& branch) const;
  std::optional<common::ExecutionPlan> execute(const Cycle& c, const GrownTree& g,
                                               const std::vector<int>& branch,
                                               const Prefix& prefix) const;
  void remember(const GrownTree& g, const std::vector<int>& branch, std::size_t from);

  RrtParams params_;
  TreeKind kind_;
  PlannerContext context_;
  std::optional<common::VehicleValidity> validity_;
  // The bare vehicle sphere (clearance 0), for a cycle whose start lies within the clearance
  // of an occupied cell (a wall voxel can turn occupied beside a vertex reached as free).
  std::optional<common::VehicleValidity> bare_validity_;
  std::optional<common::Frustum> frustum_;
  common::GainWeights weights_;
  env::MotionLimits limits_;
  std::string setup_error_;  // non-empty: every plan() fails with it
  std::uint64_t cycle_ = 0;
  std::vector<BranchNode> remembered_;
  CycleRecord last_;
  // The last trajectory handed over and the sim time it started: when a new one from a moving
  // start is not acceptable, the planner keeps flying the rest of this one.
  env::Trajectory previous_;
  double previous_time_ = 0.0;
  int infeasible_cycles_ = 0;  // consecutive cycles from rest without an acceptable move
};

}  // namespace peacock::planners
