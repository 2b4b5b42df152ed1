#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "env/trajectory/min_snap.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "planners/common/visibility.hpp"
#include "planners/frontier/frontier_blacklist.hpp"
#include "planners/frontier/frontier_clusters.hpp"
#include "planners/frontier/frontier_grid.hpp"
#include "planners/frontier/frontier_params.hpp"
#include "planners/frontier/frontier_viewpoints.hpp"
#include "planners/planner.hpp"

namespace peacock::planners {

/// Frontier-based exploration (Yamauchi 1997; in 3D after FUEL, Zhou et al.,
/// RA-L 2021, without its TSP tour): every cycle the frontier cells of the map
/// are found and clustered (FrontierGrid, clusterFrontiers); each cluster gets
/// viewpoints (findViewpoints, cached while its cells stay the same); when a
/// replan is due the target viewpoint is chosen by target_choice among those
/// not blacklisted, an OMPL path (planners/common planPath, known free space)
/// leads there, and planners/common env::smoothPath turns it into a trajectory
/// within the limits, yaw turning to the viewpoint's.
///
/// Between replans plan() hands back the rest of the current trajectory
/// (check_interval at a time). A replan is due when there is no plan, less than
/// replan_time_to_end of it remains, covered_fraction of the target cluster's
/// cells stopped being frontier, replan_period has passed, or an occupied cell
/// appeared on the rest of it.
///
/// Ends: no cluster with a valid, non-blacklisted viewpoint ->
/// no_informative_move; no path to any target in max_failed_cycles consecutive
/// cycles -> failed (between them it keeps the rest of the current trajectory,
/// or holds). The start itself invalid (unknown cells in the vehicle sphere) ->
/// yaw in place (recovery), failed after max_start_recoveries in a row.
class FrontierPlanner final : public Planner {
 public:
  /// Throws std::invalid_argument listing every problem of validate(params).
  explicit FrontierPlanner(const FrontierParams& params);

  std::string name() const override { return "frontier"; }
  /// Throws env::InputError when the context cannot be planned in (non-positive
  /// resolution, speed or yaw-rate limit, bad radius, invalid map bounds).
  void setup(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  PlannerLimits effectiveLimits() const override;

  const FrontierParams& params() const { return params_; }
  /// Of the latest plan(): clusters found, and the target chosen (when a replan
  /// chose one).
  const std::vector<FrontierCluster>& clusters() const { return clusters_; }
  const std::optional<Viewpoint>& target() const { return target_; }
  const FrontierBlacklist& blacklist() const { return blacklist_; }
  int failedCycles() const { return failed_cycles_; }
  /// Why the latest plan() replanned ("" when it kept the current trajectory).
  const std::string& replanReason() const { return replan_reason_; }

 private:
  struct Start {
    env::BoundaryState boundary;
    double yaw = 0.0;
  };
  Start startOf(const PlanRequest& request) const;
  std::string replanReason(const PlanRequest& request, double elapsed) const;
  // The cluster's viewpoints, from the previous cycle's cache when its cells are the same, else
  // computed; moved into next_cache_. The reference is valid until the next call.
  const std::vector<Viewpoint>& viewpointsOf(const FrontierCluster& cluster,
                                             const env::OccupancyMap& map, PlanStats& stats);
  // Every sample of the trajectory keeps the vehicle sphere in known free space, and its peaks
  // keep the speed and acceleration limits (env::withinLimits from the start's state).
  bool flyable(const env::Trajectory& trajectory, const Start& start,
               const env::OccupancyMap& map) const;
  // env::smoothPath through the OMPL path if it is flyable; else the same path stop-and-go (at rest
  // at each waypoint, so each leg after the first is straight); else, when moving, a checked
  // brake to rest then stop-and-go (sets *braked_first); else nullopt.
  std::optional<env::Trajectory> smoothTrajectory(const std::vector<Eigen::Vector3d>& path,
                                                  const Start& start, double final_yaw,
                                                  const env::OccupancyMap& map,
                                                  bool* braked_first = nullptr) const;
  // Keeps flying the current plan while it lasts; else brakes (moving) or holds (at rest).
  PlanResult keepOrHold(const Start& start, double elapsed, PlanResult result,
                        const std::string& why, const env::OccupancyMap& map);

  // A target of this cycle: a viewpoint of a cluster and its cost with the straight distance.
  struct Candidate {
    std::size_t cluster;
    Viewpoint viewpoint;
    double bound;
  };
  struct Candidates {
    std::vector<Candidate> list;
    std::size_t dormant = 0;      // clusters without a valid viewpoint
    std::size_t blacklisted = 0;  // viewpoints left out as unreachable
  };
  // The cheapest flyable path over the candidates tried, and how the tries went.
  struct PathChoice {
    const Candidate* best = nullptr;
    std::optional<env::Trajectory> trajectory;
    bool braked_first = false;
    int attempts = 0;
    int unreachable = 0;
    int unsmoothable = 0;
    std::uint64_t iterations = 0;
  };
  static double& counter(PlanStats& stats, const char* name);
  Candidates candidatesOf(const PlanRequest& request, const Start& start, PlanStats& stats);
  PlanResult recoverInvalidStart(const Start& start, double elapsed, PlanResult result,
                                 const env::OccupancyMap& map);
  PathChoice bestPath(const PlanRequest& request, const Start& start,
                      std::vector<Candidate>& candidates);

  FrontierParams params_;
  PlannerContext context_;
  std::optional<FrontierGrid> grid_;
  std::optional<common::VehicleValidity> validity_;            // unknown blocks: paths, the start
  std::optional<common::VehicleValidity> occupied_validity_;   // "path blocked": occupied only
  std::optional<common::VehicleValidity> viewpoint_validity_;  // viewpoint_clearance
  std::optional<common::Frustum> frustum_;
  FrontierBlacklist blacklist_{1.0, 30.0};
  std::vector<FrontierCluster> clusters_;
  // Viewpoints by cluster cell set, from the previous cycle (FUEL keeps an
  // unchanged cluster's viewpoints too).
  struct CachedViewpoints {
    std::vector<std::size_t> cells;
    std::vector<Viewpoint> viewpoints;
  };
  std::vector<CachedViewpoints> cache_, next_cache_;

  env::Trajectory trajectory_;  // the current plan; t = 0 at trajectory_start_
  double trajectory_start_ = 0.0;
  std::optional<Viewpoint> target_;
  std::vector<std::size_t> target_cells_;
  std::string replan_reason_;
  std::uint64_t cycle_ = 0;
  int failed_cycles_ = 0;
  int start_recoveries_ = 0;
};

}  // namespace peacock::planners
