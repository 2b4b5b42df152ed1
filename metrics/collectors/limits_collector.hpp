#pragma once

#include "metrics/collectors/metric_collector.hpp"

namespace peacock::metrics {

/// A reference counts as over a limit only beyond this fraction above it, so that rounding in
/// a planner's own limit check (or a min-snap solve that touches the limit) is not a violation.
inline constexpr double kLimitTolerance = 0.01;

/// Fairness measured by the harness: the peak speed and acceleration of every reference the
/// runner tracks, and how many planning cycles asked for more than the scenario's
/// vehicle.max_speed or vehicle.max_acceleration (times 1 + kLimitTolerance).
class LimitsCollector final : public MetricCollector {
 public:
  LimitsCollector(double max_speed, double max_acceleration)
      : max_speed_(max_speed), max_acceleration_(max_acceleration) {}
  void onStep(const StepSample& sample) override;
  /// A new planning cycle starts: later steps count toward it.
  void onPlan(const PlanSample& sample) override;
  void finish(EpisodeRecord& record, EpisodeTiming& timing) const override;

 private:
  void closeCycle();

  double max_speed_;
  double max_acceleration_;
  double peak_speed_ = 0.0;
  double peak_acceleration_ = 0.0;
  bool cycle_over_speed_ = false;
  bool cycle_over_acceleration_ = false;
  std::uint64_t speed_violations_ = 0;
  std::uint64_t acceleration_violations_ = 0;
};

}  // namespace peacock::metrics
