#include "planners/frontier/frontier_params.hpp"

#include <cmath>
#include <string>

#include "env/core/input_error.hpp"
#include "planners/param_table.hpp"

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

const ParamTable<FrontierParams>& frontierParamTable() {
  using P = FrontierParams;
  static const ParamTable<P> table = {
      integer("cluster_min_cells", &P::cluster_min_cells, Bounds::atLeast(1),
              "smallest cluster kept, in cells (FUEL cluster_min, scaled by area)"),
      number("cluster_split_distance", &P::cluster_split_distance, Bounds::positive(),
             "m, a cluster wider than this is split (FUEL cluster_size_xy)"),
      number("viewpoint_radius_min", &P::viewpoint_radius_min, Bounds::positive(),
             "m, innermost viewpoint ring (FUEL candidate_rmin x 15 / 4.5)"),
      number("viewpoint_radius_max", &P::viewpoint_radius_max, Bounds::positive(100.0),
             "m, outermost ring, >= viewpoint_radius_min (FUEL candidate_rmax x 15 / 4.5)"),
      integer("viewpoint_radius_count", &P::viewpoint_radius_count, Bounds::atLeast(1, 1000),
              "rings, ends included (FUEL candidate_rnum + 1)"),
      number("viewpoint_fallback_radius_min", &P::viewpoint_fallback_radius_min, Bounds::any(),
             "m, innermost fallback ring when the rings above give none (FUEL's own rmin)"),
      number("viewpoint_fallback_radius_max", &P::viewpoint_fallback_radius_max,
             Bounds::nonNegative(100.0), "m, outermost fallback ring; 0 = no fallback"),
      integer("viewpoint_angle_count", &P::viewpoint_angle_count, Bounds::atLeast(1, 1000),
              "positions per ring (FUEL candidate_dphi 15 deg)"),
      integer("viewpoint_yaw_count", &P::viewpoint_yaw_count, Bounds::atLeast(1, 1000),
              "headings tried per position (radii x angles x yaws <= 1e5)"),
      integer("min_visible_cells", &P::min_visible_cells, Bounds::atLeast(0),
              "cluster cells a viewpoint must see more than (FUEL min_visib_num, scaled)"),
      integer("viewpoints_per_cluster", &P::viewpoints_per_cluster, Bounds::atLeast(1, 1000),
              "best viewpoints kept per cluster (FUEL top_view_num)"),
      allowing("(0, 1]", number("viewpoint_decay", &P::viewpoint_decay, Bounds::any(),
                                "kept viewpoints see this share of the best (FUEL max_decay)")),
      number("clearance", &P::clearance, Bounds::nonNegative(1.0),
             "m added to the vehicle radius for paths and the start"),
      number("viewpoint_clearance", &P::viewpoint_clearance, Bounds::nonNegative(1.0),
             "m added to the vehicle radius where the vehicle comes to rest (an addition)"),
      flag("viewpoint_unknown_blocks", &P::viewpoint_unknown_blocks,
           "a viewpoint with unknown cells in its sphere is refused (an addition)"),
      choice("target_choice", &P::target_choice,
             {{"nearest", TargetChoice::nearest}, {"fuel_cost", TargetChoice::fuel_cost}},
             "the target: nearest by path, or FUEL's time-and-yaw cost"),
      number("w_dir", &P::w_dir, Bounds::nonNegative(),
             "s/rad, weight of the heading change in fuel_cost (FUEL w_dir)"),
      integer("max_path_attempts", &P::max_path_attempts, Bounds::atLeast(1, 1000),
              "targets tried per cycle, best first"),
      choice("path_planner", &P::path_planner,
             {{"rrtconnect", std::string("rrtconnect")}, {"rrtstar", std::string("rrtstar")}},
             "OMPL planner of the path to a target"),
      integer("path_iterations", &P::path_iterations, Bounds::atLeast(1, 1e6),
              "OMPL iteration budget per attempt"),
      allowing(">= 0.01", number("check_interval", &P::check_interval, Bounds::positive(),
                                 "s between plan() calls while a trajectory is followed")),
      number("replan_time_to_end", &P::replan_time_to_end, Bounds::nonNegative(),
             "s, replan when less remains (FUEL thresh_replan1)"),
      allowing(">= 0.01", number("replan_period", &P::replan_period, Bounds::positive(),
                                 "s, replan at least this often (FUEL thresh_replan2)")),
      allowing("(0, 1]", number("covered_fraction", &P::covered_fraction, Bounds::any(),
                                "replan when this share of the target's cluster is seen")),
      number("covered_min_time", &P::covered_min_time, Bounds::nonNegative(),
             "s flown before the covered test applies"),
      number("blacklist_duration", &P::blacklist_duration, Bounds::nonNegative(),
             "s a viewpoint that no path reached stays excluded"),
      number("blacklist_radius", &P::blacklist_radius, Bounds::nonNegative(),
             "m around an excluded viewpoint"),
      integer("max_failed_cycles", &P::max_failed_cycles, Bounds::atLeast(1, 1000),
              "cycles in a row without a path before no_feasible_move"),
      number("hold_duration", &P::hold_duration, Bounds::positive(60.0),
             "s at rest between failed cycles"),
      allowing("[-180, 180], != 0",
               number("recovery_yaw_step_deg", &P::recovery_yaw_step_deg, Bounds::any(),
                      "deg, yaw in place when no cluster is seen yet")),
      integer("max_start_recoveries", &P::max_start_recoveries, Bounds::atLeast(0, 1000),
              "start yaws before no frontier means exploration_complete"),
  };
  return table;
}

std::vector<ParamProblem> validate(const FrontierParams& p) {
  Problems out = checkParams(frontierParamTable(), p);
  // Rules between parameters and beyond a range.
  requireOrdered(out, "viewpoint_radius_min", p.viewpoint_radius_min, "viewpoint_radius_max",
                 p.viewpoint_radius_max);
  if (p.viewpoint_fallback_radius_max != 0.0) {
    requirePositive(out, "viewpoint_fallback_radius_min", p.viewpoint_fallback_radius_min);
    requireOrdered(out, "viewpoint_fallback_radius_min", p.viewpoint_fallback_radius_min,
                   "viewpoint_fallback_radius_max", p.viewpoint_fallback_radius_max);
  }
  requireFraction(out, "viewpoint_decay", p.viewpoint_decay);
  requireFraction(out, "covered_fraction", p.covered_fraction);
  if (!std::isfinite(p.recovery_yaw_step_deg) || p.recovery_yaw_step_deg == 0.0 ||
      std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back(
        {"recovery_yaw_step_deg", "expected a non-zero angle in [-180, 180] degrees, got " +
                                      env::numberText(p.recovery_yaw_step_deg)});
  }
  // Viewpoints per cluster are radii x angles, each scored at yaw_count yaws (docs/bad_input.md).
  if (p.viewpoint_radius_count >= 1 && p.viewpoint_angle_count >= 1 && p.viewpoint_yaw_count >= 1) {
    requireAtMost(out, "viewpoint_yaw_count",
                  static_cast<double>(p.viewpoint_radius_count) * p.viewpoint_angle_count *
                      p.viewpoint_yaw_count,
                  1e5);
  }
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
  return readParams(frontierParamTable(), fields, &validate);
}

}  // namespace peacock::planners
