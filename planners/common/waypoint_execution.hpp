#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "env/trajectory/trajectory.hpp"

namespace peacock::planners::common {

/// How a waypoint planner flies the part of its path it executes each cycle (docs/fair_baselines.md
/// "Fair baselines"). NBVP samples its executed edge at constant v_max, so at its 0.2 m/s it never
/// stopped in any way that mattered; a smooth path that ends at rest at every executed vertex
/// stops at every cycle.
enum class ExecutionPattern {
  // Through the executed prefix's end at speed, the path continuing past it (the rest of the
  // branch, else a straight look-ahead) to a rest point in checked space; the next cycle plans
  // from the moving reference as it passes the prefix's end. The default.
  continuous,
  // To rest at the prefix's end, the next cycle planning lead_time before it (the executor
  // before 2026-12-21; a labelled variant, so the effect of the pattern is visible).
  stop_and_go,
};

const char* toString(ExecutionPattern pattern);
/// "continuous" or "stop_and_go"; nullopt for anything else.
std::optional<ExecutionPattern> executionPatternFromString(std::string_view text);

struct ExecutionRequest {
  std::vector<Eigen::Vector3d> executed;      // the prefix flown this cycle (non-empty)
  std::vector<Eigen::Vector3d> continuation;  // the planned path beyond it (may be empty)
  // m: when no continuation fits, a straight extension past the prefix's end along its last
  // leg (this length, then half of it) is tried; 0 = none.
  double look_ahead = 0.0;
  env::BoundaryState start;
  double start_yaw = 0.0;
  std::optional<double> final_yaw;  // as env::smoothPath's
  env::MotionLimits limits;
  ExecutionPattern pattern = ExecutionPattern::continuous;
  // s before the end of a trajectory that rests at the prefix's end at which the next cycle
  // plans (at most half the trajectory), as the stop-and-go executor did.
  double lead_time = 0.0;
};

struct ExecutionPlan {
  env::Trajectory trajectory;
  double replan_after = 0.0;  // s of trajectory time
  // The trajectory comes to rest at the prefix's end: always with stop_and_go; with continuous
  // only when every continuation failed the caller's check (a forced rest).
  bool rests_at_prefix_end = false;
  bool used_look_ahead = false;  // the continuation was the straight look-ahead
  int rejected = 0;              // candidate trajectories the caller's check refused
};

/// The trajectory a waypoint planner hands over: the first candidate, in order, that
/// `acceptable` (the caller's map and limit check) takes. continuous: prefix + whole
/// continuation; prefix + its first point; prefix + look-ahead (full, half); then the prefix to
/// rest. stop_and_go: the prefix to rest only. The continuous candidates are timed to cruise
/// (env::TimeAllocation::cruise) and turn to final_yaw by the prefix's end, where the next cycle
/// takes over; the rests are timed as before 2026-12-21. Each is env::smoothPath from the start, so
/// the reference stays continuous in position and its derivatives, and every candidate ends at rest
/// in space the caller checked: if the next cycle finds nothing, flying on is safe.
/// nullopt: no candidate is acceptable. Throws std::invalid_argument on an empty prefix and as
/// env::smoothPath does.
std::optional<ExecutionPlan> planExecution(
    const ExecutionRequest& request, const std::function<bool(const env::Trajectory&)>& acceptable);

}  // namespace peacock::planners::common
