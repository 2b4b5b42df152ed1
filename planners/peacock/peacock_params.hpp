#pragma once

#include <string>
#include <vector>

#include "env/yaml_fields.hpp"
#include "planners/param_problem.hpp"

namespace peacock::planners {

/// What an occupied (or otherwise blocked) second-step point kills.
enum class SecondStepOccupied {
  whole_candidate,  // literal Algorithm 1: score(row, col) = 0 for the parent first step
  branch_only,      // only that branch's contribution is dropped; the first step still counts
};

const char* toString(SecondStepOccupied mode);

/// Parameters of the Peacock planner (Lee, Choi, Myung: "Peacock Exploration", Section 3 and
/// Table 2). Angles are in degrees as in the paper; every default is the paper's value where it
/// gives one, otherwise a documented choice. YAML keys are exactly the field names.
struct PeacockParams {
  // --- Bunch geometry (Eq. 4-5) ---
  double speed = 5.0;   // m/s, v: Table 2 "Max Velocity v = 5 m/s (Ours)"
  double period = 1.0;  // s, T. Eq. 4-5 as printed mix vT (x, y) and v (z, second step); with
                        // T = 1 s both readings agree, so 1 s is the paper's value. We use vT.
  int yaw_count = 9;    // Table 2 "Columns (psi_i) 9"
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
  // within 2 s on the maze (README "Reproduction"; design.md saw the same).
  bool unknown_first_step_blocks = true;
  // true: an unknown cell inside a first-step point's safety ball blocks it too. An ADDITION:
  // a 0.8 m wall seen from one side leaves its far half unknown, and a vehicle later flying
  // along that unseen face passed the occupied-only ball test and touched the wall.
  bool unknown_in_safety_ball_blocks = true;
  // Points outside the union of PlannerContext::flight_volume boxes are blocked like occupied
  // ones (the maze is open to the sky). An empty flight volume means no limit.
  bool flight_volume_check = true;
  // true: a candidate whose first step needs a peak acceleration above the scenario's
  // vehicle.max_acceleration (PlannerContext::max_acceleration) is blocked. An ADDITION: with
  // T = 1 s at 5 m/s the paper's bunch asks up to 33 m/s^2 (a 60 deg turn or a 40 deg climb
  // within one second), which no real quadrotor tracks; the dynamic vehicle fell behind such
  // references and hit the ground. Off reproduces the paper's bunch unfiltered.
  bool acceleration_check = true;
  // true: a candidate whose first step's peak speed exceeds the scenario's vehicle.max_speed
  // (PlannerContext::max_speed) is blocked. An ADDITION: the nominal speed v <= max_speed is
  // checked at setup, but a minimum-snap first step that turns or climbs overshoots v between
  // its ends (up to 5.35 m/s among the candidates within 10 m/s^2 at v = 5 m/s, 8.5 m/s
  // without the acceleration check). Off reproduces the paper's bunch unfiltered.
  bool speed_check = true;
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
};

/// The paper's literal Algorithm 1: the defaults with every addition that blocks candidates or
/// changes the recovery switched off (unknown first-step points, unknown cells in safety balls,
/// the stopping path, the acceleration and speed checks, stop-first and toward-unknown recovery).
/// The safety ball and the flight volume stay on: without them the vehicle leaves the maze or clips
/// walls at once. scripts/reproduce.sh's "literal" variant is the same set.
PeacockParams literalAlgorithm1Params();

/// Every problem with params (empty when valid).
std::vector<ParamProblem> validate(const PeacockParams& params);

/// Reads every field of PeacockParams from fields (absent keys keep the defaults), rejects
/// unknown keys (fields.finish()) and invalid values (InputError naming the first bad field and
/// listing every problem).
PeacockParams peacockParamsFromYaml(env::YamlFields& fields);

}  // namespace peacock::planners
