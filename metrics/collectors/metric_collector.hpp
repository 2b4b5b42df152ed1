#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "metrics/io/episode_record.hpp"

namespace peacock::metrics {

/// One physics step after take-off: the vehicle's true state and the reference it tracks.
struct StepSample {
  double time_s = 0.0;  // episode time at the end of the step
  double dt_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_jerk = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_snap = Eigen::Vector3d::Zero();
};

/// One depth frame inserted into the map.
struct FrameSample {
  double time_s = 0.0;
  double mapped_volume_m3 = 0.0;            // inside the map bounds
  double mapped_volume_unbounded_m3 = 0.0;  // everywhere
};

/// One planning cycle.
struct PlanSample {
  double time_s = 0.0;
  double cpu_time_s = 0.0;  // thread CPU time measured by the runner
  bool recovery = false;
  std::uint64_t candidates_evaluated = 0;
  std::uint64_t map_lookups = 0;
  std::vector<std::pair<std::string, double>> counters;  // planner-specific, by name
};

/// Observes an episode and fills its part of the record. The runner calls every hook; a
/// collector overrides those it needs (design.md: collectors observe every step, frame, plan).
class MetricCollector {
 public:
  virtual ~MetricCollector() = default;
  virtual void onStep(const StepSample& /*sample*/) {}
  virtual void onFrame(const FrameSample& /*sample*/) {}
  virtual void onPlan(const PlanSample& /*sample*/) {}
  virtual void finish(EpisodeRecord& record, EpisodeTiming& timing) const = 0;
};

}  // namespace peacock::metrics
