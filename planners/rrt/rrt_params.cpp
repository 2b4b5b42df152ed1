#include "planners/rrt/rrt_params.hpp"

#include <cmath>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

// Every motion check visits the cells of the vehicle sphere (radius + clearance) at each
// step: planner_params_fuzz found clearance 5.1 m taking minutes for one cycle (as mbp's).
constexpr double kMaxClearance = 1.0;  // m

}  // namespace

std::vector<ParamProblem> validate(const RrtParams& p) {
  std::vector<ParamProblem> out;
  requirePositive(out, "extension_range", p.extension_range);
  requireAtLeast(out, "initial_nodes", p.initial_nodes, 1);
  requireAtLeast(out, "cutoff_nodes", p.cutoff_nodes, 1);
  if (p.initial_nodes >= 1 && p.cutoff_nodes < p.initial_nodes) {
    out.push_back({"cutoff_nodes", "expected cutoff_nodes >= initial_nodes (" +
                                       env::numberText(p.initial_nodes) + "), got " +
                                       env::numberText(p.cutoff_nodes)});
  }
  requireAtLeast(out, "max_samples", p.max_samples, 1);
  requireNonNegative(out, "clearance", p.clearance);
  requireAtMost(out, "clearance", p.clearance, kMaxClearance);
  requireNonNegative(out, "motion_step", p.motion_step);
  requireNonNegative(out, "gain_range", p.gain_range);
  requireNonNegative(out, "gain_unknown", p.gain_unknown);
  requireNonNegative(out, "gain_free", p.gain_free);
  requireNonNegative(out, "gain_occupied", p.gain_occupied);
  if (std::isfinite(p.gain_unknown) && std::isfinite(p.gain_free) &&
      std::isfinite(p.gain_occupied) && p.gain_unknown + p.gain_free + p.gain_occupied <= 0.0) {
    out.push_back({"gain_unknown", "expected at least one gain weight > 0, all are 0"});
  }
  requireNonNegative(out, "lambda_per_extension", p.lambda_per_extension);
  requireAtMost(out, "lambda_per_extension", p.lambda_per_extension, 100.0);
  requireNonNegative(out, "execute_length", p.execute_length);
  requireNonNegative(out, "replan_lead_time", p.replan_lead_time);
  requireAtLeast(out, "max_infeasible_cycles", p.max_infeasible_cycles, 1);
  requirePositive(out, "hold_duration", p.hold_duration);
  if (!std::isfinite(p.recovery_yaw_step_deg) || std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back({"recovery_yaw_step_deg", "expected an angle in [-180, 180] degrees, got " +
                                                env::numberText(p.recovery_yaw_step_deg)});
  }
  requirePositive(out, "rewire_factor", p.rewire_factor);
  requireAtLeast(out, "yaw_samples", p.yaw_samples, 0);
  requireAtMost(out, "yaw_samples", p.yaw_samples, 36);
  requireAtLeast(out, "rewire_neighbours", p.rewire_neighbours, 1);
  requireAtMost(out, "rewire_neighbours", p.rewire_neighbours, 1000);
  // Bounds on one cycle's cost (docs/bad_input.md): the tree's
  // linear nearest-neighbour search and its gains grow with the node count, a gain with range^3.
  requireAtMost(out, "cutoff_nodes", p.cutoff_nodes, 10000);
  requireAtMost(out, "initial_nodes", p.initial_nodes, 10000);
  requireAtMost(out, "max_samples", p.max_samples, 1e6);
  requireAtMost(out, "gain_range", p.gain_range, 100.0);
  requireAtMost(out, "extension_range", p.extension_range, 100.0);
  if (p.motion_step > 0.0 && p.motion_step < 1e-3) {
    out.push_back({"motion_step", "expected 0 (half the map resolution) or at least 0.001 m, got " +
                                      env::numberText(p.motion_step)});
  }
  requireAtMost(out, "max_infeasible_cycles", p.max_infeasible_cycles, 1000);
  requireAtMost(out, "hold_duration", p.hold_duration, 60.0);
  return out;
}

RrtParams rrtParamsFromYaml(env::YamlFields& fields) {
  RrtParams p;
  fields.read("extension_range", p.extension_range);
  fields.read("initial_nodes", p.initial_nodes);
  fields.read("cutoff_nodes", p.cutoff_nodes);
  fields.read("max_samples", p.max_samples);
  fields.read("clearance", p.clearance);
  fields.read("motion_step", p.motion_step);
  fields.read("gain_range", p.gain_range);
  fields.read("gain_unknown", p.gain_unknown);
  fields.read("gain_free", p.gain_free);
  fields.read("gain_occupied", p.gain_occupied);
  fields.read("lambda_per_extension", p.lambda_per_extension);
  std::string execution = common::toString(p.execution);
  fields.read("execution", execution);
  if (const auto pattern = common::executionPatternFromString(execution)) {
    p.execution = *pattern;
  } else {
    fields.fail("execution", "expected continuous or stop_and_go, got '" + execution + "'");
  }
  fields.read("execute_length", p.execute_length);
  fields.read("replan_lead_time", p.replan_lead_time);
  fields.read("anchor_at_reference", p.anchor_at_reference);
  fields.read("max_infeasible_cycles", p.max_infeasible_cycles);
  fields.read("hold_duration", p.hold_duration);
  fields.read("recovery_yaw_step_deg", p.recovery_yaw_step_deg);
  fields.read("yaw_samples", p.yaw_samples);
  fields.read("rewire_factor", p.rewire_factor);
  fields.read("value_rewiring", p.value_rewiring);
  fields.read("rewire_neighbours", p.rewire_neighbours);
  fields.finish();

  failOnProblems(fields, validate(p));
  return p;
}

}  // namespace peacock::planners
