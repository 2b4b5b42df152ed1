#include "metrics/collectors/mapping_collector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace peacock::metrics {
namespace {

TEST(MappingCollector, DerivesRateEfficiencyCoverageAndTimeAlignedVolume) {
  MappingCollector collector(/*true_free_volume_m3=*/1200.0, /*observable_volume_m3=*/1000.0,
                             /*reference_time_s=*/1.05);
  for (int i = 1; i <= 20; ++i) collector.onFrame({0.1 * i, 25.0 * i, 30.0 * i});
  EpisodeRecord record;
  record.table3.duration_s = 2.0;
  record.table3.flight_length_m = 8.0;
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_EQ(record.table3.mapped_volume_m3, 500.0);
  EXPECT_EQ(record.mapped_volume_unbounded_m3, 600.0);
  EXPECT_EQ(record.table3.average_rate_of_mapping_m3ps, 250.0);
  EXPECT_EQ(record.table3.mapping_efficiency_m3pm, 62.5);
  EXPECT_EQ(record.true_free_volume_m3, 1200.0);
  EXPECT_EQ(record.observable_volume_m3, 1000.0);
  EXPECT_EQ(record.coverage, 0.5);  // of the observable volume
  EXPECT_EQ(record.frames, 20u);
  EXPECT_EQ(record.mapped_volume_at_reference_time_m3, 250.0);  // frame at t = 1.0
  EXPECT_TRUE(record.reference_time_reached);
}

TEST(MappingCollector, AnEpisodeEndingBeforeTheReferenceTimeDidNotReachIt) {
  MappingCollector collector(1200.0, 1000.0, /*reference_time_s=*/140.24);
  for (int i = 1; i <= 32; ++i) collector.onFrame({0.1 * i, 25.0 * i, 30.0 * i});
  EpisodeRecord record;
  record.table3.duration_s = 3.2;  // e.g. a crash
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_FALSE(record.reference_time_reached);
}

TEST(MappingCollector, TimeToCoverageIsTheFirstFrameAtEachLevel) {
  MappingCollector collector(1200.0, /*observable_volume_m3=*/1000.0, 100.0);
  // 25 m^3 per 0.1 s to 950 m^3 (t = 3.8 s), then a dip below 90 % and back: the first
  // crossing counts. 99 % is never reached.
  for (int i = 1; i <= 38; ++i) collector.onFrame({0.1 * i, 25.0 * i, 25.0 * i});
  collector.onFrame({3.9, 880.0, 880.0});
  collector.onFrame({4.0, 960.0, 960.0});
  EpisodeRecord record;
  record.table3.duration_s = 4.0;
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_DOUBLE_EQ(record.time_to_coverage_s[0], 0.1 * 20);  // 500 m^3
  EXPECT_DOUBLE_EQ(record.time_to_coverage_s[1], 0.1 * 36);  // 900 m^3
  EXPECT_TRUE(std::isnan(record.time_to_coverage_s[2]));
  // No observable volume: no level is defined.
  MappingCollector empty(0.0, 0.0, 1.0);
  empty.onFrame({0.1, 5.0, 5.0});
  EpisodeRecord none;
  empty.finish(none, timing);
  for (const double t : none.time_to_coverage_s) EXPECT_TRUE(std::isnan(t));
}

TEST(MappingCollector, SeriesCsvHasHeaderAndOneLinePerFrame) {
  MappingCollector collector(0.0, 0.0, 0.0);
  collector.onFrame({0.1, 1.5, 2.0});
  collector.onFrame({0.2, 3.0, 4.25});
  EXPECT_EQ(volumeSeriesCsv(collector.series()),
            "time_s,mapped_volume_m3,mapped_volume_unbounded_m3\n0.1,1.5,2\n0.2,3,4.25\n");
}

}  // namespace
}  // namespace peacock::metrics
