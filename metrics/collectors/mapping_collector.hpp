#pragma once

#include <vector>

#include "metrics/collectors/metric_collector.hpp"

namespace peacock::metrics {

/// Mapped volume (bounded and unbounded), average rate of mapping, mapping efficiency,
/// coverage of the observable volume, the volume at a reference time (the paper's duration,
/// for a time-aligned comparison), the time to 50 / 90 / 99 % of the observable volume, and the
/// volume-vs-time series (every frame).
class MappingCollector final : public MetricCollector {
 public:
  /// true_free_volume_m3: free volume inside the map bounds computed from the world geometry;
  /// observable_volume_m3: free volume connected to the start plus the obstacle cells bounding
  /// it, the coverage reference.
  MappingCollector(double true_free_volume_m3, double observable_volume_m3,
                   double reference_time_s);

  void onFrame(const FrameSample& sample) override;
  /// Needs the flight collector's duration and length: call after FlightCollector::finish.
  void finish(EpisodeRecord& record, EpisodeTiming& timing) const override;

  const std::vector<FrameSample>& series() const { return series_; }

 private:
  double true_free_volume_m3_;
  double observable_volume_m3_;
  double reference_time_s_;
  std::vector<FrameSample> series_;
};

/// The volume-vs-time series as CSV: time_s,mapped_volume_m3,mapped_volume_unbounded_m3.
std::string volumeSeriesCsv(const std::vector<FrameSample>& series);

}  // namespace peacock::metrics
