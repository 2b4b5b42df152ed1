#include "planners/peacock/peacock_params.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

std::string str(double v) {
  std::string s = env::numberText(v);
  return s;
}

// An angle grid: count >= 1, limits finite, min <= max, |limits| < bound (exclusive).
void requireGrid(std::vector<ParamProblem>& out, const std::string& name, int count, double lo,
                 double hi, double bound) {
  if (count < 1) {
    out.push_back({name + "_count", "expected an integer >= 1, got " + env::numberText(count)});
  }
  const std::string min_field = name + "_min_deg";
  const std::string max_field = name + "_max_deg";
  bool ok = true;
  for (const auto& [field, v] : {std::pair{min_field, lo}, std::pair{max_field, hi}}) {
    if (!std::isfinite(v) || std::abs(v) >= bound) {
      out.push_back({field, "expected an angle in (-" + str(bound) + ", " + str(bound) +
                                ") degrees, got " + str(v)});
      ok = false;
    }
  }
  if (ok && lo > hi) {
    out.push_back({min_field, "expected " + min_field + " <= " + max_field + ", got " + str(lo) +
                                  " > " + str(hi)});
  }
}

}  // namespace

const char* toString(SecondStepOccupied mode) {
  switch (mode) {
    case SecondStepOccupied::whole_candidate:
      return "whole_candidate";
    case SecondStepOccupied::branch_only:
      return "branch_only";
  }
  return "unknown";
}

const char* toString(LimitRule rule) {
  switch (rule) {
    case LimitRule::time_scale:
      return "time_scale";
    case LimitRule::kill:
      return "kill";
  }
  return "unknown";
}

const char* toString(SpeedIs reading) {
  switch (reading) {
    case SpeedIs::nominal:
      return "nominal";
    case SpeedIs::peak:
      return "peak";
  }
  return "unknown";
}

PeacockParams literalAlgorithm1Params() {
  PeacockParams p;
  p.speed = 5.0;   // Table 2's v as the nominal speed
  p.period = 1.0;  // the T at which Eq. 4-5 as printed agree
  p.unknown_first_step_blocks = false;
  p.unknown_in_safety_ball_blocks = false;
  p.stopping_path_check = false;
  p.acceleration_check = false;
  p.speed_check = false;
  p.recovery_stop_first = false;
  p.recovery_toward_unknown = false;
  p.recovery_change_height = false;
  return p;
}

// Bounds on what sizes a planning cycle (docs/bad_input.md): far
// above the paper's values (T = 1 s, 9 x 9 x 7 = 567 branches, 0.5 m spacing).
constexpr double kMaxPeriod = 10.0;           // s
constexpr int kMaxGridCount = 1000;           // yaw_count, pitch_count, branch_count each
constexpr double kMaxBranches = 1e5;          // yaw_count x pitch_count x branch_count
constexpr double kMinSampleSpacing = 0.01;    // m, when not 0 (= the map resolution)
constexpr double kMaxRestStartFactor = 10.0;  // rest_start_period_factor
constexpr int kMaxSpeedLevels = 20;           // speed_levels: each adds a first-step set
constexpr double kMaxTimeScale = 10.0;        // time_scale_max
// The safety cache holds the cells of a ball of radius vehicle_radius + safety_margin around
// every checked point, so its memory grows with the cube of the margin: 500 m took 9.3 GB for
// a 5 s episode (issue 27). 2 m is four 0.5 m cells beyond Table 2's 0.1 m.
constexpr double kMaxSafetyMargin = 2.0;  // m
// The recovery probes step along rays this long; 1e6 m ran past 60 s for a 5 s episode with
// flight_volume_check off. 1 km is beyond any map this harness flies.
constexpr double kMaxProbeRange = 1000.0;  // m
// A yaw recovery is one trajectory segment this long: 1e300 s gave non-finite coefficients.
constexpr double kMaxRecoveryYawDuration = 60.0;  // s

std::vector<ParamProblem> validate(const PeacockParams& p) {
  std::vector<ParamProblem> out;
  requirePositive(out, "speed", p.speed);
  requirePositive(out, "period", p.period);
  if (p.period > kMaxPeriod)
    out.push_back({"period", "expected at most " + str(kMaxPeriod) + " s, got " + str(p.period)});
  for (const auto& [field, count] :
       {std::pair{"yaw_count", p.yaw_count}, std::pair{"pitch_count", p.pitch_count},
        std::pair{"branch_count", p.branch_count}}) {
    if (count > kMaxGridCount)
      out.push_back({field, "expected at most " + env::numberText(kMaxGridCount) + ", got " +
                                env::numberText(count)});
  }
  const double branches = static_cast<double>(p.yaw_count) * p.pitch_count * p.branch_count;
  if (branches > kMaxBranches) {
    out.push_back({"branch_count",
                   "expected yaw_count x pitch_count x branch_count <= 1e5 "
                   "branches per cycle, got " +
                       env::numberText(branches)});
  }
  if (p.sample_spacing > 0.0 && p.sample_spacing < kMinSampleSpacing) {
    out.push_back({"sample_spacing", "expected 0 (the map resolution) or at least " +
                                         str(kMinSampleSpacing) + " m, got " +
                                         str(p.sample_spacing)});
  }
  if (p.rest_start_period_factor > kMaxRestStartFactor) {
    out.push_back({"rest_start_period_factor",
                   "expected at most 10, got " + str(p.rest_start_period_factor)});
  }
  requireGrid(out, "yaw", p.yaw_count, p.yaw_min_deg, p.yaw_max_deg, 180.0);
  requireGrid(out, "pitch", p.pitch_count, p.pitch_min_deg, p.pitch_max_deg, 90.0);
  requireGrid(out, "branch", p.branch_count, p.branch_min_deg, p.branch_max_deg, 180.0);
  requireNonNegative(out, "sample_spacing", p.sample_spacing);
  if (p.search_depth < 1 || p.search_depth > 16) {
    out.push_back({"search_depth",
                   "expected an octree depth in 1..16, got " + env::numberText(p.search_depth)});
  }
  if (p.safety_search_depth < 1 || p.safety_search_depth > 16) {
    out.push_back({"safety_search_depth", "expected an octree depth in 1..16, got " +
                                              env::numberText(p.safety_search_depth)});
  }
  requireNonNegative(out, "score_free", p.score_free);
  if (!std::isfinite(p.score_unknown) || !(p.score_unknown > p.score_free)) {
    out.push_back({"score_unknown", "expected a finite number > score_free (" + str(p.score_free) +
                                        ") (Algorithm 1: b > a), got " + str(p.score_unknown)});
  }
  requireNonNegative(out, "safety_margin", p.safety_margin);
  requireAtMost(out, "safety_margin", p.safety_margin, kMaxSafetyMargin);
  if (!std::isfinite(p.recovery_yaw_step_deg) || p.recovery_yaw_step_deg == 0.0 ||
      std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back(
        {"recovery_yaw_step_deg",
         "expected a non-zero angle in [-180, 180] degrees, got " + str(p.recovery_yaw_step_deg)});
  }
  requirePositive(out, "recovery_yaw_duration", p.recovery_yaw_duration);
  requireAtMost(out, "recovery_yaw_duration", p.recovery_yaw_duration, kMaxRecoveryYawDuration);
  requirePositive(out, "recovery_brake_duration", p.recovery_brake_duration);
  requirePositive(out, "recovery_probe_range", p.recovery_probe_range);
  requireAtMost(out, "recovery_probe_range", p.recovery_probe_range, kMaxProbeRange);
  if (!std::isfinite(p.rest_start_period_factor) || p.rest_start_period_factor < 1.0) {
    out.push_back({"rest_start_period_factor",
                   "expected a number >= 1, got " + env::numberText(p.rest_start_period_factor)});
  }
  if (p.speed_levels < 1 || p.speed_levels > kMaxSpeedLevels) {
    out.push_back({"speed_levels", "expected an integer in 1.." + env::numberText(kMaxSpeedLevels) +
                                       ", got " + env::numberText(p.speed_levels)});
  }
  if (!std::isfinite(p.time_scale_max) || p.time_scale_max < 1.0 ||
      p.time_scale_max > kMaxTimeScale) {
    out.push_back({"time_scale_max", "expected a number in [1, " + str(kMaxTimeScale) + "], got " +
                                         str(p.time_scale_max)});
  }
  requirePositive(out, "recovery_height_step", p.recovery_height_step);
  if (p.max_consecutive_recoveries < 0) {
    out.push_back(
        {"max_consecutive_recoveries",
         "expected an integer >= 0, got " + env::numberText(p.max_consecutive_recoveries)});
  }
  return out;
}

PeacockParams peacockParamsFromYaml(env::YamlFields& fields) {
  PeacockParams p;
  fields.read("speed", p.speed);
  fields.read("period", p.period);
  fields.read("yaw_count", p.yaw_count);
  fields.read("yaw_min_deg", p.yaw_min_deg);
  fields.read("yaw_max_deg", p.yaw_max_deg);
  fields.read("pitch_count", p.pitch_count);
  fields.read("pitch_min_deg", p.pitch_min_deg);
  fields.read("pitch_max_deg", p.pitch_max_deg);
  fields.read("branch_count", p.branch_count);
  fields.read("branch_min_deg", p.branch_min_deg);
  fields.read("branch_max_deg", p.branch_max_deg);
  fields.read("sample_spacing", p.sample_spacing);
  fields.read("search_depth", p.search_depth);
  fields.read("safety_search_depth", p.safety_search_depth);
  fields.read("score_free", p.score_free);
  fields.read("score_unknown", p.score_unknown);
  std::string mode = toString(p.second_step_occupied);
  fields.read("second_step_occupied", mode);
  if (mode == "whole_candidate") {
    p.second_step_occupied = SecondStepOccupied::whole_candidate;
  } else if (mode == "branch_only") {
    p.second_step_occupied = SecondStepOccupied::branch_only;
  } else {
    fields.fail("second_step_occupied",
                "expected whole_candidate or branch_only, got '" + mode + "'");
  }
  std::string speed_is = toString(p.speed_is);
  fields.read("speed_is", speed_is);
  if (speed_is == "nominal") {
    p.speed_is = SpeedIs::nominal;
  } else if (speed_is == "peak") {
    p.speed_is = SpeedIs::peak;
  } else {
    fields.fail("speed_is", "expected nominal or peak, got '" + speed_is + "'");
  }
  std::string rule = toString(p.limit_rule);
  fields.read("limit_rule", rule);
  if (rule == "time_scale") {
    p.limit_rule = LimitRule::time_scale;
  } else if (rule == "kill") {
    p.limit_rule = LimitRule::kill;
  } else {
    fields.fail("limit_rule", "expected time_scale or kill, got '" + rule + "'");
  }
  fields.read("speed_levels", p.speed_levels);
  fields.read("time_scale_max", p.time_scale_max);
  fields.read("safety_check", p.safety_check);
  fields.read("safety_margin", p.safety_margin);
  fields.read("unknown_first_step_blocks", p.unknown_first_step_blocks);
  fields.read("unknown_in_safety_ball_blocks", p.unknown_in_safety_ball_blocks);
  fields.read("flight_volume_check", p.flight_volume_check);
  fields.read("acceleration_check", p.acceleration_check);
  fields.read("speed_check", p.speed_check);
  fields.read("stopping_path_check", p.stopping_path_check);
  fields.read("anchor_at_reference", p.anchor_at_reference);
  fields.read("rest_start_period_factor", p.rest_start_period_factor);
  fields.read("recovery_yaw_step_deg", p.recovery_yaw_step_deg);
  fields.read("recovery_toward_unknown", p.recovery_toward_unknown);
  fields.read("recovery_stop_first", p.recovery_stop_first);
  fields.read("recovery_probe_range", p.recovery_probe_range);
  fields.read("recovery_yaw_duration", p.recovery_yaw_duration);
  fields.read("recovery_brake_duration", p.recovery_brake_duration);
  fields.read("max_consecutive_recoveries", p.max_consecutive_recoveries);
  fields.read("recovery_change_height", p.recovery_change_height);
  fields.read("recovery_height_step", p.recovery_height_step);
  fields.finish();

  failOnProblems(fields, validate(p));
  return p;
}

}  // namespace peacock::planners
