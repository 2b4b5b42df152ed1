#include "planners/peacock/peacock_planner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/trajectory/min_snap.hpp"

namespace peacock::planners {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kAtRest = 1e-3;  // m/s below which no brake segment is needed

// Peak |acceleration| of the brake from speed 1 to rest over 1 s (distance 1/2, zero
// acceleration and jerk at both ends); it scales as speed / duration. About 1.875.
double unitBrakePeakAcceleration() {
  env::BoundaryState from;
  from.velocity = Eigen::Vector3d::UnitX();
  env::BoundaryState to;
  to.position = Eigen::Vector3d(0.5, 0.0, 0.0);
  const env::Trajectory brake({env::minSnapSegment(from, to, 1.0)});
  double peak = 0.0;
  constexpr int kSamples = 1000;
  for (int i = 0; i <= kSamples; ++i)
    peak = std::max(peak, brake.sample(static_cast<double>(i) / kSamples).acceleration.norm());
  return peak;
}

// Peak speed and acceleration of the rest-to-rest minimum-snap move over distance 1 in 1 s:
// 35/16 and about 7.5; they scale as distance / duration and distance / duration^2.
std::pair<double, double> unitMovePeaks() {
  env::BoundaryState to;
  to.position = Eigen::Vector3d::UnitX();
  const env::Trajectory move({env::minSnapSegment(env::BoundaryState{}, to, 1.0)});
  double speed = 0.0;
  double acceleration = 0.0;
  constexpr int kSamples = 1000;
  for (int i = 0; i <= kSamples; ++i) {
    const env::ReferenceSample s = move.sample(static_cast<double>(i) / kSamples);
    speed = std::max(speed, s.velocity.norm());
    acceleration = std::max(acceleration, s.acceleration.norm());
  }
  return {speed, acceleration};
}

// The counts of candidates killed by each rule, for the plan's counters and messages.
std::vector<std::pair<std::string, double>> killCounters(const KillCounts& k) {
  return {{"killed_acceleration", static_cast<double>(k.acceleration)},
          {"killed_speed", static_cast<double>(k.speed)},
          {"killed_flight_volume", static_cast<double>(k.flight_volume)},
          {"killed_first_step_occupied", static_cast<double>(k.first_step_occupied)},
          {"killed_first_step_unknown", static_cast<double>(k.first_step_unknown)},
          {"killed_stopping_path", static_cast<double>(k.stopping_path)},
          {"killed_second_step", static_cast<double>(k.second_step)}};
}

std::string describeKills(const KillCounts& k) {
  std::string s;
  for (const auto& [name, value] : killCounters(k)) {
    if (!s.empty()) s += ", ";
    s += std::to_string(static_cast<std::uint64_t>(value)) + " " + name.substr(7);
  }
  return s;
}

}  // namespace

PeacockPlanner::PeacockPlanner(const PeacockParams& params) : params_(params) {
  const std::vector<ParamProblem> problems = validate(params_);
  if (!problems.empty()) {
    throw std::invalid_argument("PeacockPlanner: " + describe(problems));
  }
}

void PeacockPlanner::setup(const PlannerContext& context) {
  if (!std::isfinite(context.vehicle_radius) || context.vehicle_radius < 0.0) {
    throw env::InputError(
        "", 0, "vehicle_radius",
        "expected a finite number >= 0, got " + env::numberText(context.vehicle_radius));
  }
  if (!(params_.speed <= context.max_speed)) {
    throw env::InputError("", 0, "speed",
                          "peacock speed " + env::numberText(params_.speed) +
                              " m/s exceeds the scenario's max_speed " +
                              env::numberText(context.max_speed) + " m/s");
  }
  double spacing = params_.sample_spacing;
  if (spacing == 0.0) {
    if (!std::isfinite(context.map_resolution) || context.map_resolution <= 0.0) {
      throw env::InputError("", 0, "map_resolution",
                            "sample_spacing 0 means the map resolution, which must be > 0, got " +
                                env::numberText(context.map_resolution));
    }
    spacing = context.map_resolution;
  }
  // The bunch stores every step's sample points, so their number is its memory: each first step
  // (from rest and moving) and second step is at most about 2 v T long (v T x the rest factor
  // from rest), each stopping path v * recovery_brake_duration / 2. This estimate gives the
  // paper's bunch 3e4 points; the bound is 2e6 (1e7 points took 850 MB and 30 s under ASan).
  constexpr double kMaxBunchPoints = 2e6;
  // With time_scale there are speed_levels + 1 first-step sets and up to speed_levels
  // second-step sets; a stretched step is no longer than about twice its chord either.
  const bool time_scale = params_.limit_rule == LimitRule::time_scale;
  const double first_sets = time_scale ? params_.speed_levels + 1.0 : 2.0;
  const double second_sets = time_scale ? params_.speed_levels : 1.0;
  const double first = static_cast<double>(params_.yaw_count) * params_.pitch_count;
  const double step_points = 2.0 * params_.speed * params_.period *
                                 std::max(1.0, params_.rest_start_period_factor) / spacing +
                             1.0;
  const double stop_points = 0.5 * params_.speed * params_.recovery_brake_duration / spacing + 1.0;
  const double bunch_points =
      (first_sets * first + second_sets * first * params_.branch_count) * step_points +
      first * stop_points;
  if (!(bunch_points <= kMaxBunchPoints)) {
    throw env::InputError(
        "", 0, "sample_spacing",
        "expected a bunch of at most 2e6 sample points (yaw_count x pitch_count x (2 + "
        "branch_count) steps of about 2 speed x period / sample_spacing points, and the "
        "stopping paths), got about " +
            env::numberText(bunch_points) + " at sample spacing " + env::numberText(spacing) +
            " m");
  }
  if (params_.acceleration_check &&
      !(context.max_acceleration > 0.0 && std::isfinite(context.max_acceleration))) {
    throw env::InputError(
        "", 0, "max_acceleration",
        "expected a finite number > 0 (m/s^2), got " + env::numberText(context.max_acceleration));
  }
  // time_scale stretches steps to the limits that are checked (none when both checks are off).
  constexpr double kNone = std::numeric_limits<double>::infinity();
  bunch_.emplace(params_, spacing, params_.speed_check ? context.max_speed : kNone,
                 params_.acceleration_check ? context.max_acceleration : kNone);
  scorer_.emplace(params_, context.vehicle_radius, context.flight_volume, context.max_acceleration,
                  context.max_speed);
  max_acceleration_ = context.max_acceleration > 0.0 && std::isfinite(context.max_acceleration)
                          ? context.max_acceleration
                          : std::numeric_limits<double>::infinity();
  max_speed_ = context.max_speed;
  clearance_ = context.vehicle_radius + params_.safety_margin;
  brake_peak_per_unit_ = unitBrakePeakAcceleration();
  std::tie(move_peak_speed_per_unit_, move_peak_acceleration_per_unit_) = unitMovePeaks();
  flight_volume_ = params_.flight_volume_check ? context.flight_volume : std::vector<env::Aabb>{};
  last_score_ = ScoreResult{};
  last_level_ = 0;
  recoveries_ = 0;
  recovery_sense_ = 1;
  braked_ = false;
  height_tried_ = false;
}

const PeacockBunch& PeacockPlanner::bunch() const {
  if (!bunch_) throw std::logic_error("PeacockPlanner::bunch: setup() has not run");
  return *bunch_;
}

double PeacockPlanner::brakeDuration(const env::VehicleState& state,
                                     const env::OccupancyMap& map) const {
  // A rest-to-rest style brake over Tb covers v Tb / 2, so stopping within d needs
  // Tb = 2 d / v. Walk the straight line ahead at the finest depth to find d.
  const double speed = state.velocity.norm();
  const double nominal = params_.recovery_brake_duration;
  const Eigen::Vector3d direction = state.velocity / speed;
  const double reach = 0.5 * nominal * speed + clearance_;
  const double step = 0.5 * map.params().resolution;
  double free_distance = reach;
  for (double d = step; d <= reach; d += step) {
    const Eigen::Vector3d p = state.position + d * direction;
    if (!env::withinFlightVolume(flight_volume_, p) || map.state(p, 16) != env::CellState::free) {
      free_distance = d;
      break;
    }
  }
  const double stop_within = std::max(free_distance - clearance_, 0.0);
  // Never shorter than the acceleration limit allows (the brake peaks near 1.875 v / Tb:
  // 0.94 s from 5 m/s at 10 m/s^2, 2.3 m, inside the stopping path the scorer keeps clear),
  // nor than a tenth of the nominal brake.
  const double shortest = brake_peak_per_unit_ * speed / max_acceleration_;
  return std::max(shortest, std::clamp(2.0 * stop_within / speed, 0.1 * nominal, nominal));
}

int PeacockPlanner::recoverySense(const env::VehicleState& state,
                                  const env::OccupancyMap& map) const {
  if (!params_.recovery_toward_unknown) return 1;
  const double step = 0.5 * map.params().resolution;
  int unknown[2] = {0, 0};  // left (+), right (-)
  for (int side = 0; side < 2; ++side) {
    for (int degrees = 45; degrees <= 135; degrees += 15) {
      const double angle = state.yaw + (side == 0 ? 1.0 : -1.0) * degrees * kDegToRad;
      const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 0.0);
      for (double d = step; d <= params_.recovery_probe_range; d += step) {
        const Eigen::Vector3d p = state.position + d * direction;
        if (!env::withinFlightVolume(flight_volume_, p)) break;
        const env::CellState cell = map.state(p, 16);
        if (cell == env::CellState::occupied) break;
        if (cell == env::CellState::unknown) ++unknown[side];
      }
    }
  }
  return unknown[1] > unknown[0] ? -1 : 1;
}

env::Trajectory PeacockPlanner::stopTrajectory(const env::VehicleState& state,
                                               const env::OccupancyMap& map, double yaw_step,
                                               double hold) const {
  // Built in the body frame (origin at the vehicle, x along its yaw), then re-anchored.
  const Eigen::Matrix3d to_body =
      Eigen::AngleAxisd(-state.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<env::PolynomialSegment> segments;
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  if (state.velocity.norm() > kAtRest) {
    // Brake to rest over the distance a linear deceleration would cover: v Tb / 2, with Tb
    // short enough to stop before what lies ahead (an addition: the paper has no recovery).
    const double duration = brakeDuration(state, map);
    env::BoundaryState from;
    from.velocity = to_body * state.velocity;
    env::BoundaryState to;
    to.position = 0.5 * duration * from.velocity;
    env::PolynomialSegment brake = env::minSnapSegment(from, to, duration);
    brake.explicit_yaw = true;  // hold the heading; "face the velocity" is undefined at rest
    segments.push_back(brake);
    rest = to.position;
  }
  if (yaw_step != 0.0) {
    segments.push_back(env::yawInPlaceSegment(rest, 0.0, yaw_step, params_.recovery_yaw_duration));
  } else if (segments.empty()) {
    segments.push_back(env::yawInPlaceSegment(rest, 0.0, 0.0, hold));
  }
  return env::Trajectory(std::move(segments)).transformed(state.yaw, state.position);
}

PlanResult PeacockPlanner::plan(const PlanRequest& request) {
  PlanResult result;
  if (!bunch_ || !scorer_) {
    result.status = PlanStatus::failed;
    result.message = "PeacockPlanner::plan called before setup";
    return result;
  }
  env::VehicleState state = request.state;
  if (params_.anchor_at_reference && request.reference != nullptr) {
    state.position = request.reference->position;
    state.velocity = request.reference->velocity;
  }
  if (!state.position.allFinite() || !state.velocity.allFinite() || !std::isfinite(state.yaw)) {
    result.status = PlanStatus::failed;
    result.message = "PeacockPlanner::plan: non-finite vehicle state";
    return result;
  }
  // A moving level when the vehicle already flies (at about v, or at the end speed of a
  // time-scaled step), anchored at its direction of travel so the new reference continues the
  // current velocity (the camera's yaw lags it in turns); from rest, at the body heading.
  const double horizontal_speed = state.velocity.head<2>().norm();
  const int previous_level = last_level_;  // 0 before the first cycle
  last_level_ = bunch_->levelFor(horizontal_speed);
  const double anchor_yaw =
      last_level_ > 0 ? std::atan2(state.velocity.y(), state.velocity.x()) : state.yaw;

  last_score_ = scorer_->score(*bunch_, last_level_, request.map, state.position, anchor_yaw);
  result.stats.candidates_evaluated = last_score_.candidates;
  result.stats.map_lookups = last_score_.lookups;
  result.stats.counters = killCounters(last_score_.killed);
  // Cycles planned from rest (take-off, recoveries, after a brake), and of them those right
  // after a moving one: the vehicle came to rest, the stop-and-go count.
  result.stats.counters.emplace_back("from_rest", last_level_ == 0 ? 1.0 : 0.0);
  result.stats.counters.emplace_back("stops", last_level_ == 0 && previous_level > 0 ? 1.0 : 0.0);

  if (last_score_.max_score > 0.0) {
    recoveries_ = 0;
    braked_ = false;
    height_tried_ = false;
    const int candidate = bunch_->index(last_score_.best_row, last_score_.best_col);
    result.status = PlanStatus::ok;
    result.stats.counters.emplace_back("time_scaled",
                                       bunch_->timeScaled(last_level_, candidate) ? 1.0 : 0.0);
    result.trajectory = env::Trajectory({bunch_->firstStep(last_level_, candidate)})
                            .transformed(anchor_yaw, state.position);
    result.replan_after = result.trajectory.duration();
    return result;
  }

  // Every candidate killed by a rule means nothing feasible; a feasible candidate that
  // scores 0 means nothing informative (only with score_free = 0 and no unknown point).
  const bool all_killed = last_score_.killed.total() == last_score_.candidates;
  const std::string why = "all " + std::to_string(last_score_.candidates) +
                          " candidates scored 0 (killed: " + describeKills(last_score_.killed) +
                          ")";
  if (recoveries_ >= params_.max_consecutive_recoveries) {
    result.status = all_killed ? PlanStatus::no_feasible_move : PlanStatus::no_informative_move;
    result.trajectory = stopTrajectory(state, request.map, 0.0, params_.period);
    result.replan_after = result.trajectory.duration();
    result.message = (all_killed ? "no feasible move: " : "no informative move: ") + why +
                     " after " + std::to_string(recoveries_) + " consecutive recoveries";
    return result;
  }
  if (params_.recovery_stop_first && recoveries_ == 0 && !braked_ &&
      state.velocity.norm() > kAtRest) {
    braked_ = true;  // once: a tracking residue must not turn into an endless brake loop
    result.status = PlanStatus::recovery;
    result.trajectory = stopTrajectory(state, request.map, 0.0, 0.0);
    result.replan_after = result.trajectory.duration();
    result.message = why + "; braking to re-plan from rest";
    return result;
  }
  if (params_.recovery_change_height && !height_tried_ && state.velocity.norm() <= kAtRest) {
    height_tried_ = true;  // once per heading: a yaw step re-arms it
    int probes = 0;
    std::optional<env::Trajectory> move = heightMove(state, request.map, probes);
    result.stats.counters.emplace_back("height_probes", static_cast<double>(probes));
    if (move) {
      result.status = PlanStatus::recovery;
      const double dz = move->sample(move->duration()).position.z() - state.position.z();
      result.trajectory = std::move(*move);
      result.replan_after = result.trajectory.duration();
      result.stats.counters.emplace_back("height_moves", 1.0);
      result.message = why + "; recovery: " + (dz > 0.0 ? "climbing" : "descending") + " by " +
                       std::to_string(std::abs(dz)) + " m, where the rest bunch scores > 0";
      return result;
    }
  }
  if (recoveries_ == 0) recovery_sense_ = recoverySense(state, request.map);
  ++recoveries_;
  height_tried_ = false;
  result.status = PlanStatus::recovery;
  const double yaw_step = recovery_sense_ * params_.recovery_yaw_step_deg;
  result.trajectory = stopTrajectory(state, request.map, yaw_step * kDegToRad, 0.0);
  result.replan_after = result.trajectory.duration();
  result.message = why + "; recovery " + std::to_string(recoveries_) + " of " +
                   std::to_string(params_.max_consecutive_recoveries) + ": yaw in place by " +
                   std::to_string(yaw_step) + " deg";
  return result;
}

std::optional<env::Trajectory> PeacockPlanner::heightMove(const env::VehicleState& state,
                                                          const env::OccupancyMap& map,
                                                          int& probes) {
  const double step = params_.recovery_height_step;
  const int max_k = static_cast<int>(std::floor(params_.recovery_probe_range / step + 1e-9));
  bool open[2] = {true, true};  // up, down: a blocked vertical path ends that direction
  double best_dz = 0.0;
  double best_score = 0.0;
  for (int k = 1; k <= max_k && best_score == 0.0 && (open[0] || open[1]); ++k) {
    for (int side = 0; side < 2; ++side) {
      if (!open[side]) continue;
      const double sign = side == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d from = state.position + Eigen::Vector3d(0, 0, sign * (k - 1) * step);
      const Eigen::Vector3d to = state.position + Eigen::Vector3d(0, 0, sign * k * step);
      if (!scorer_->segmentClear(map, from, to)) {
        open[side] = false;
        continue;
      }
      ++probes;
      const ScoreResult r = scorer_->score(*bunch_, 0, map, to, state.yaw);
      if (r.max_score > best_score) {  // strict: up wins a tie
        best_score = r.max_score;
        best_dz = sign * k * step;
      }
    }
  }
  if (best_score == 0.0) return std::nullopt;
  // Shortest rest-to-rest duration within both limits (peaks scale as d / T and d / T^2).
  const double d = std::abs(best_dz);
  const double duration =
      std::max({move_peak_speed_per_unit_ * d / max_speed_,
                std::sqrt(move_peak_acceleration_per_unit_ * d / max_acceleration_), 1e-3});
  env::BoundaryState from;
  from.position = state.position;
  env::BoundaryState to;
  to.position = state.position + Eigen::Vector3d(0.0, 0.0, best_dz);
  env::PolynomialSegment move = env::minSnapSegment(from, to, duration);
  move.explicit_yaw = true;  // hold the heading the probe scored
  move.yaw_coefficients.setZero();
  move.yaw_coefficients(0) = state.yaw;
  return env::Trajectory({move});
}

PlannerLimits PeacockPlanner::effectiveLimits() const {
  // The speed and acceleration checks keep the limits; a variant with a check off does not.
  constexpr double kUnkept = std::numeric_limits<double>::infinity();
  return {params_.speed_check ? max_speed_ : kUnkept,
          params_.acceleration_check ? max_acceleration_ : kUnkept};
}

}  // namespace peacock::planners
