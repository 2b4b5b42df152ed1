#include "metrics/io/episode_json.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

EpisodeRecord sampleRecord() {
  EpisodeRecord r;
  r.scenario_name = "paper_maze";
  r.planner = "peacock";
  r.mode = "kinematic";
  r.seed = 42;
  r.status = "goal_reached";
  r.table3.duration_s = 140.24;
  r.table3.mapped_volume_m3 = 27712.125;
  r.tracking_error_rms_m = 0.01;
  return r;
}

TEST(EpisodeJson, CarriesSeedStatusTable3AndTrackingError) {
  const std::string json = episodeJson(sampleRecord(), currentBuildInfo());
  EXPECT_NE(json.find("\"seed\": 42"), std::string::npos);
  EXPECT_NE(json.find("\"status\": \"goal_reached\""), std::string::npos);
  EXPECT_NE(json.find("\"duration_s\": 140.24"), std::string::npos);
  EXPECT_NE(json.find("\"mapped_volume_m3\": 27712.125"), std::string::npos);
  EXPECT_NE(json.find("\"tracking_error_rms_m\": 0.01"), std::string::npos);
  EXPECT_NE(json.find("\"git_commit\""), std::string::npos);
}

TEST(EpisodeJson, EqualRecordsGiveIdenticalText) {
  EXPECT_EQ(episodeJson(sampleRecord(), currentBuildInfo()),
            episodeJson(sampleRecord(), currentBuildInfo()));
  EpisodeRecord other = sampleRecord();
  other.table3.duration_s = std::nextafter(140.24, 200.0);
  EXPECT_NE(episodeJson(sampleRecord(), currentBuildInfo()),
            episodeJson(other, currentBuildInfo()));
}

TEST(EpisodeJson, ListsPlannerCountersByName) {
  EpisodeRecord r = sampleRecord();
  r.planner_counters = {{"tree_nodes", 40.0, 20.0, 30.0}};
  const std::string json = episodeJson(r, currentBuildInfo());
  EXPECT_NE(json.find("\"tree_nodes\": {"), std::string::npos);
  EXPECT_NE(json.find("\"max\": 30"), std::string::npos);
}

TEST(TimingJson, HasCpuSummaryAndRealTimeFactor) {
  EpisodeTiming timing;
  timing.planning_cpu_ms = {1.0, 0.5, 3.0, 4.0};
  timing.real_time_factor = 25.0;
  const std::string json = timingJson(timing);
  EXPECT_NE(json.find("\"p99\": 3"), std::string::npos);
  EXPECT_NE(json.find("\"real_time_factor\": 25"), std::string::npos);
}

}  // namespace
}  // namespace peacock::metrics
