#pragma once

#include <string>
#include <vector>

#include "env/core/yaml_fields.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {

/// What an occupied (or otherwise blocked) second-step point kills.
enum class SecondStepOccupied {
  whole_candidate,  // literal Algorithm 1: score(row, col) = 0 for the parent first step
  branch_only,      // only that branch's contribution is dropped; the first step still counts
};

const char* toString(SecondStepOccupied mode);

/// What a first step whose sampled peak speed or acceleration exceeds a checked limit becomes.
enum class LimitRule {
  time_scale,  // its duration is stretched (and its end speed may drop) until it is within
  kill,        // it is blocked: the behaviour before time scaling existed, bunch for bunch
};

const char* toString(LimitRule rule);

/// How Table 2's "Max Velocity v = 5 m/s (Ours)" is read.
enum class SpeedIs {
  nominal,  // it is v of Eq. 4-5: steps end at v and cover vT; turns and climbs peak above it
  peak,     // it bounds every first step's peak speed: the whole bunch is slowed uniformly
};

const char* toString(SpeedIs reading);

/// Parameters of the Peacock planner (Lee, Choi, Myung: "Peacock Exploration", Section 3 and
/// Table 2). Angles are in degrees as in the paper; every default is the paper's value where it
/// gives one, otherwise a documented choice. YAML keys are exactly the field names.
//
/// What the paper leaves open (Section 3.1, Table 2) and where each reading lives here:
///  - whether v = 5 m/s is the nominal speed of Eq. 4 or the vehicle's peak speed: speed_is;
///  - T: never given. Eq. 4-5 as printed mix vT (x, y) and v (z, second step); only T = 1 s makes
///    both agree. The default (1.5 s, with a nominal 4 m/s) is the tuning protocol's; we use vT;
///  - the steps' end velocities: Section 3.1 says the linear systems fix "position, velocity,
///    acceleration, and jerk constraints at the time T" but gives only positions. We end every
///    step at speed v along its horizontal heading with zero acceleration and jerk (so the next
///    cycle's first step continues it, and the second steps can hold z); a time-scaled step
///    (limit_rule) may end slower, at one of speed_levels speeds. No parameter switches the
///    direction: ending at rest would make every cycle stop-and-go by construction;
///  - whether the trajectories respect any speed or acceleration limit: not stated. The checks
///    and limit_rule below are this harness's additions.
struct PeacockParams {
  // --- Bunch geometry (Eq. 4-5) ---
  // m/s, v, and s, T. Table 2 gives "Max Velocity v = 5 m/s (Ours)" and no T. 5 m/s stays the
  // scenario's vehicle.max_speed, the peak every step keeps; the nominal 4 m/s and T = 1.5 s
  // were chosen by the tuning protocol on the project's own worlds over {5, 4} x {1, 1.5}
  // (results/tuning/tuning.md, docs/fair_baselines.md). {speed: 5, period: 1} is
  // the reading with v nominal and the only T that makes Eq. 4-5 agree (the paper suite's
  // peacock-v5-t1). We use vT in all three axes.
  double speed = 4.0;
  double period = 1.5;
  // The paper's v read as the nominal speed (default: Eq. 4 uses v as the step's speed) or as
  // the peak. peak: the bunch is time-scaled as a whole, v' = speed / s and T' = period * s,
  // by the smallest s >= 1 at which no first step (either start) peaks above speed: the
  // geometry (vT = speed x period) is the paper's, every speed is divided by s and every
  // acceleration by s^2 (at Table 2 values s = 1.70: cruise at 2.94 m/s). Our reading, since
  // the paper does not say; limit_rule still applies to what remains above a limit.
  SpeedIs speed_is = SpeedIs::nominal;
  int yaw_count = 9;           // Table 2 "Columns (psi_i) 9"
  double yaw_min_deg = -60.0;  // Table 2 [-60, 60]
  double yaw_max_deg = 60.0;
  int pitch_count = 9;           // Table 2 "Rows (theta_j) 9"
  double pitch_min_deg = -40.0;  // Table 2 [-40, 40]
  double pitch_max_deg = 40.0;
  // The first step from rest (first cycle, after a recovery) lasts this many periods: covering
  // vT from rest within T needs peak speeds near 2v and accelerations a dynamic vehicle
  // cannot track (it fell 2 m behind and hit the ground). An addition; 1 = the same T.
  double rest_start_period_factor = 2.0;
  int branch_count = 7;           // Table 2 "Branches 7"
  double branch_min_deg = -27.0;  // Table 2 [-27, 27], relative to the first step's heading
  double branch_max_deg = 27.0;
  // m between sample points along each trajectory (arc length). 0 = the map resolution from
  // the PlannerContext (Table 2: 0.5 m), so one point per voxel along the path.
  double sample_spacing = 0.0;

  // --- Scoring (Algorithm 1) ---
  unsigned search_depth = 15;  // Table 2 "OctoMap Search Depth 15 level" (1 m cells at 0.5 m)
  // a and b (b > a, "user-defined"; the paper gives no values). a = 1, b = 2: an unknown point
  // is worth two free ones, so paths into unknown space win, yet a path through known free
  // space still scores > 0 and the vehicle keeps moving rather than recovering. Small integers
  // also keep every score an exact integer in double arithmetic, so ties (which the median
  // rule of lines 11-13 resolves) are detected exactly and deterministically.
  double score_free = 1.0;     // a
  double score_unknown = 2.0;  // b
  SecondStepOccupied second_step_occupied = SecondStepOccupied::whole_candidate;

  // --- Safety (additions to the paper; design.md explains why each is needed) ---
  // A point is blocked if any occupied cell at safety_search_depth intersects the ball of radius
  // vehicle_radius + safety_margin around it (exact cell-ball test, not just the centre line).
  bool safety_check = true;
  double safety_margin = 0.1;  // m, added to PlannerContext::vehicle_radius
  // Octree depth of the cells the safety ball is tested against. 16 = the map's own 0.5 m
  // voxels: at the scoring depth 15 (1 m cells) the ball inflates obstacles by up to a further
  // metre, which closes the 4 m passages under the maze's upper-blocked walls (design.md).
  unsigned safety_search_depth = 16;
  // true: an unknown first-step point blocks its candidate like an occupied one. An ADDITION to
  // the paper, on by default because the literal reading (false) crashes into an unseen wall
  // within 2 s on the maze (docs/reproduction.md "Reproduction"; design.md saw the same).
  bool unknown_first_step_blocks = true;
  // true: an unknown cell inside a first-step point's safety ball blocks it too. An ADDITION:
  // a 0.8 m wall seen from one side leaves its far half unknown, and a vehicle later flying
  // along that unseen face passed the occupied-only ball test and touched the wall.
  bool unknown_in_safety_ball_blocks = true;
  // Points outside the union of PlannerContext::flight_volume boxes are blocked like occupied
  // ones (the maze is open to the sky). An empty flight volume means no limit.
  bool flight_volume_check = true;
  // true: a first step whose peak acceleration exceeds the scenario's vehicle.max_acceleration
  // (PlannerContext::max_acceleration) is time-scaled within it or blocked (limit_rule). An
  // ADDITION: with T = 1 s at 5 m/s the paper's bunch asks up to 33 m/s^2 (a 60 deg turn or a
  // 40 deg climb within one second), which no real quadrotor tracks; the dynamic vehicle fell
  // behind such references and hit the ground. Off reproduces the paper's bunch unfiltered.
  bool acceleration_check = true;
  // true: a first step whose peak speed exceeds the scenario's vehicle.max_speed
  // (PlannerContext::max_speed) is time-scaled within it or blocked (limit_rule). An ADDITION:
  // the nominal speed v <= max_speed is checked at setup, but a minimum-snap first step that
  // turns or climbs overshoots v between its ends (up to 5.35 m/s among the candidates within
  // 10 m/s^2 at v = 5 m/s, 8.5 m/s without the acceleration check). Off reproduces the paper's
  // bunch unfiltered.
  bool speed_check = true;
  // What a first step above a checked limit (acceleration_check, speed_check) becomes. An
  // ADDITION (the paper has no limits). time_scale (default): the step keeps its end point and
  // heading, and its duration is stretched, up to time_scale_max times the nominal one, to the
  // shortest that is within both limits; its end speed may drop to one of speed_levels levels
  // (v k / speed_levels, k = 1..speed_levels), the level whose shortest duration plus the time
  // the lost speed costs afterwards ((v - u)^2 / (2 a_max v), regaining v at max_acceleration)
  // is least. Its second steps start from that end state. At v = max_speed every turning or
  // climbing cruise step exceeds a limit, so with kill the cruise bunch keeps one candidate
  // (straight and level) and each turn costs a brake and a start from rest (issue 23 item 8).
  // kill: such a step is blocked, exactly the bunch before time scaling existed.
  LimitRule limit_rule = LimitRule::time_scale;
  // Number of moving start/end speed levels with time_scale (a step ending slower than v makes
  // the next cycle start from that level's precomputed bunch). 5 at v = 5 m/s: 1 m/s apart. The
  // bunch is still precomputed once; it holds (speed_levels + 1) first-step sets.
  int speed_levels = 5;
  // Longest stretch of a first step's nominal duration (T moving, rest_start_period_factor x T
  // from rest). 3: at Table 2 values every cruise step fits within 10 m/s^2 and 5 m/s by 2.9 T
  // even ending at v; a step that does not fit is blocked as with kill.
  double time_scale_max = 3.0;
  // true: a candidate is blocked unless the straight stopping path beyond its first step (the
  // recovery brake from cruise speed: v * recovery_brake_duration / 2 along the end velocity)
  // passes the same tests as a first-step point; those points add nothing to the score. An
  // ADDITION: a first step that ends at 5 m/s facing a wall 0.5 m away passes every point test
  // yet leaves no way to stop, and the vehicle hit the wall on the next cycle.
  bool stopping_path_check = true;

  // --- Receding horizon and recovery ---
  // true: each plan starts from where the previous reference is now (position, velocity),
  // so the chained reference stays continuous and the controller absorbs tracking error;
  // false: from the vehicle's true state. Identical in kinematic mode. An addition: the paper
  // does not say.
  bool anchor_at_reference = true;
  // (There is no replan lead time: replanning before a first step ends would start the next
  // step from the boundary state of the old one, not from where the reference is, and the
  // reference jumped at every switch. Each plan is tracked to its end.)
  // When every candidate scores 0: brake to rest, then yaw in place by this step (positive =
  // counter-clockwise). 45 deg is less than the camera's 60 deg horizontal FoV, so consecutive
  // views overlap, and 8 steps make a full turn.
  double recovery_yaw_step_deg = 45.0;
  // true: a vehicle still moving when every candidate scores 0 first only brakes to rest and
  // re-plans from rest, yawing only if that also scores 0. An addition: the rest bunch's
  // longer first step can turn up to 60 deg within max_acceleration, which the cruise bunch
  // cannot, so a sharp corner costs a stop rather than a blind 45 deg yaw.
  bool recovery_stop_first = true;
  // true: the first yaw of a recovery turns toward the side (left or right half-plane within
  // recovery_probe_range) with more unknown space in view, and later steps keep that sense;
  // false: always counter-clockwise. An addition: with one fixed sense a vehicle at a corridor
  // end that must turn clockwise turned the long way round, back into explored space.
  bool recovery_toward_unknown = true;
  double recovery_probe_range = 10.0;    // m
  double recovery_yaw_duration = 1.0;    // s per yaw step (peak rate 35/16 * step / duration)
  double recovery_brake_duration = 1.0;  // s to brake from the current velocity to rest
  // Consecutive recoveries after which a further all-zero cycle reports no_informative_move.
  // 8 x 45 deg = one full turn without finding anything.
  int max_consecutive_recoveries = 8;
  // true: before each recovery yaw, probe heights (every recovery_height_step, nearest first,
  // up to recovery_probe_range away, within the flight volume) along a clear vertical path and
  // move there, at rest and within the limits, if the rest bunch scores > 0 at that height with
  // the current heading. An ADDITION: the old recovery (false) only yaws at the vehicle's own
  // height, so a vehicle stopped before a wall it must climb over or duck under (the maze's
  // lower- and upper-blocked walls: 3.2 m is the most one 40 deg step climbs) turned back.
  bool recovery_change_height = true;
  double recovery_height_step = 0.5;  // m, the map resolution of Table 2
};

/// The paper's literal Algorithm 1: the defaults with every addition that blocks candidates or
/// changes the recovery switched off (unknown first-step points, unknown cells in safety balls,
/// the stopping path, the acceleration and speed checks, stop-first and toward-unknown recovery).
/// The safety ball and the flight volume stay on: without them the vehicle leaves the maze or clips
/// walls at once. scripts/reproduce.sh's "literal" variant is the same set.
PeacockParams literalAlgorithm1Params();

/// Every parameter of PeacockParams, declared once: key, member, range, doc line
/// (param_table.hpp).
const ParamTable<PeacockParams>& peacockParamTable();

/// Every problem with params (empty when valid): the table's range checks, then the rules
/// between parameters.
std::vector<ParamProblem> validate(const PeacockParams& params);

/// Reads every field of PeacockParams through peacockParamTable() (absent keys keep the
/// defaults), rejects unknown keys (fields.finish()) and invalid values (InputError naming the
/// first bad field and listing every problem).
PeacockParams peacockParamsFromYaml(env::YamlFields& fields);

}  // namespace peacock::planners
