#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensor_params/depth_camera_params.hpp"
#include "env/sensor_params/lidar_params.hpp"
#include "env/sensor_params/sensor_kind.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "env/trajectory/trajectory.hpp"
#include "env/trajectory/vehicle_state.hpp"

namespace peacock::planners {

/// Outcome of one planning cycle (after OMPL's PlannerStatus: a value, not a bool).
enum class PlanStatus {
  ok,                   // trajectory is a move to track
  recovery,             // trajectory is a recovery manoeuvre (e.g. yaw in place)
  no_informative_move,  // nothing left worth exploring: the episode ends exploration_complete
  // Informative moves may exist but every candidate is infeasible (blocked, over a limit):
  // the episode ends no_feasible_move, which tables count apart from exploration_complete.
  no_feasible_move,
  failed,  // the planner could not produce anything: planner_failed
};

const char* toString(PlanStatus status);

/// Everything fixed for one episode.
struct PlannerContext {
  env::Aabb map_bounds;                  // where mapped volume is counted (maze: 90 x 90 x 8 m)
  std::vector<env::Aabb> flight_volume;  // union of boxes the vehicle may fly in
  env::Aabb goal_region;                 // reaching it ends the episode goal_reached
  double vehicle_radius = 0.35;          // m, collision sphere
  double max_speed = 5.0;                // m/s, same limit for every planner
  double max_acceleration = 10.0;  // m/s^2, peak reference acceleration, same for every planner
  double map_resolution = 0.5;     // m
  double max_yaw_rate = 3.141592653589793;  // rad/s, the yaw policy's rate limit
  // The scenario's mapping sensor and both sensors' settings (the camera's FoV, range, mount;
  // the LiDAR's beams and range). Gains follow `sensor`: mbp's rays, and rrt's, rrtstar's and
  // frontier's view volume (common::Frustum::fromSensor). Peacock's score has no sensor model.
  env::SensorKind sensor = env::SensorKind::camera;
  env::DepthCameraParams camera;
  env::LidarParams lidar;
  std::uint64_t seed = 0;  // for planners that sample; derived from the episode seed
};

/// Everything that changes between cycles. The map is read-only for the planner.
struct PlanRequest {
  const env::VehicleState& state;
  const env::OccupancyMap& map;
  double sim_time = 0.0;  // s since the end of take-off
  // Where the previous plan's reference is now (null on the first cycle). In kinematic mode it
  // equals the state; in dynamic mode a planner may anchor here to keep the reference
  // continuous and leave the tracking error to the controller.
  const env::ReferenceSample* reference = nullptr;
};

/// Counters a planner reports for each cycle; CPU time is measured by the runner.
struct PlanStats {
  std::uint64_t candidates_evaluated = 0;
  std::uint64_t map_lookups = 0;
  // Planner-specific counters of this cycle, by name (tree_nodes, rays_cast, frontier_cells,
  // best_gain, ...). The runner records each as total, mean and max over the episode's cycles.
  std::vector<std::pair<std::string, double>> counters;
};

struct PlanResult {
  PlanStatus status = PlanStatus::failed;
  env::Trajectory trajectory;  // world frame, starts at the current state, t = 0 is now
  double replan_after = 0.0;   // s of trajectory time after which the runner asks again
  PlanStats stats;
  std::string message;  // why, when status is not ok
};

/// The vehicle limits a planner plans with after setup(). The harness's rule
/// (docs/fair_baselines.md "Fair baselines"): at its defaults every planner plans with the
/// scenario's vehicle.max_speed and vehicle.max_acceleration; a parameter may only lower one, in a
/// labelled variant, and setup() refuses one above the scenario's. The runner records these in
/// episode.json (planner.effective_limits), and PlannerLimits tests check every registered planner
/// at its defaults. Infinity: a variant that does not keep that limit (its check switched off).
struct PlannerLimits {
  double max_speed = 0.0;         // m/s, the reference's peak speed
  double max_acceleration = 0.0;  // m/s^2, the reference's peak acceleration magnitude
};

/// The context's limits as the shared trajectory code takes them (env/trajectory/smooth_path).
env::MotionLimits limitsOf(const PlannerContext& context);

/// The interface every planner implements (Peacock, RRT, RRT*, frontier).
/// Termination inside plan() must be by deterministic budgets (iterations, nodes), never by
/// the wall clock.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  /// Once per episode, before the first plan().
  virtual void setup(const PlannerContext& context) = 0;
  /// Once per cycle.
  virtual PlanResult plan(const PlanRequest& request) = 0;
  /// The limits it plans with; valid after setup().
  virtual PlannerLimits effectiveLimits() const = 0;
};

}  // namespace peacock::planners
