#include "planners/common/waypoint_execution.hpp"

#include <algorithm>
#include <stdexcept>

namespace peacock::planners::common {
namespace {

// How many legs (segments) env::smoothPath through `waypoints` from `start` has up to waypoint
// `index`: one per waypoint, but a first one at the start is skipped.
std::size_t legsTo(const std::vector<Eigen::Vector3d>& waypoints, const env::BoundaryState& start,
                   std::size_t index) {
  return index + 1 - (env::skipsFirstWaypoint(waypoints, start) ? 1 : 0);
}

// Trajectory time at the end of the first `legs` segments.
double timeAfter(const env::Trajectory& trajectory, std::size_t legs) {
  double t = 0.0;
  const std::vector<env::PolynomialSegment>& segments = trajectory.segments();
  for (std::size_t i = 0; i < legs && i < segments.size(); ++i) t += segments[i].duration;
  return t;
}

}  // namespace

const char* toString(ExecutionPattern pattern) {
  switch (pattern) {
    case ExecutionPattern::continuous:
      return "continuous";
    case ExecutionPattern::stop_and_go:
      return "stop_and_go";
  }
  return "?";
}

std::optional<ExecutionPattern> executionPatternFromString(std::string_view text) {
  if (text == "continuous") return ExecutionPattern::continuous;
  if (text == "stop_and_go") return ExecutionPattern::stop_and_go;
  return std::nullopt;
}

std::optional<ExecutionPlan> planExecution(
    const ExecutionRequest& request,
    const std::function<bool(const env::Trajectory&)>& acceptable) {
  if (request.executed.empty()) throw std::invalid_argument("planExecution: empty prefix");
  ExecutionPlan plan;

  if (request.pattern == ExecutionPattern::continuous) {
    std::vector<std::vector<Eigen::Vector3d>> continuations;
    if (!request.continuation.empty()) {
      continuations.push_back(request.continuation);
      if (request.continuation.size() > 1) continuations.push_back({request.continuation[0]});
    }
    const std::size_t look_ahead_from = continuations.size();
    const Eigen::Vector3d end = request.executed.back();
    const Eigen::Vector3d before = request.executed.size() > 1
                                       ? request.executed[request.executed.size() - 2]
                                       : request.start.position;
    const Eigen::Vector3d leg = end - before;
    if (request.look_ahead > 0.0 && leg.norm() > 1e-6) {
      for (const double fraction : {1.0, 0.5}) {
        continuations.push_back({end + leg.normalized() * (fraction * request.look_ahead)});
      }
    }
    for (std::size_t c = 0; c < continuations.size(); ++c) {
      std::vector<Eigen::Vector3d> waypoints = request.executed;
      waypoints.insert(waypoints.end(), continuations[c].begin(), continuations[c].end());
      // Timed to cruise through the prefix's end, turning to final_yaw by then.
      const std::size_t legs = legsTo(waypoints, request.start, request.executed.size() - 1);
      const env::SmoothPathOptions options{env::TimeAllocation::cruise, legs};
      env::Trajectory t = env::smoothPath(waypoints, request.start, request.start_yaw,
                                          request.final_yaw, request.limits, options);
      if (!acceptable(t)) {
        ++plan.rejected;
        continue;
      }
      plan.replan_after = timeAfter(t, legs);
      plan.used_look_ahead = c >= look_ahead_from;
      plan.trajectory = std::move(t);
      return plan;
    }
  }

  env::Trajectory t = env::smoothPath(request.executed, request.start, request.start_yaw,
                                      request.final_yaw, request.limits);
  if (!acceptable(t)) return std::nullopt;
  plan.rests_at_prefix_end = true;
  plan.replan_after = std::max(0.5 * t.duration(), t.duration() - request.lead_time);
  plan.trajectory = std::move(t);
  return plan;
}

}  // namespace peacock::planners::common
