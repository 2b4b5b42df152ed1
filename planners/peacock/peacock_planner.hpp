#pragma once

#include <optional>
#include <string>

#include "planners/peacock/peacock_bunch.hpp"
#include "planners/peacock/peacock_params.hpp"
#include "planners/peacock/peacock_scorer.hpp"
#include "planners/planner.hpp"

namespace peacock::planners {

/// Peacock Exploration (Lee, Choi, Myung; Section 3): a precomputed bunch of minimum-snap
/// trajectories scored against the OctoMap by Algorithm 1; the best first step is tracked as
/// a receding-horizon move.
///
/// plan(): picks the bunch's start level from the vehicle's horizontal speed (the nearest level;
/// with limit_rule kill: >= v/2 cruise, else rest, i.e. the first cycle and after a recovery),
/// scores, and returns the best first step re-anchored at the current position and yaw with
/// replan_after = its whole duration.
/// When every candidate scores 0 it returns a recovery (PlanStatus::recovery). A moving vehicle
/// with recovery_stop_first only brakes to rest (once) and re-plans from rest. Otherwise: brake
/// from the current velocity to rest over recovery_brake_duration (skipped at rest), then yaw in
/// place
/// by recovery_yaw_step_deg over recovery_yaw_duration (explicit yaw, rest-to-rest min-snap
/// profile), in the sense recoverySense() picks at the first recovery of a sequence;
/// replan_after = the whole manoeuvre. After max_consecutive_recoveries such cycles
/// in a row, a further all-zero cycle returns no_feasible_move when every candidate of that
/// cycle was killed by a rule (the counts by rule are in the message), else no_informative_move
/// (with a brake-or-hold trajectory, so a runner that keeps tracking stays put). Any move resets
/// the count. With recovery_change_height, a recovery at rest first tries a vertical move
/// (heightMove(); once per heading: again only after a yaw step), which does not count toward
/// max_consecutive_recoveries (the yaws bound it). Every cycle reports the candidates killed by
/// each rule as PlanStats::counters (killed_acceleration, killed_speed, ...), whether it started
/// from rest (from_rest) right after a moving cycle (stops), and a move whether its step was
/// time-scaled (time_scaled); a height probe reports height_probes and height_moves. The
/// recovery brake never asks more than the context's max_acceleration.
class PeacockPlanner final : public Planner {
 public:
  /// Throws std::invalid_argument listing every problem of validate(params).
  explicit PeacockPlanner(const PeacockParams& params);

  std::string name() const override { return "peacock"; }
  /// Precomputes the bunch. Throws env::InputError when the context contradicts the params
  /// (speed above max_speed, non-positive resolution with sample_spacing = 0, bad radius).
  void setup(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  PlannerLimits effectiveLimits() const override;

  const PeacockParams& params() const { return params_; }
  /// The precomputed bunch; throws std::logic_error before setup().
  const PeacockBunch& bunch() const;
  /// Score of the latest plan() (empty matrix before the first).
  const ScoreResult& lastScore() const { return last_score_; }
  int lastLevel() const { return last_level_; }
  int consecutiveRecoveries() const { return recoveries_; }
  /// +1 (counter-clockwise) or -1: the side, left or right of the heading, with more unknown
  /// cells in view (rays every 15 deg from 45 to 135 deg off the heading at the vehicle's
  /// altitude, each stopped by the first occupied cell, the flight volume or
  /// recovery_probe_range); ties, and recovery_toward_unknown = false, give +1.
  int recoverySense(const env::VehicleState& state, const env::OccupancyMap& map) const;

 private:
  // Seconds to brake from the current velocity so that the vehicle (radius + margin) stops
  // before the first cell ahead that is not known free or leaves the flight volume
  // (recovery_brake_duration at most).
  double brakeDuration(const env::VehicleState& state, const env::OccupancyMap& map) const;
  // A vertical move at rest to the nearest height (recovery_height_step apart, up first on a
  // tie of distance and score, at most recovery_probe_range away) reached along a clear
  // vertical path at which the rest bunch scores > 0 with the current yaw; empty when none.
  // The move is the rest-to-rest minimum-snap profile, timed within max_speed and
  // max_acceleration, holding the yaw. probes counts the heights scored.
  std::optional<env::Trajectory> heightMove(const env::VehicleState& state,
                                            const env::OccupancyMap& map, int& probes);
  env::Trajectory stopTrajectory(const env::VehicleState& state, const env::OccupancyMap& map,
                                 double yaw_step, double hold) const;

  PeacockParams params_;
  std::optional<PeacockBunch> bunch_;
  std::optional<PeacockScorer> scorer_;
  double clearance_ = 0.0;                 // vehicle radius + safety margin, m
  double max_acceleration_ = 0.0;          // the context's limit (+infinity when not given)
  double max_speed_ = 0.0;                 // the context's limit
  double brake_peak_per_unit_ = 0.0;       // brake's peak acceleration x duration / speed
  double move_peak_speed_per_unit_ = 0.0;  // rest-to-rest move: peak speed x duration / distance
  double move_peak_acceleration_per_unit_ = 0.0;  // ... peak acceleration x duration^2 / distance
  std::vector<env::Aabb> flight_volume_;          // empty: no limit (or flight_volume_check off)
  ScoreResult last_score_;
  int last_level_ = 0;
  int recoveries_ = 0;
  int recovery_sense_ = 1;
  bool braked_ = false;        // the latest plan was a brake-only recovery (recovery_stop_first)
  bool height_tried_ = false;  // heightMove() ran since the last yaw step or move
};

}  // namespace peacock::planners
