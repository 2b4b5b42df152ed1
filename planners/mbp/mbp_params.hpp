#pragma once

#include <vector>

#include "env/core/yaml_fields.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {

/// Parameters of the MBP baseline: the motion-primitives-based exploration planner of
/// Dharmadhikari et al. (ICRA 2020), defaults from ntnu-arl/mbplanner_ros
/// mbplanner/config/mbplanner_config.yaml (MBParams, RobotParams, SensorParams) unless marked
/// ADDITION. YAML keys are exactly the field names (docs/planners/mbp.md "MBP baseline and the
/// LiDAR").
struct MbpParams {
  // --- Tree of constant-acceleration motion primitives ---
  int levels = 7;                // MBParams iterations
  double primitive_time = 1.5;   // s, MBParams t
  double step_time = 0.25;       // s, MBParams dt: states are integrated and checked per step
  int first_level_samples = 15;  // MBParams sample_steps (a quarter of them around exp. dir.)
  int later_level_samples = 2;   // MBParams later_iter_samples: children per node below level 1
  // Levels after the first with later_level_samples children (MBParams branch_limit 4: levels
  // 2..5); deeper levels get one child per node.
  int branch_limit = 4;
  // m/s^2, horizontal magnitude in [0, this] (ay_max). 0 = the scenario's max_acceleration,
  // as every planner plans with (docs/fair_baselines.md): MBParams' 2.0 went with
  // the authors' robot and its v_max 1.75 m/s. A value > 0 may only lower the scenario's.
  double max_acceleration = 0.0;
  double max_vertical_acceleration = 0.3;  // m/s^2, |az| bound (az_min/az_max)
  double acceleration_cone = 1.7;          // rad, children's heading around the parent's (a_cone)
  double vertical_cone = 0.8;              // m/s^2, children's az around the parent's (mbtree.cpp)
  // m/s, speed clip. 0 = the scenario's max_speed (MBParams v_max 1.75 was the authors' robot);
  // a value > 0 may only lower it.
  double max_speed = 0.0;
  // Steps a primitive must keep before a collision or unknown cell, else it is rejected
  // (MBParams min_edge_length 3); at the last level an unknown cell only truncates.
  int min_edge_steps = 3;
  int max_sampling_iters = 90;          // rejected draws per node before giving up (x4 level 1)
  double min_vertex_separation = 0.25;  // m, from level 3 on (MBParams)
  bool x_bias = true;                   // MBParams x_bias: one first-level sample along world +x
  // --- Vehicle against the map ---
  // m added to the scenario's vehicle radius: 0.35 + 0.35 = 0.7 m, the half width of MBP's
  // RobotParams size 1.4 x 1.4 x 0.8 m box.
  double clearance = 0.35;
  // m, cells closer to the centre than this block when unknown (occupied cells block within
  // the whole vehicle sphere). ADDITION: MBP blocks unknown in its whole box; a LiDAR's
  // +-15 deg beams leave cells right above and below the vehicle unknown (README: 0.7 mapped
  // half as much in the first 60 s of the maze). 0 = the scenario's vehicle radius; setup()
  // refuses less, which let the vehicle into a wall it had not seen (docs/scenarios.md "A narrow
  // corridor": 0.25 crashed into one beside the ball).
  double unknown_radius = 0.0;
  double local_box_xy = 20.0;  // m, half size of the local box around the root (Local min/max)
  double local_box_z = 3.0;    // m
  // --- Volumetric gain (MBParams *_voxel_gain, SensorParams resolution) ---
  double gain_unknown = 50.0;
  double gain_free = 1.0;
  double gain_occupied = 0.0;
  double gain_azimuth_step_deg = 5.0;    // deg between gain rays (VLP16 resolution[0])
  double gain_elevation_step_deg = 3.0;  // deg (VLP16 resolution[1])
  double gain_range = 0.0;        // m, 0 = the scenario sensor's max_range (MBP's VLP16: 20 m)
  double cluster_range = 1.0;     // m, interior vertices this close share one gain (kdtree_range)
  double min_path_length = 0.15;  // m, shorter branches are not candidates (min_path_length)
  // --- Braking safety (mbtree.cpp predict_hit) ---
  double braking_deceleration = 0.0;  // m/s^2, 0 = max_acceleration (MBP: a_tot_max = ay_max)
  double braking_step = 0.05;         // s between checked braking states
  // --- Execution ---
  // m of the best branch flown per cycle. mbplanner_ros: 10; 5 was chosen by the tuning protocol
  // on the project's own worlds (results/tuning/tuning.md, docs/fair_baselines.md "Fair
  // baselines").
  double max_traverse_length = 5.0;
  // s before the executed segment's end at which the next tree is planned from that end.
  // ADDITION: MBP's control interface replans when the robot nears the end of the segment.
  double replan_lead_time = 0.5;
  // --- Global re-positioning (ADDITION: MBP's is triggered by hand) ---
  // Cycles in a row whose best branch sees no unknown cell before the global planner runs.
  // (3 before 2026-12-21; 6 was chosen by the tuning protocol, results/tuning/tuning.md.)
  int global_trigger_cycles = 6;
  double global_distance_decay = 0.01;  // 1/m, frontier value = gain * exp(-decay * distance)
  double graph_link_range = 6.0;        // m, graph vertices this close are linked if free
  // --- Stuck at rest ---
  double hold_duration = 0.5;  // s held at rest before retrying with new samples
  int max_failed_cycles = 6;   // cycles in a row at rest without any move before giving up
};

/// The most vertices the tree can have: first_level_samples x later_level_samples^branching
/// x (1 + the levels after), branching = min(branch_limit, levels - 1).
double maxTreeVertices(const MbpParams& params);

/// Every parameter of MbpParams, declared once: key, member, range, doc line (param_table.hpp).
const ParamTable<MbpParams>& mbpParamTable();

/// The table's range checks, then the rules between parameters.
std::vector<ParamProblem> validate(const MbpParams& params);

/// Reads every key of `fields` through mbpParamTable() (an unknown key is an error), then
/// validate(); throws
/// env::InputError naming the file, line and field on a problem.
MbpParams mbpParamsFromYaml(env::YamlFields& fields);

}  // namespace peacock::planners
