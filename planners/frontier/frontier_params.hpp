#pragma once

#include <string>
#include <vector>

#include "env/core/yaml_fields.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {

/// How the next target viewpoint is chosen among the clusters' viewpoints.
enum class TargetChoice {
  nearest,    // classic frontier exploration (Yamauchi 1997): the shortest path
  fuel_cost,  // FUEL's greedy cost (Zhou et al. 2021, Eq. 6 without the tour):
              // max(path length / v_max + w_dir * heading change, yaw change / yaw-rate limit)
};

const char* toString(TargetChoice choice);

/// Parameters of the frontier baseline. Defaults are FUEL's published configuration
/// (fuel_planner/exploration_manager/launch/algorithm.xml: 0.1 m map, 4.5 m sensing range),
/// scaled to this benchmark's 0.5 m map and 15 m camera where a length or a cell count depends
/// on them; docs/planners/frontier.md gives each source. YAML keys are exactly
/// the field names.
struct FrontierParams {
  // --- Clusters ---
  // Smallest cluster kept, in cells. FUEL cluster_min = 100 cells of a 0.1 m map: a frontier is
  // a surface, so that is 1 m^2, which is 4 cells of 0.5 m.
  int cluster_min_cells = 4;
  // m: a cluster with a cell farther than this (horizontally) from its mean is split in two
  // along its principal horizontal axis, recursively. FUEL cluster_size_xy = 2 m.
  double cluster_split_distance = 2.0;

  // --- Viewpoints (rings around the cluster mean, at its height) ---
  // m, the ring radii. FUEL candidate_rmin/rmax = 1.5/2.5 m with a 4.5 m sensing range; scaled
  // by the camera range ratio 15 / 4.5, so a cluster fills the same share of the view.
  double viewpoint_radius_min = 5.0;
  double viewpoint_radius_max = 8.3;
  int viewpoint_radius_count = 4;  // FUEL candidate_rnum = 3 steps: 4 radii, ends included
  // m, rings tried for a cluster that gets no viewpoint on the rings above: FUEL's own
  // candidate_rmin/rmax, unscaled. An addition: in a corridor 3 m wide the scaled rings lie in
  // the walls (docs/scenarios.md "A narrow corridor"). viewpoint_fallback_radius_max 0 = no
  // fallback.
  double viewpoint_fallback_radius_min = 1.5;
  double viewpoint_fallback_radius_max = 2.5;
  int viewpoint_angle_count = 24;  // FUEL candidate_dphi = 15 deg
  // Headings tried per viewpoint position (evenly spaced, plus the mean direction to the
  // cluster, which is FUEL's only one); the one seeing most cluster cells is kept.
  int viewpoint_yaw_count = 24;
  // A viewpoint must see more than this many cluster cells. FUEL min_visib_num = 15 cells of
  // its 0.3 m down-sampled cluster; scaled by area to 0.5 m cells: 15 * (0.3 / 0.5)^2 = 5.4.
  int min_visible_cells = 5;
  // Per cluster, the best viewpoints kept as targets: at most this many, each seeing at least
  // viewpoint_decay times the best one's count. FUEL top_view_num = 15, max_decay = 0.8.
  int viewpoints_per_cluster = 15;
  double viewpoint_decay = 0.8;
  // m added to the vehicle radius for paths and the start (planners/common ValidityParams;
  // 0.1 as Peacock's safety margin).
  double clearance = 0.1;
  // m added to the vehicle radius for viewpoints, where the vehicle comes to rest. An addition:
  // with 0.1 a viewpoint 0.25 m above the top of wall w102 passed (a 0.8 m wall off the 0.5 m
  // lattice: rays through the 10 cm strips beside it left its top cells free in the map) and
  // the vehicle hit the wall. 0.35 (a 0.7 m sphere) reaches a second cell layer. Paths keep
  // `clearance`: a larger one makes the start invalid right after take-off (cells above and
  // below the vehicle that the 45 deg camera never sees).
  double viewpoint_clearance = 0.35;
  // Whether a ray to a cluster cell is blocked by unknown cells on the way (FUEL's
  // FrontierFinder::countVisibleCells: an unknown cell breaks visibility), or only by occupied
  // ones (NBVP's gain). docs/planners/frontier.md compares the two on the maze.
  bool viewpoint_unknown_blocks = true;

  // --- Target choice and path ---
  TargetChoice target_choice = TargetChoice::fuel_cost;
  double w_dir = 1.5;  // s/rad, FUEL exploration/w_dir
  // OMPL planners tried per cycle at most (cheapest lower bound first); each failure
  // blacklists its viewpoint.
  int max_path_attempts = 6;
  std::string path_planner = "rrtconnect";  // "rrtconnect" or "rrtstar" (planners/common)
  int path_iterations = 2000;               // OMPL iteration budget per attempt

  // --- Replanning (FUEL fsm thresholds) ---
  double check_interval = 0.5;      // s between plan() calls while a trajectory is followed
  double replan_time_to_end = 0.5;  // s: replan when less remains (FUEL thresh_replan1)
  // s: replan at least this often. FUEL thresh_replan3 is 1.5 s; 3 s was chosen by the tuning
  // protocol on the project's own worlds (results/tuning/tuning.md, docs/fair_baselines.md "Fair
  // baselines").
  double replan_period = 3.0;
  // Replan when this share of the target cluster's cells stopped being frontier, once the
  // trajectory has run covered_min_time. FUEL min_view_finish_fraction = 0.2, thresh_replan2.
  double covered_fraction = 0.2;
  double covered_min_time = 0.5;

  // --- Failure handling (additions: FUEL retries forever) ---
  double blacklist_duration = 30.0;  // s a viewpoint that no path reached stays excluded
  double blacklist_radius = 1.0;     // m around it
  // Consecutive cycles in which no path to any target was found before the episode ends
  // planner_failed; between them the vehicle holds for hold_duration.
  int max_failed_cycles = 10;
  double hold_duration = 0.5;
  // When the vehicle's own position is not valid for the path planner (unknown cells in its
  // safety sphere: right after take-off the space behind the camera was never seen), it yaws
  // in place by this step to see it; after max_start_recoveries in a row, planner_failed.
  double recovery_yaw_step_deg = 90.0;
  int max_start_recoveries = 8;
};

/// Every problem with params (empty when valid).
/// Every parameter of FrontierParams, declared once: key, member, range, doc line
/// (param_table.hpp).
const ParamTable<FrontierParams>& frontierParamTable();

/// The table's range checks, then the rules between parameters.
std::vector<ParamProblem> validate(const FrontierParams& params);

/// Reads every field of FrontierParams through frontierParamTable() from fields (absent keys keep
/// the defaults), rejects unknown keys (fields.finish()) and invalid values (InputError naming the
/// first bad field and listing every problem).
FrontierParams frontierParamsFromYaml(env::YamlFields& fields);

}  // namespace peacock::planners
