#pragma once

#include <string>
#include <vector>

#include "env/core/yaml_fields.hpp"
#include "planners/common/waypoint_execution.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {

/// Parameters of the RRT / RRT* receding-horizon next-best-view baselines (Bircher et al.,
/// "Receding Horizon Next-Best-View Planner for 3D Exploration", ICRA 2016, and its released
/// nbvplanner; RRT* as in ETH's mav_active_3d_planning). NBVP's interface_nbvp_rotors
/// exploration.yaml was set for 0.2 m/s and a 5 m sensor; the lengths below are scaled to the
/// scenario's 5 m/s and 15 m camera (docs/planners/rrt.md gives the sweep
/// behind them). YAML keys are exactly the field names.
struct RrtParams {
  // --- Tree ---
  // m, longest edge. NBVP tree/extension_range 1.0, mav_active_3d_planning max_extension_range
  // 1.5; scaled with the sensor range (5 -> 15 m): 3 m.
  double extension_range = 3.0;
  // Nodes the tree must have before the best branch is taken (NBVP tree/initial_iterations:
  // its counter counts nodes added, re-inserted ones included, not samples drawn).
  int initial_nodes = 15;
  // Nodes beyond which, with no positive gain yet, the planner reports no_informative_move
  // (NBVP tree/cuttoff_iterations).
  int cutoff_nodes = 200;
  // Samples drawn per cycle at most (an ADDITION: NBVP samples until it has the nodes, which
  // never ends when no edge can be grown; this bounds the cycle by a count).
  int max_samples = 5000;
  // m added to PlannerContext::vehicle_radius for the tree's vehicle sphere (NBVP checks a
  // 0.5 x 0.5 x 0.3 m box plus a 0.5 m overshoot; we check the scenario's sphere plus this).
  double clearance = 0.1;
  // m between checked points along an edge; 0 = half the map resolution.
  double motion_step = 0.0;

  // --- Gain (NBVP gain/*) ---
  // m, radius of the gain volume inside the sensor's view; 0 = the scenario sensor's max_range
  // (the camera's 15 m), as frontier and mbp score views. NBVP's gain/range 1.5 is a value for
  // its 5 m sensor and 0.2 m/s; 4.5 m (that, x3) before 2026-12-21 left rrt a third of the
  // camera's reach (docs/fair_baselines.md).
  double gain_range = 0.0;
  double gain_unknown = 1.0;   // NBVP gain/unmapped
  double gain_free = 0.0;      // NBVP gain/free
  double gain_occupied = 0.0;  // NBVP gain/occupied
  // NBVP gain/degressive_coeff per edge length: value(n) = value(parent) +
  // gain(n) * exp(-lambda_per_extension * d(n) / extension_range), d the path length from the
  // root. NBVP's 0.5 /m with its 1 m extension_range is 0.5 per edge; as a ratio it scales with
  // the tree's length scale (a fixed 0.5 /m at 3 m edges discounted the first edge by
  // e^-1.5 = 0.22 instead of NBVP's e^-0.5 = 0.61).
  double lambda_per_extension = 0.5;

  // --- Execution ---
  // continuous: fly through the executed prefix's end at speed and plan the next cycle from the
  // moving reference there (NBVP's constant-speed execution); stop_and_go: to rest at its end,
  // the next cycle replan_lead_time before (the executor before 2026-12-21, a labelled variant).
  // planners/common/waypoint_execution.hpp; docs/fair_baselines.md.
  common::ExecutionPattern execution = common::ExecutionPattern::continuous;
  // m of the best branch flown per cycle; 0 = its first edge, as NBVP executes.
  double execute_length = 0.0;
  // s before the end of a trajectory that rests at the prefix's end (stop_and_go, or a forced
  // rest when continuous) at which the next cycle plans, from the moving reference. 0 is NBVP's
  // stop at every executed vertex; 0.3 s mapped 31% more of the maze by 140.24 s with
  // stop_and_go (median of 3 seeds, README sweep). At most half the trajectory.
  double replan_lead_time = 0.3;
  // true: plan from the previous plan's reference (position and derivatives), so the reference
  // stays continuous in dynamic mode; false: from the measured state.
  bool anchor_at_reference = true;

  // --- Infeasible cycles (an ADDITION: NBVP stops at every vertex, so it never plans from a
  // moving state) ---
  // A cycle from a moving start with no acceptable trajectory brakes to rest along the current
  // velocity (checked against the map and the limits) and replans from rest. From rest, a
  // cycle with no valid start, no tree or no acceptable trajectory holds for hold_duration and
  // retries with the next cycle's samples; after this many such cycles in a row the episode
  // ends no_feasible_move.
  int max_infeasible_cycles = 5;
  double hold_duration = 0.5;  // s at rest between retries from rest
  // deg. A cycle from rest whose tree has no edge at all turns in place by this step instead
  // of holding: the camera then sees more of the space around the vehicle. This stands in for
  // NBVP's initialisation motion, a full turn before its first plan (nbvplanner's exploration
  // node). Without it, a start yawed 30-45 deg off the map grid grew no edge (README). 0 holds,
  // as before 2026-12-18.
  double recovery_yaw_step_deg = 90.0;

  // Yaws a vertex's gain is evaluated at (evenly spaced from its drawn yaw); the best one is its
  // yaw. 0 = by kind: 1 for rrt (NBVP draws one yaw per vertex), 4 for rrtstar
  // (mav_active_3d_planning's yaw-planning evaluator: the best of several directions).
  int yaw_samples = 0;

  // --- RRT* only ---
  // OMPL RRTstar's rewire factor (OMPL default 1.1); neighbours are the r-nearest, r no larger
  // than extension_range (mav_active_3d_planning: max_rewire_range 1.6 for 1.5 m extension).
  double rewire_factor = 1.1;
  // true: parents are chosen and neighbours rewired on the exploration value
  // (planners/rrt/value_rewiring.hpp), as mav_active_3d_planning's RRTStar does, among the
  // rewire_neighbours nearest vertices within extension_range + 0.1 m (its max_rewire_range
  // default); false: OMPL's RRT* rewiring on path length only (before 2026-12-21, a labelled
  // variant: it made rrtstar a second draw of rrt).
  bool value_rewiring = true;
  int rewire_neighbours = 10;  // mav_active_3d_planning n_neighbors
};

/// Every parameter of RrtParams, declared once: key, member, range, doc line (param_table.hpp).
const ParamTable<RrtParams>& rrtParamTable();

/// The table's range checks, then the rules between parameters.
std::vector<ParamProblem> validate(const RrtParams& params);

/// Reads every key of `fields` through rrtParamTable() (an unknown key is an error), then
/// validate(); throws env::InputError naming the file, line and field on a problem.
RrtParams rrtParamsFromYaml(env::YamlFields& fields);

}  // namespace peacock::planners
