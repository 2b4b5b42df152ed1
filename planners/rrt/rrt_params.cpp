#include "planners/rrt/rrt_params.hpp"

#include <cmath>
#include <string>

#include "env/core/input_error.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {
namespace {

// Every motion check visits the cells of the vehicle sphere (radius + clearance) at each
// step: planner_params_fuzz found clearance 5.1 m taking minutes for one cycle (as mbp's).
constexpr double kMaxClearance = 1.0;  // m

}  // namespace

const ParamTable<RrtParams>& rrtParamTable() {
  using P = RrtParams;
  static const ParamTable<P> table = {
      number("extension_range", &P::extension_range, Bounds::positive(100.0),
             "m, longest tree edge (NBVP 1.0 for a 5 m sensor, scaled x3)"),
      integer("initial_nodes", &P::initial_nodes, Bounds::atLeast(1, 10000),
              "nodes before the best branch is taken (NBVP initial_iterations)"),
      integer("cutoff_nodes", &P::cutoff_nodes, Bounds::atLeast(1, 10000),
              "nodes after which no positive gain ends exploration (NBVP cuttoff_iterations)"),
      integer("max_samples", &P::max_samples, Bounds::atLeast(1, 1e6),
              "samples drawn per cycle at most (an addition: bounds a cycle by a count)"),
      number("clearance", &P::clearance, Bounds::nonNegative(kMaxClearance),
             "m added to the vehicle radius for the tree's collision sphere"),
      allowing("0, >= 0.001", number("motion_step", &P::motion_step, Bounds::nonNegative(),
                                     "m between checked points on an edge; 0 = half the map "
                                     "resolution")),
      number("gain_range", &P::gain_range, Bounds::nonNegative(100.0),
             "m, radius of the gain volume in view; 0 = the sensor's range"),
      number("gain_unknown", &P::gain_unknown, Bounds::nonNegative(),
             "gain per unknown cell (NBVP gain/unmapped)"),
      number("gain_free", &P::gain_free, Bounds::nonNegative(),
             "gain per free cell (NBVP gain/free)"),
      number("gain_occupied", &P::gain_occupied, Bounds::nonNegative(),
             "gain per occupied cell (NBVP gain/occupied); one of the three > 0"),
      number("lambda_per_extension", &P::lambda_per_extension, Bounds::nonNegative(100.0),
             "discount exp(-lambda d / extension_range) (NBVP degressive_coeff per edge)"),
      choice("execution", &P::execution,
             {{"continuous", common::ExecutionPattern::continuous},
              {"stop_and_go", common::ExecutionPattern::stop_and_go}},
             "fly through the executed prefix's end at speed, or to rest (the labelled variant)"),
      number("execute_length", &P::execute_length, Bounds::nonNegative(),
             "m of the best branch flown per cycle; 0 = its first edge (NBVP)"),
      number("replan_lead_time", &P::replan_lead_time, Bounds::nonNegative(),
             "s before a resting trajectory's end at which the next cycle plans"),
      flag("anchor_at_reference", &P::anchor_at_reference,
           "plan from the previous reference (true) or the measured state"),
      integer("max_infeasible_cycles", &P::max_infeasible_cycles, Bounds::atLeast(1, 1000),
              "cycles in a row from rest without a move before no_feasible_move (an addition)"),
      number("hold_duration", &P::hold_duration, Bounds::positive(60.0),
             "s at rest between retries from rest (an addition)"),
      allowing("[-180, 180]",
               number("recovery_yaw_step_deg", &P::recovery_yaw_step_deg, Bounds::any(),
                      "deg, turn in place when a tree from rest has no edge; 0 holds")),
      integer("yaw_samples", &P::yaw_samples, Bounds::atLeast(0, 36),
              "yaws a vertex's gain is evaluated at; 0 = 1 for rrt, 4 for rrtstar"),
      number("rewire_factor", &P::rewire_factor, Bounds::positive(),
             "RRT* only: OMPL's rewire factor (r-nearest, r <= extension_range)"),
      flag("value_rewiring", &P::value_rewiring,
           "RRT* only: rewire on exploration value (mav_active_3d_planning) or path length"),
      integer("rewire_neighbours", &P::rewire_neighbours, Bounds::atLeast(1, 1000),
              "RRT* only: nearest vertices considered for rewiring (n_neighbors)"),
  };
  return table;
}

std::vector<ParamProblem> validate(const RrtParams& p) {
  std::vector<ParamProblem> out = checkParams(rrtParamTable(), p);
  // Rules between parameters and beyond a range.
  if (p.initial_nodes >= 1 && p.cutoff_nodes < p.initial_nodes) {
    out.push_back({"cutoff_nodes", "expected cutoff_nodes >= initial_nodes (" +
                                       env::numberText(p.initial_nodes) + "), got " +
                                       env::numberText(p.cutoff_nodes)});
  }
  if (std::isfinite(p.gain_unknown) && std::isfinite(p.gain_free) &&
      std::isfinite(p.gain_occupied) && p.gain_unknown + p.gain_free + p.gain_occupied <= 0.0) {
    out.push_back({"gain_unknown", "expected at least one gain weight > 0, all are 0"});
  }
  if (!std::isfinite(p.recovery_yaw_step_deg) || std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back({"recovery_yaw_step_deg", "expected an angle in [-180, 180] degrees, got " +
                                                env::numberText(p.recovery_yaw_step_deg)});
  }
  if (p.motion_step > 0.0 && p.motion_step < 1e-3) {
    out.push_back({"motion_step", "expected 0 (half the map resolution) or at least 0.001 m, got " +
                                      env::numberText(p.motion_step)});
  }
  return out;
}

RrtParams rrtParamsFromYaml(env::YamlFields& fields) {
  return readParams(rrtParamTable(), fields, &validate);
}

}  // namespace peacock::planners
