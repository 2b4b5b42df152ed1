#pragma once

#include "metrics/collectors/metric_collector.hpp"

namespace peacock::metrics {

/// Duration, flight length (integral of speed), average velocity, tracking error against the
/// reference (RMS and max over the whole episode) and control effort (integrals of squared
/// jerk and snap of the reference).
class FlightCollector final : public MetricCollector {
 public:
  void onStep(const StepSample& sample) override;
  void finish(EpisodeRecord& record, EpisodeTiming& timing) const override;

 private:
  double duration_s_ = 0.0;
  double flight_length_m_ = 0.0;
  double squared_error_sum_ = 0.0;
  double max_error_m_ = 0.0;
  std::uint64_t steps_ = 0;
  double jerk_sq_ = 0.0;
  double snap_sq_ = 0.0;
};

}  // namespace peacock::metrics
