#include "planners/mbp/mbp_params.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

// Bounds on the size of one planning cycle, so that a typo cannot ask for a tree or a gain
// that exhausts memory or never returns (docs/bad_input.md).
constexpr int kMaxLevels = 20;
constexpr int kMaxSamples = 1000;         // first_level_samples, later_level_samples
constexpr double kMaxTreeVertices = 1e5;  // the tree's vertex count, as its parameters bound it
constexpr int kMaxSamplingIters = 100000;
constexpr double kMaxStepsPerPrimitive = 1000.0;
constexpr double kMinGainStepDeg = 0.1;
// Every state check visits the cells of the vehicle sphere (radius + clearance), and a larger
// sphere rejects more draws, so the cycle grows faster than the sphere's volume: fuzzing found
// clearance 5.35 m taking over 2 minutes for one cycle (ASan), 2 m 29 s, 1 m 8 s, 0.35 m 3 s.
constexpr double kMaxClearance = 1.0;  // m: a 1.35 m sphere, about twice MBP's 0.7 m half width
// Every gain ray walks the cells out to gain_range, and every graph link checks its segment:
// both grow with the length (rrt's gain_range has the same bound).
constexpr double kMaxRange = 100.0;  // m: gain_range, graph_link_range
// The local box only bounds where states may lie and gains count; the cells cached for it are
// clipped to the map bounds, so the bound is generous (MBP's default half size is 20 m).
constexpr double kMaxLocalBox = 1000.0;  // m
// One braking test checks a state every braking_step until rest, (speed / deceleration) /
// braking_step states; these two floors with the speed bound in setup() keep it finite.
constexpr double kMinBrakingStep = 0.001;        // s
constexpr double kMinBrakingDeceleration = 0.1;  // m/s^2

}  // namespace

double maxTreeVertices(const MbpParams& p) {
  // Levels 2 .. 1 + branch_limit multiply the vertex count by later_level_samples.
  const int branching = std::max(0, std::min(p.branch_limit, p.levels - 1));
  return p.first_level_samples * std::pow(p.later_level_samples, branching) *
         (1.0 + std::max(0, p.levels - 1 - branching));
}

std::vector<ParamProblem> validate(const MbpParams& p) {
  std::vector<ParamProblem> out;
  requireAtMost(out, "levels", p.levels, kMaxLevels);
  requireAtMost(out, "first_level_samples", p.first_level_samples, kMaxSamples);
  requireAtMost(out, "later_level_samples", p.later_level_samples, kMaxSamples);
  requireAtMost(out, "max_sampling_iters", p.max_sampling_iters, kMaxSamplingIters);
  if (p.levels >= 1 && p.levels <= kMaxLevels && p.first_level_samples >= 1 &&
      p.later_level_samples >= 1 && p.first_level_samples <= kMaxSamples &&
      p.later_level_samples <= kMaxSamples) {
    const double vertices = maxTreeVertices(p);
    if (vertices > kMaxTreeVertices) {
      out.push_back({"later_level_samples",
                     "expected a tree of at most 1e5 vertices (first_level_samples x "
                     "later_level_samples^branch_limit x the levels after), got " +
                         env::numberText(vertices)});
    }
  }
  if (std::isfinite(p.primitive_time) && std::isfinite(p.step_time) && p.step_time > 0.0 &&
      p.primitive_time / p.step_time > kMaxStepsPerPrimitive) {
    out.push_back({"step_time",
                   "expected at most 1000 steps per primitive (primitive_time / "
                   "step_time), got " +
                       env::numberText(p.primitive_time / p.step_time)});
  }
  for (const auto& [field, step] :
       {std::pair{"gain_azimuth_step_deg", p.gain_azimuth_step_deg},
        std::pair{"gain_elevation_step_deg", p.gain_elevation_step_deg}}) {
    if (std::isfinite(step) && step > 0.0 && step < kMinGainStepDeg) {
      out.push_back({field, "expected at least 0.1 deg, got " + env::numberText(step)});
    }
  }
  requireAtLeast(out, "levels", p.levels, 1);
  requirePositive(out, "primitive_time", p.primitive_time);
  requirePositive(out, "step_time", p.step_time);
  if (std::isfinite(p.primitive_time) && std::isfinite(p.step_time) && p.step_time > 0.0 &&
      p.step_time > p.primitive_time) {
    out.push_back({"step_time", "expected at most primitive_time"});
  }
  requireAtLeast(out, "first_level_samples", p.first_level_samples, 1);
  requireAtLeast(out, "later_level_samples", p.later_level_samples, 1);
  requireAtLeast(out, "branch_limit", p.branch_limit, 0);
  requireNonNegative(out, "max_acceleration", p.max_acceleration);
  requireNonNegative(out, "max_vertical_acceleration", p.max_vertical_acceleration);
  requireNonNegative(out, "acceleration_cone", p.acceleration_cone);
  requireNonNegative(out, "vertical_cone", p.vertical_cone);
  requireNonNegative(out, "max_speed", p.max_speed);
  requireAtLeast(out, "min_edge_steps", p.min_edge_steps, 0);
  requireAtLeast(out, "max_sampling_iters", p.max_sampling_iters, 1);
  requireNonNegative(out, "min_vertex_separation", p.min_vertex_separation);
  requireNonNegative(out, "clearance", p.clearance);
  requireAtMost(out, "clearance", p.clearance, kMaxClearance);
  requireNonNegative(out, "unknown_radius", p.unknown_radius);
  requirePositive(out, "local_box_xy", p.local_box_xy);
  requirePositive(out, "local_box_z", p.local_box_z);
  requireAtMost(out, "local_box_xy", p.local_box_xy, kMaxLocalBox);
  requireAtMost(out, "local_box_z", p.local_box_z, kMaxLocalBox);
  requireNonNegative(out, "gain_unknown", p.gain_unknown);
  requireNonNegative(out, "gain_free", p.gain_free);
  requireNonNegative(out, "gain_occupied", p.gain_occupied);
  if (std::isfinite(p.gain_unknown) && std::isfinite(p.gain_free) &&
      std::isfinite(p.gain_occupied) && p.gain_unknown + p.gain_free + p.gain_occupied <= 0.0) {
    out.push_back({"gain_unknown", "expected at least one gain weight > 0, all are 0"});
  }
  requirePositive(out, "gain_azimuth_step_deg", p.gain_azimuth_step_deg);
  requirePositive(out, "gain_elevation_step_deg", p.gain_elevation_step_deg);
  requireNonNegative(out, "gain_range", p.gain_range);
  requireAtMost(out, "gain_range", p.gain_range, kMaxRange);
  requireNonNegative(out, "cluster_range", p.cluster_range);
  requireNonNegative(out, "min_path_length", p.min_path_length);
  requireNonNegative(out, "braking_deceleration", p.braking_deceleration);
  // The deceleration braking uses: braking_deceleration, or max_acceleration when it is 0 (and
  // the scenario's when that is 0 too: setup() then bounds the braking states it checks).
  const bool own_deceleration = p.braking_deceleration != 0.0;
  const double deceleration = own_deceleration ? p.braking_deceleration : p.max_acceleration;
  if (std::isfinite(deceleration) && deceleration > 0.0 && deceleration < kMinBrakingDeceleration) {
    out.push_back({own_deceleration ? "braking_deceleration" : "max_acceleration",
                   "expected a braking deceleration of at least 0.1 m/s^2, got " +
                       env::numberText(deceleration)});
  }
  requirePositive(out, "braking_step", p.braking_step);
  if (std::isfinite(p.braking_step) && p.braking_step > 0.0 && p.braking_step < kMinBrakingStep) {
    out.push_back(
        {"braking_step", "expected at least 0.001 s, got " + env::numberText(p.braking_step)});
  }
  requirePositive(out, "max_traverse_length", p.max_traverse_length);
  requireNonNegative(out, "replan_lead_time", p.replan_lead_time);
  requireAtLeast(out, "global_trigger_cycles", p.global_trigger_cycles, 1);
  requireNonNegative(out, "global_distance_decay", p.global_distance_decay);
  requirePositive(out, "graph_link_range", p.graph_link_range);
  requireAtMost(out, "graph_link_range", p.graph_link_range, kMaxRange);
  requirePositive(out, "hold_duration", p.hold_duration);
  requireAtLeast(out, "max_failed_cycles", p.max_failed_cycles, 1);
  return out;
}

MbpParams mbpParamsFromYaml(env::YamlFields& fields) {
  MbpParams p;
  fields.read("levels", p.levels);
  fields.read("primitive_time", p.primitive_time);
  fields.read("step_time", p.step_time);
  fields.read("first_level_samples", p.first_level_samples);
  fields.read("later_level_samples", p.later_level_samples);
  fields.read("branch_limit", p.branch_limit);
  fields.read("max_acceleration", p.max_acceleration);
  fields.read("max_vertical_acceleration", p.max_vertical_acceleration);
  fields.read("acceleration_cone", p.acceleration_cone);
  fields.read("vertical_cone", p.vertical_cone);
  fields.read("max_speed", p.max_speed);
  fields.read("min_edge_steps", p.min_edge_steps);
  fields.read("max_sampling_iters", p.max_sampling_iters);
  fields.read("min_vertex_separation", p.min_vertex_separation);
  fields.read("x_bias", p.x_bias);
  fields.read("clearance", p.clearance);
  fields.read("unknown_radius", p.unknown_radius);
  fields.read("local_box_xy", p.local_box_xy);
  fields.read("local_box_z", p.local_box_z);
  fields.read("gain_unknown", p.gain_unknown);
  fields.read("gain_free", p.gain_free);
  fields.read("gain_occupied", p.gain_occupied);
  fields.read("gain_azimuth_step_deg", p.gain_azimuth_step_deg);
  fields.read("gain_elevation_step_deg", p.gain_elevation_step_deg);
  fields.read("gain_range", p.gain_range);
  fields.read("cluster_range", p.cluster_range);
  fields.read("min_path_length", p.min_path_length);
  fields.read("braking_deceleration", p.braking_deceleration);
  fields.read("braking_step", p.braking_step);
  fields.read("max_traverse_length", p.max_traverse_length);
  fields.read("replan_lead_time", p.replan_lead_time);
  fields.read("global_trigger_cycles", p.global_trigger_cycles);
  fields.read("global_distance_decay", p.global_distance_decay);
  fields.read("graph_link_range", p.graph_link_range);
  fields.read("hold_duration", p.hold_duration);
  fields.read("max_failed_cycles", p.max_failed_cycles);
  fields.finish();
  failOnProblems(fields, validate(p));
  return p;
}

}  // namespace peacock::planners
