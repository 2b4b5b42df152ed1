#include "metrics/collectors/mapping_collector.hpp"

#include "metrics/io/number_format.hpp"

#include <limits>
#include <string>

namespace peacock::metrics {

MappingCollector::MappingCollector(double true_free_volume_m3, double observable_volume_m3,
                                   double reference_time_s)
    : true_free_volume_m3_(true_free_volume_m3),
      observable_volume_m3_(observable_volume_m3),
      reference_time_s_(reference_time_s) {}

void MappingCollector::onFrame(const FrameSample& sample) { series_.push_back(sample); }

void MappingCollector::finish(EpisodeRecord& record, EpisodeTiming& /*timing*/) const {
  const FrameSample last = series_.empty() ? FrameSample{} : series_.back();
  Table3Metrics& t = record.table3;
  t.mapped_volume_m3 = last.mapped_volume_m3;
  record.mapped_volume_unbounded_m3 = last.mapped_volume_unbounded_m3;
  t.average_rate_of_mapping_m3ps = t.duration_s > 0.0 ? t.mapped_volume_m3 / t.duration_s : 0.0;
  t.mapping_efficiency_m3pm =
      t.flight_length_m > 0.0 ? t.mapped_volume_m3 / t.flight_length_m : 0.0;
  record.true_free_volume_m3 = true_free_volume_m3_;
  record.observable_volume_m3 = observable_volume_m3_;
  record.coverage = observable_volume_m3_ > 0.0 ? t.mapped_volume_m3 / observable_volume_m3_ : 0.0;
  record.frames = series_.size();
  // Last frame at or before the reference time; an episode that ended before it has none.
  record.reference_time_s = reference_time_s_;
  record.reference_time_reached = t.duration_s >= reference_time_s_;
  record.mapped_volume_at_reference_time_m3 = 0.0;
  for (const FrameSample& sample : series_) {
    if (sample.time_s > reference_time_s_) break;
    record.mapped_volume_at_reference_time_m3 = sample.mapped_volume_m3;
  }
  // First frame at each coverage level (the mapped volume can fall back when cells flip, so
  // the first crossing counts, not the last).
  for (std::size_t k = 0; k < EpisodeRecord::kCoverageLevels.size(); ++k) {
    record.time_to_coverage_s[k] = std::numeric_limits<double>::quiet_NaN();
    if (!(observable_volume_m3_ > 0.0)) continue;
    const double target = EpisodeRecord::kCoverageLevels[k] * observable_volume_m3_;
    for (const FrameSample& sample : series_) {
      if (sample.mapped_volume_m3 >= target) {
        record.time_to_coverage_s[k] = sample.time_s;
        break;
      }
    }
  }
}

std::string volumeSeriesCsv(const std::vector<FrameSample>& series) {
  std::string out = "time_s,mapped_volume_m3,mapped_volume_unbounded_m3\n";
  for (const FrameSample& sample : series) {
    appendShortest(out, sample.time_s);
    out += ',';
    appendShortest(out, sample.mapped_volume_m3);
    out += ',';
    appendShortest(out, sample.mapped_volume_unbounded_m3);
    out += '\n';
  }
  return out;
}

}  // namespace peacock::metrics
