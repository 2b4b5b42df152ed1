#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace peacock::metrics {

/// The paper's Table 3 columns for one episode.
struct Table3Metrics {
  double duration_s = 0.0;                    // from the end of take-off
  double flight_length_m = 0.0;               // integral of speed
  double average_velocity_mps = 0.0;          // flight length / duration
  double mapped_volume_m3 = 0.0;              // known space inside the scenario's map bounds
  double average_rate_of_mapping_m3ps = 0.0;  // mapped volume / duration
  double mapping_efficiency_m3pm = 0.0;       // mapped volume / flight length
};

/// Distribution summary of a per-cycle quantity.
struct Summary {
  double mean = 0.0;
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// A planner-specific per-cycle counter over the episode's cycles. Cycles that do not report
/// it count as 0 in the mean.
struct CounterSummary {
  std::string name;
  double total = 0.0;
  double mean = 0.0;  // total / cycles
  double max = 0.0;
};

/// Everything one episode reports (one JSON file, see ../shared/design.md "Results schema").
struct EpisodeRecord {
  // What ran.
  std::string scenario_file;
  std::string scenario_name;
  std::string planner;
  std::string planner_params;  // the parameters as the user gave them (YAML text; defaults not
                               // filled in: "{}" means every default)
  std::string mode;            // kinematic | dynamic
  std::uint64_t seed = 0;
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();  // after the seed's jitter
  double start_yaw = 0.0;                                    // rad, after the seed's jitter

  // How it ended.
  std::string status;  // goal_reached, crashed, time_limit, exploration_complete, no_feasible_move,
                       // planner_failed, diverged
  std::string status_detail;
  double end_time_s = 0.0;
  Eigen::Vector3d end_position = Eigen::Vector3d::Zero();
  double takeoff_duration_s = 0.0;  // not counted in the duration

  Table3Metrics table3;

  // Extras.
  double mapped_volume_unbounded_m3 = 0.0;
  double true_free_volume_m3 = 0.0;  // from the world geometry, inside the map bounds
  // What a sensor could ever map: the free volume connected to the start through free cells,
  // plus the obstacle cells that bound it (mapped volume counts occupied cells too).
  double observable_volume_m3 = 0.0;
  // mapped volume / observable volume (may differ from 1 by discretisation)
  double coverage = 0.0;
  double mapped_volume_at_reference_time_m3 =
      0.0;  // at the paper's duration, for time-aligned comparison
  double reference_time_s = 0.0;
  // false when the episode ended before reference_time: the volume above is then the volume
  // at its end, not at the reference time, and episode.json writes null for it.
  bool reference_time_reached = false;
  // Episode time (s, after take-off) of the first frame whose mapped volume reaches 50, 90 and
  // 99 % of the observable volume; NaN when the episode ended first (null in episode.json),
  // as the volume at the reference time is undefined then (issue 24).
  static constexpr std::array<double, 3> kCoverageLevels = {0.5, 0.9, 0.99};
  std::array<double, 3> time_to_coverage_s = {std::numeric_limits<double>::quiet_NaN(),
                                              std::numeric_limits<double>::quiet_NaN(),
                                              std::numeric_limits<double>::quiet_NaN()};
  double tracking_error_rms_m = 0.0;
  double tracking_error_max_m = 0.0;
  double control_effort_jerk_sq = 0.0;  // integral of |jerk|^2 of the reference, m^2/s^5
  double control_effort_snap_sq = 0.0;  // integral of |snap|^2 of the reference, m^2/s^7
  std::uint64_t cycles = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t collisions = 0;
  std::uint64_t frames = 0;
  std::uint64_t candidates_evaluated = 0;
  std::uint64_t map_lookups = 0;
  std::uint64_t map_hash = 0;
  std::vector<CounterSummary> planner_counters;  // sorted by name

  // The tracked reference against the scenario's limits (LimitsCollector), after take-off.
  double peak_reference_speed_mps = 0.0;
  double peak_reference_acceleration_mps2 = 0.0;
  std::uint64_t speed_limit_violations = 0;  // cycles whose reference exceeded vehicle.max_speed
  std::uint64_t acceleration_limit_violations = 0;  // ... vehicle.max_acceleration
  // The limits the planner reported it plans with after setup() (Planner::effectiveLimits):
  // infinity when it does not keep one, NaN when it was never set up (a take-off crash).
  double planner_max_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double planner_max_acceleration_mps2 = std::numeric_limits<double>::quiet_NaN();
  // Scenario planning_latency: its mode, the simulated time charged to planning over the
  // episode, and the largest jump of the reference when a plan took over after its latency.
  std::string planning_latency_mode = "none";
  double planning_latency_charged_s = 0.0;
  double planning_latency_max_switch_m = 0.0;

  // What ran, resolved: every planner parameter with its value, defaults included (YAML; ""
  // when the planner cannot list them), and every scenario value (YAML).
  std::string planner_resolved_params;
  std::string scenario_resolved;
};

/// "time_to_coverage_50_s", "_90_s", "_99_s": the episode.json key of
/// EpisodeRecord::time_to_coverage_s[k].
inline std::string timeToCoverageKey(std::size_t k) {
  static constexpr const char* kKeys[] = {"time_to_coverage_50_s", "time_to_coverage_90_s",
                                          "time_to_coverage_99_s"};
  return kKeys[k];
}

/// Measured costs of one episode. Kept apart from EpisodeRecord (and written to its own
/// file) because they vary run to run, while the record is bit-identical for equal inputs.
struct EpisodeTiming {
  Summary planning_cpu_ms;        // thread CPU time per planning cycle
  double wall_time_s = 0.0;       // whole episode; measured, reported, never used in a decision
  double real_time_factor = 0.0;  // simulated seconds (take-off included) / wall seconds
};

}  // namespace peacock::metrics
