#include "planners/mbp/mbp_params.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "env/core/input_error.hpp"
#include "planners/param_table.hpp"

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

const ParamTable<MbpParams>& mbpParamTable() {
  using P = MbpParams;
  static const ParamTable<P> table = {
      integer("levels", &P::levels, Bounds::atLeast(1, kMaxLevels),
              "tree levels (MBParams iterations)"),
      number("primitive_time", &P::primitive_time, Bounds::positive(),
             "s per motion primitive (MBParams t)"),
      allowing("> 0, <= primitive_time",
               number("step_time", &P::step_time, Bounds::positive(),
                      "s between integrated and checked states (MBParams dt)")),
      integer("first_level_samples", &P::first_level_samples, Bounds::atLeast(1, kMaxSamples),
              "primitives from the root (MBParams sample_steps)"),
      integer("later_level_samples", &P::later_level_samples, Bounds::atLeast(1, kMaxSamples),
              "children per node below level 1 (MBParams later_iter_samples)"),
      integer("branch_limit", &P::branch_limit, Bounds::atLeast(0),
              "levels after the first that branch (MBParams branch_limit)"),
      number("max_acceleration", &P::max_acceleration, Bounds::nonNegative(),
             "m/s^2, horizontal bound; 0 = the scenario's (may only lower it)"),
      number("max_vertical_acceleration", &P::max_vertical_acceleration, Bounds::nonNegative(),
             "m/s^2, |az| bound (az_min/az_max)"),
      number("acceleration_cone", &P::acceleration_cone, Bounds::nonNegative(),
             "rad, children's heading around the parent's (a_cone)"),
      number("vertical_cone", &P::vertical_cone, Bounds::nonNegative(),
             "m/s^2, children's az around the parent's"),
      number("max_speed", &P::max_speed, Bounds::nonNegative(),
             "m/s, speed clip; 0 = the scenario's (may only lower it)"),
      integer("min_edge_steps", &P::min_edge_steps, Bounds::atLeast(0),
              "steps a primitive keeps before an obstacle (MBParams min_edge_length)"),
      integer("max_sampling_iters", &P::max_sampling_iters, Bounds::atLeast(1, kMaxSamplingIters),
              "rejected draws per node before giving up"),
      number("min_vertex_separation", &P::min_vertex_separation, Bounds::nonNegative(),
             "m between vertices from level 3 on"),
      flag("x_bias", &P::x_bias, "one first-level sample along world +x (MBParams x_bias)"),
      number("clearance", &P::clearance, Bounds::nonNegative(kMaxClearance),
             "m added to the vehicle radius (0.7 m: MBP's robot box half width)"),
      number("unknown_radius", &P::unknown_radius, Bounds::nonNegative(),
             "m, radius within which unknown cells count as blocked; 0 = the vehicle radius"),
      number("local_box_xy", &P::local_box_xy, Bounds::positive(kMaxLocalBox),
             "m, half size of the local box around the root"),
      number("local_box_z", &P::local_box_z, Bounds::positive(kMaxLocalBox),
             "m, half height of the local box"),
      number("gain_unknown", &P::gain_unknown, Bounds::nonNegative(), "gain per unknown cell"),
      number("gain_free", &P::gain_free, Bounds::nonNegative(), "gain per free cell"),
      number("gain_occupied", &P::gain_occupied, Bounds::nonNegative(),
             "gain per occupied cell; one of the three > 0"),
      allowing(">= 0.1", number("gain_azimuth_step_deg", &P::gain_azimuth_step_deg,
                                Bounds::positive(), "deg between gain rays (VLP16 resolution)")),
      allowing(">= 0.1", number("gain_elevation_step_deg", &P::gain_elevation_step_deg,
                                Bounds::positive(), "deg between gain rays in elevation")),
      number("gain_range", &P::gain_range, Bounds::nonNegative(kMaxRange),
             "m, gain ray length; 0 = the sensor's range"),
      number("cluster_range", &P::cluster_range, Bounds::nonNegative(),
             "m, interior vertices this close share one gain (kdtree_range)"),
      number("min_path_length", &P::min_path_length, Bounds::nonNegative(),
             "m, shorter branches are not candidates"),
      allowing("0, >= 0.1",
               number("braking_deceleration", &P::braking_deceleration, Bounds::nonNegative(),
                      "m/s^2 of the braking check; 0 = max_acceleration")),
      allowing(">= 0.001", number("braking_step", &P::braking_step, Bounds::positive(),
                                  "s between checked braking states")),
      number("max_traverse_length", &P::max_traverse_length, Bounds::positive(),
             "m of the best branch flown per cycle (tuned 5; mbplanner_ros 10)"),
      number("replan_lead_time", &P::replan_lead_time, Bounds::nonNegative(),
             "s before the segment's end at which the next tree is planned"),
      integer("global_trigger_cycles", &P::global_trigger_cycles, Bounds::atLeast(1),
              "cycles without unknown in view before the global planner runs (tuned 6)"),
      number("global_distance_decay", &P::global_distance_decay, Bounds::nonNegative(),
             "1/m, frontier value = gain x exp(-decay x distance)"),
      number("graph_link_range", &P::graph_link_range, Bounds::positive(kMaxRange),
             "m, graph vertices this close are linked if the segment is free"),
      number("hold_duration", &P::hold_duration, Bounds::positive(),
             "s held at rest before retrying with new samples"),
      integer("max_failed_cycles", &P::max_failed_cycles, Bounds::atLeast(1),
              "cycles in a row at rest without a move before no_feasible_move"),
  };
  return table;
}

std::vector<ParamProblem> validate(const MbpParams& p) {
  std::vector<ParamProblem> out = checkParams(mbpParamTable(), p);
  // Rules between parameters and beyond a range.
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
  if (std::isfinite(p.primitive_time) && std::isfinite(p.step_time) && p.step_time > 0.0 &&
      p.step_time > p.primitive_time) {
    out.push_back({"step_time", "expected at most primitive_time"});
  }
  for (const auto& [field, step] :
       {std::pair{"gain_azimuth_step_deg", p.gain_azimuth_step_deg},
        std::pair{"gain_elevation_step_deg", p.gain_elevation_step_deg}}) {
    if (std::isfinite(step) && step > 0.0 && step < kMinGainStepDeg) {
      out.push_back({field, "expected at least 0.1 deg, got " + env::numberText(step)});
    }
  }
  if (std::isfinite(p.gain_unknown) && std::isfinite(p.gain_free) &&
      std::isfinite(p.gain_occupied) && p.gain_unknown + p.gain_free + p.gain_occupied <= 0.0) {
    out.push_back({"gain_unknown", "expected at least one gain weight > 0, all are 0"});
  }
  // The deceleration braking uses: braking_deceleration, or max_acceleration when it is 0 (and
  // the scenario's when that is 0 too: setup() then bounds the braking states it checks).
  const bool own_deceleration = p.braking_deceleration != 0.0;
  const double deceleration = own_deceleration ? p.braking_deceleration : p.max_acceleration;
  if (std::isfinite(deceleration) && deceleration > 0.0 && deceleration < kMinBrakingDeceleration) {
    out.push_back({own_deceleration ? "braking_deceleration" : "max_acceleration",
                   "expected a braking deceleration of at least 0.1 m/s^2, got " +
                       env::numberText(deceleration)});
  }
  if (std::isfinite(p.braking_step) && p.braking_step > 0.0 && p.braking_step < kMinBrakingStep) {
    out.push_back(
        {"braking_step", "expected at least 0.001 s, got " + env::numberText(p.braking_step)});
  }
  return out;
}

MbpParams mbpParamsFromYaml(env::YamlFields& fields) {
  return readParams(mbpParamTable(), fields, &validate);
}

}  // namespace peacock::planners
