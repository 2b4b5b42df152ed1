#include "planners/peacock/peacock_params.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "env/core/input_error.hpp"
#include "planners/param_table.hpp"

namespace peacock::planners {
namespace {

std::string str(double v) {
  std::string s = env::numberText(v);
  return s;
}

// An angle grid's limits: finite, min <= max, |limits| < bound (exclusive).
void requireGrid(std::vector<ParamProblem>& out, const std::string& name, double lo, double hi,
                 double bound) {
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

const ParamTable<PeacockParams>& peacockParamTable() {
  using P = PeacockParams;
  static const ParamTable<P> table = {
      number("speed", &P::speed, Bounds::positive(),
             "m/s, v of Eq. 4-5 (Table 2: 5 m/s; tuned 4); <= vehicle.max_speed"),
      number("period", &P::period, Bounds::positive(kMaxPeriod),
             "s, T of Eq. 4-5 (not in the paper; tuned 1.5)"),
      choice("speed_is", &P::speed_is, {{"nominal", SpeedIs::nominal}, {"peak", SpeedIs::peak}},
             "Table 2's v read as the steps' nominal speed or as their peak"),
      integer("yaw_count", &P::yaw_count, Bounds::atLeast(1, kMaxGridCount),
              "columns psi_i (Table 2: 9)"),
      allowing("(-180, 180)", number("yaw_min_deg", &P::yaw_min_deg, Bounds::any(),
                                     "deg, first column (Table 2: -60)")),
      allowing("(-180, 180)", number("yaw_max_deg", &P::yaw_max_deg, Bounds::any(),
                                     "deg, last column (Table 2: 60), >= yaw_min_deg")),
      integer("pitch_count", &P::pitch_count, Bounds::atLeast(1, kMaxGridCount),
              "rows theta_j (Table 2: 9)"),
      allowing("(-90, 90)", number("pitch_min_deg", &P::pitch_min_deg, Bounds::any(),
                                   "deg, first row (Table 2: -40)")),
      allowing("(-90, 90)", number("pitch_max_deg", &P::pitch_max_deg, Bounds::any(),
                                   "deg, last row (Table 2: 40), >= pitch_min_deg")),
      number("rest_start_period_factor", &P::rest_start_period_factor, Bounds::any(),
             "periods a first step from rest lasts, in [1, 10] (an addition)"),
      integer("branch_count", &P::branch_count, Bounds::atLeast(1, kMaxGridCount),
              "second-step branches per first step (Table 2: 7)"),
      allowing("(-180, 180)", number("branch_min_deg", &P::branch_min_deg, Bounds::any(),
                                     "deg, first branch relative to the heading (Table 2: -27)")),
      allowing("(-180, 180)", number("branch_max_deg", &P::branch_max_deg, Bounds::any(),
                                     "deg, last branch (Table 2: 27), >= branch_min_deg")),
      allowing("0, >= 0.01", number("sample_spacing", &P::sample_spacing, Bounds::nonNegative(),
                                    "m between sample points; 0 = the map resolution")),
      integer("search_depth", &P::search_depth, Bounds::atLeast(1, 16),
              "octree depth scored (Table 2: 15, 1 m cells)"),
      number("score_free", &P::score_free, Bounds::nonNegative(), "a, score of a free point"),
      allowing("> score_free", number("score_unknown", &P::score_unknown, Bounds::any(),
                                      "b, score of an unknown point (Algorithm 1: b > a)")),
      choice("second_step_occupied", &P::second_step_occupied,
             {{"whole_candidate", SecondStepOccupied::whole_candidate},
              {"branch_only", SecondStepOccupied::branch_only}},
             "what an occupied second-step point kills (literal: the whole candidate)"),
      flag("safety_check", &P::safety_check,
           "block points whose safety ball meets an occupied cell (an addition)"),
      number("safety_margin", &P::safety_margin, Bounds::nonNegative(kMaxSafetyMargin),
             "m added to the vehicle radius for the safety ball"),
      integer("safety_search_depth", &P::safety_search_depth, Bounds::atLeast(1, 16),
              "octree depth of the cells the safety ball is tested against (16: 0.5 m)"),
      flag("unknown_first_step_blocks", &P::unknown_first_step_blocks,
           "an unknown first-step point blocks its candidate (an addition)"),
      flag("unknown_in_safety_ball_blocks", &P::unknown_in_safety_ball_blocks,
           "an unknown cell in a first-step point's safety ball blocks it (an addition)"),
      flag("flight_volume_check", &P::flight_volume_check,
           "points outside the flight volume are blocked (an addition)"),
      flag("acceleration_check", &P::acceleration_check,
           "first steps above vehicle.max_acceleration are time-scaled or blocked (an addition)"),
      flag("speed_check", &P::speed_check,
           "first steps above vehicle.max_speed are time-scaled or blocked (an addition)"),
      choice("limit_rule", &P::limit_rule,
             {{"time_scale", LimitRule::time_scale}, {"kill", LimitRule::kill}},
             "a first step above a checked limit is stretched in time or blocked (the variant)"),
      integer("speed_levels", &P::speed_levels, Bounds::atLeast(1, kMaxSpeedLevels),
              "end-speed levels a time-scaled step may drop to"),
      allowing("[1, 10]", number("time_scale_max", &P::time_scale_max, Bounds::any(),
                                 "longest stretch of a first step's nominal duration")),
      flag("stopping_path_check", &P::stopping_path_check,
           "the straight stopping path beyond a first step must be clear (an addition)"),
      flag("anchor_at_reference", &P::anchor_at_reference,
           "plan from the previous reference (true) or the measured state"),
      allowing("[-180, 180], != 0",
               number("recovery_yaw_step_deg", &P::recovery_yaw_step_deg, Bounds::any(),
                      "deg, yaw in place per recovery step (positive: counter-clockwise)")),
      flag("recovery_stop_first", &P::recovery_stop_first,
           "a moving vehicle with nothing to score first brakes and replans from rest"),
      flag("recovery_toward_unknown", &P::recovery_toward_unknown,
           "the first recovery yaw turns toward the side with more unknown space"),
      number("recovery_probe_range", &P::recovery_probe_range, Bounds::positive(kMaxProbeRange),
             "m, reach of the recovery's side and height probes"),
      number("recovery_yaw_duration", &P::recovery_yaw_duration,
             Bounds::positive(kMaxRecoveryYawDuration), "s per recovery yaw step"),
      number("recovery_brake_duration", &P::recovery_brake_duration, Bounds::positive(),
             "s to brake from the current velocity to rest"),
      integer("max_consecutive_recoveries", &P::max_consecutive_recoveries, Bounds::atLeast(0),
              "recoveries in a row before no_informative_move"),
      flag("recovery_change_height", &P::recovery_change_height,
           "a recovery may move to another height where the rest bunch scores (an addition)"),
      number("recovery_height_step", &P::recovery_height_step, Bounds::positive(),
             "m between the heights a recovery probes"),
  };
  return table;
}

std::vector<ParamProblem> validate(const PeacockParams& p) {
  std::vector<ParamProblem> out = checkParams(peacockParamTable(), p);
  // Rules between parameters and beyond a range.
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
  requireGrid(out, "yaw", p.yaw_min_deg, p.yaw_max_deg, 180.0);
  requireGrid(out, "pitch", p.pitch_min_deg, p.pitch_max_deg, 90.0);
  requireGrid(out, "branch", p.branch_min_deg, p.branch_max_deg, 180.0);
  if (!std::isfinite(p.score_unknown) || !(p.score_unknown > p.score_free)) {
    out.push_back({"score_unknown", "expected a finite number > score_free (" + str(p.score_free) +
                                        ") (Algorithm 1: b > a), got " + str(p.score_unknown)});
  }
  if (!std::isfinite(p.recovery_yaw_step_deg) || p.recovery_yaw_step_deg == 0.0 ||
      std::abs(p.recovery_yaw_step_deg) > 180.0) {
    out.push_back(
        {"recovery_yaw_step_deg",
         "expected a non-zero angle in [-180, 180] degrees, got " + str(p.recovery_yaw_step_deg)});
  }
  if (!std::isfinite(p.rest_start_period_factor) || p.rest_start_period_factor < 1.0 ||
      p.rest_start_period_factor > kMaxRestStartFactor) {
    out.push_back({"rest_start_period_factor", "expected a number in [1, " +
                                                   str(kMaxRestStartFactor) + "], got " +
                                                   str(p.rest_start_period_factor)});
  }
  if (!std::isfinite(p.time_scale_max) || p.time_scale_max < 1.0 ||
      p.time_scale_max > kMaxTimeScale) {
    out.push_back({"time_scale_max", "expected a number in [1, " + str(kMaxTimeScale) + "], got " +
                                         str(p.time_scale_max)});
  }
  return out;
}

PeacockParams peacockParamsFromYaml(env::YamlFields& fields) {
  return readParams(peacockParamTable(), fields, &validate);
}

}  // namespace peacock::planners
