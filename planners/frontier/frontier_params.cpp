#include "planners/frontier/frontier_params.hpp"

#include <cmath>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

using Problems = std::vector<ParamProblem>;

void requireFraction(Problems& out, const char* field, double v) {
  if (!std::isfinite(v) || v <= 0.0 || v > 1.0) {
    out.push_back({field, "expected a number in (0, 1], got " + env::numberText(v)});
  }
}

// A [min, max] pair: min <= max when both are finite (each is checked on its own elsewhere).
void requireOrdered(Problems& out, const char* min_field, double min, const char* max_field,
                    double max) {
  if (std::isfinite(min) && std::isfinite(max) && min > max) {
    out.push_back({min_field, std::string("expected ") + min_field + " <= " + max_field + ", got " +
                                  env::numberText(min) + " > " + env::numberText(max)});
  }
}

}  // namespace

const char* toString(TargetChoice choice) {
  switch (choice) {
    case TargetChoice::nearest:
      return "nearest";
    case TargetChoice::fuel_cost:
      return "fuel_cost";
  }
  return "unknown";
}

std::vector<ParamProblem> validate(const FrontierParams& p) {
  Problems out;
  requireAtLeast(out, "cluster_min_cells", p.cluster_min_cells, 1);
  requirePositive(out, "cluster_split_distance", p.cluster_split_distance);
  requirePositive(out, "viewpoint_radius_min", p.viewpoint_radius_min);
  requirePositive(out, "viewpoint_radius_max", p.viewpoint_radius_max);
  requireOrdered(out, "viewpoint_radius_min", p.viewpoint_radius_min, "viewpoint_radius_max",
                 p.viewpoint_radius_max);
  if (p.viewpoint_fallback_radius_max != 0.0) {
    requirePositive(out, "viewpoint_fallback_radius_min", p.viewpoint_fallback_radius_min);
    requirePositive(out, "viewpoint_fallback_radius_max", p.viewpoint_fallback_radius_max);
    requireOrdered(out, "viewpoint_fallback_radius_min", p.viewpoint_fallback_radius_min,
                   "viewpoint_fallback_radius_max", p.viewpoint_fallback_radius_max);
  }
  requireAtLeast(out, "viewpoint_radius_count", p.viewpoint_radius_count, 1);
  requireAtLeast(out, "viewpoint_angle_count", p.viewpoint_angle_count, 1);
  requireAtLeast(out, "viewpoint_yaw_count", p.viewpoint_yaw_count, 1);
  requireAtLeast(out, "min_visible_cells", p.min_visible_cells, 0);
  requireAtLeast(out, "viewpoints_per_cluster", p.viewpoints_per_cluster, 1);
  requireFraction(out, "viewpoint_decay", p.viewpoint_decay);
  requireNonNegative(out, "clearance", p.clearance);
  requireNonNegative(out, "viewpoint_clearance", p.viewpoint_clearance);
  // Every path and viewpoint check visits the cells of the vehicle sphere (radius + clearance):
  // the bound rrt and mbp have, where planner_params_fuzz found 5 m taking minutes a cycle.
  requireAtMost(out, "clearance", p.clearance, 1.0);
  requireAtMost(out, "viewpoint_clearance", p.viewpoint_clearance, 1.0);
  requireNonNegative(out, "w_dir", p.w_dir);
  requireAtLeast(out, "max_path_attempts", p.max_path_attempts, 1);
  if (p.path_planner != "rrtconnect" && p.path_planner != "rrtstar") {
    out.push_back({"path_planner", "expected rrtconnect or rrtstar, got '" + p.path_planner + "'"});
  }
  requireAtLeast(out, "path_iterations", p.path_iterations, 1);
  requirePositive(out, "check_interval", p.check_interval);
  requireNonNegative(out, "replan_time_to_end", p.replan_time_to_end);
  requirePositive(out, "replan_period", p.replan_period);
  requireFraction(out, "covered_fraction", p.covered_fraction);
  requireNonNegative(out, "covered_min_time", p.covered_min_time);
  requireNonNegative(out, "blacklist_duration", p.blacklist_duration);
  requireNonNegative(out, "blacklist_radius", p.blacklist_radius);
  requireAtLeast(out, "max_failed_cycles", p.max_failed_cycles, 1);
  requirePositive(out, "hold_duration", p.hold_duration);
  if (!std::isfinite(p.recovery_yaw_step_deg) || p.recovery_yaw_step_deg == 0.0 ||
      std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back(
        {"recovery_yaw_step_deg", "expected a non-zero angle in [-180, 180] degrees, got " +
                                      env::numberText(p.recovery_yaw_step_deg)});
  }
  requireAtLeast(out, "max_start_recoveries", p.max_start_recoveries, 0);
  // Bounds on one cycle's cost (docs/bad_input.md): viewpoints per
  // cluster are radii x angles, each scored at yaw_count yaws; every attempt runs OMPL's budget.
  requireAtMost(out, "viewpoint_radius_count", p.viewpoint_radius_count, 1000);
  requireAtMost(out, "viewpoint_angle_count", p.viewpoint_angle_count, 1000);
  requireAtMost(out, "viewpoint_yaw_count", p.viewpoint_yaw_count, 1000);
  if (p.viewpoint_radius_count >= 1 && p.viewpoint_angle_count >= 1 && p.viewpoint_yaw_count >= 1) {
    requireAtMost(out, "viewpoint_yaw_count",
                  static_cast<double>(p.viewpoint_radius_count) * p.viewpoint_angle_count *
                      p.viewpoint_yaw_count,
                  1e5);
  }
  requireAtMost(out, "viewpoint_radius_max", p.viewpoint_radius_max, 100.0);
  requireAtMost(out, "viewpoint_fallback_radius_max", p.viewpoint_fallback_radius_max, 100.0);
  requireAtMost(out, "viewpoints_per_cluster", p.viewpoints_per_cluster, 1000);
  requireAtMost(out, "max_path_attempts", p.max_path_attempts, 1000);
  requireAtMost(out, "path_iterations", p.path_iterations, 1e6);
  requireAtMost(out, "max_failed_cycles", p.max_failed_cycles, 1000);
  requireAtMost(out, "max_start_recoveries", p.max_start_recoveries, 1000);
  requireAtMost(out, "hold_duration", p.hold_duration, 60.0);
  if (std::isfinite(p.check_interval) && p.check_interval > 0.0 && p.check_interval < 0.01) {
    out.push_back(
        {"check_interval", "expected at least 0.01 s, got " + env::numberText(p.check_interval)});
  }
  if (std::isfinite(p.replan_period) && p.replan_period > 0.0 && p.replan_period < 0.01) {
    out.push_back(
        {"replan_period", "expected at least 0.01 s, got " + env::numberText(p.replan_period)});
  }
  return out;
}

FrontierParams frontierParamsFromYaml(env::YamlFields& fields) {
  FrontierParams p;
  fields.read("cluster_min_cells", p.cluster_min_cells);
  fields.read("cluster_split_distance", p.cluster_split_distance);
  fields.read("viewpoint_radius_min", p.viewpoint_radius_min);
  fields.read("viewpoint_radius_max", p.viewpoint_radius_max);
  fields.read("viewpoint_radius_count", p.viewpoint_radius_count);
  fields.read("viewpoint_fallback_radius_min", p.viewpoint_fallback_radius_min);
  fields.read("viewpoint_fallback_radius_max", p.viewpoint_fallback_radius_max);
  fields.read("viewpoint_angle_count", p.viewpoint_angle_count);
  fields.read("viewpoint_yaw_count", p.viewpoint_yaw_count);
  fields.read("min_visible_cells", p.min_visible_cells);
  fields.read("viewpoints_per_cluster", p.viewpoints_per_cluster);
  fields.read("viewpoint_decay", p.viewpoint_decay);
  fields.read("clearance", p.clearance);
  fields.read("viewpoint_clearance", p.viewpoint_clearance);
  fields.read("viewpoint_unknown_blocks", p.viewpoint_unknown_blocks);
  std::string choice = toString(p.target_choice);
  fields.read("target_choice", choice);
  if (choice == "nearest") {
    p.target_choice = TargetChoice::nearest;
  } else if (choice == "fuel_cost") {
    p.target_choice = TargetChoice::fuel_cost;
  } else {
    fields.fail("target_choice", "expected nearest or fuel_cost, got '" + choice + "'");
  }
  fields.read("w_dir", p.w_dir);
  fields.read("max_path_attempts", p.max_path_attempts);
  fields.read("path_planner", p.path_planner);
  fields.read("path_iterations", p.path_iterations);
  fields.read("check_interval", p.check_interval);
  fields.read("replan_time_to_end", p.replan_time_to_end);
  fields.read("replan_period", p.replan_period);
  fields.read("covered_fraction", p.covered_fraction);
  fields.read("covered_min_time", p.covered_min_time);
  fields.read("blacklist_duration", p.blacklist_duration);
  fields.read("blacklist_radius", p.blacklist_radius);
  fields.read("max_failed_cycles", p.max_failed_cycles);
  fields.read("hold_duration", p.hold_duration);
  fields.read("recovery_yaw_step_deg", p.recovery_yaw_step_deg);
  fields.read("max_start_recoveries", p.max_start_recoveries);
  fields.finish();

  failOnProblems(fields, validate(p));
  return p;
}

}  // namespace peacock::planners
