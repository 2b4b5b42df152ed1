#include "metrics/report/suite_episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "env/core/input_error.hpp"

#include "metrics/collectors/mapping_collector.hpp"
#include "metrics/io/episode_json.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::metrics {
namespace {

class SuiteEpisodeFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = peacock::testing::uniqueTempPath("peacock_suite_episode_test");
    std::filesystem::create_directories(root_ / "wall__A__kinematic__seed3");
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  static void write(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file) << text;
  }
  SuiteEpisodeMeta meta() const {
    return {"s", "0123abcd", "wall", "peacock", "A", "speed=3", "kinematic", 3};
  }
  std::filesystem::path dir() const { return root_ / "wall__A__kinematic__seed3"; }
  std::filesystem::path root_;
};

// A whole episode folder: what `suite episode` writes for a finished episode.
void writeWholeEpisode(const std::filesystem::path& dir, const SuiteEpisodeMeta& meta) {
  EpisodeRecord r;
  r.scenario_name = "wall";
  r.planner = "peacock";
  r.mode = "kinematic";
  r.seed = 3;
  r.status = "goal_reached";
  r.table3.duration_s = 12.5;
  r.planner_counters = {{"rays", 10, 2, 5}};
  std::ofstream(dir / "episode.json") << episodeJson(r, BuildInfo{});
  std::ofstream(dir / "timing.json") << timingJson(EpisodeTiming{{1, 2, 3, 4}, 5, 6});
  std::ofstream(dir / "volume.csv") << volumeSeriesCsv({{0, 1, 2}, {0.1, 3, 4}});
  std::ofstream(dir / "suite_episode.json") << suiteEpisodeMetaJson(meta);
}

TEST_F(SuiteEpisodeFolder, AWholeEpisodeReadsBackEveryFieldTheReportUses) {
  EpisodeRecord r;
  r.scenario_name = "wall";
  r.planner = "peacock";
  r.mode = "kinematic";
  r.seed = 3;
  r.status = "goal_reached";
  r.table3.duration_s = 12.5;
  r.table3.mapped_volume_m3 = 0.1 + 0.2;  // not exactly 0.3: shortest round trip keeps it
  r.coverage = 0.75;
  r.peak_reference_acceleration_mps2 = 10.5;
  r.acceleration_limit_violations = 4;
  r.planner_resolved_params = "speed: 3\n";
  r.planner_counters = {{"rays", 10, 2, 5}};
  r.time_to_coverage_s = {4.5, 9.25, std::numeric_limits<double>::quiet_NaN()};
  write(dir() / "episode.json", episodeJson(r, BuildInfo{}));
  write(dir() / "timing.json", timingJson(EpisodeTiming{{1, 2, 3, 4}, 5, 6}));
  write(dir() / "volume.csv", volumeSeriesCsv({{0, 1, 2}, {0.1, 3, 4}}));
  write(dir() / "suite_episode.json", suiteEpisodeMetaJson(meta()));

  const SuiteEpisode e = readSuiteEpisode(dir(), true);
  EXPECT_EQ(e.id, "wall__A__kinematic__seed3");
  EXPECT_EQ(e.meta.variant, "speed=3");
  EXPECT_EQ(e.meta.seed, 3u);
  EXPECT_TRUE(e.has_metrics);
  EXPECT_EQ(e.record.table3.mapped_volume_m3, 0.1 + 0.2);
  EXPECT_EQ(e.record.coverage, 0.75);
  EXPECT_EQ(e.record.acceleration_limit_violations, 4u);
  EXPECT_EQ(e.record.planner_resolved_params, "speed: 3\n");
  EXPECT_EQ(e.record.time_to_coverage_s[0], 4.5);
  EXPECT_EQ(e.record.time_to_coverage_s[1], 9.25);
  EXPECT_TRUE(std::isnan(e.record.time_to_coverage_s[2]));  // null: not reached
  ASSERT_EQ(e.record.planner_counters.size(), 1u);
  EXPECT_EQ(e.record.planner_counters[0].max, 5.0);
  EXPECT_EQ(e.timing->planning_cpu_ms.p99, 3.0);
  ASSERT_EQ(e.volume.size(), 2u);
  EXPECT_EQ(e.volume[1].mapped_volume_m3, 3.0);
  EXPECT_EQ(completedSpecHash(dir()), "0123abcd");
  EXPECT_EQ(e.group(), "wall | A speed=3 | kinematic");
}

TEST_F(SuiteEpisodeFolder, AnEpisodeWrittenBeforeTimeToCoverageReadsItAsUndefined) {
  writeWholeEpisode(dir(), meta());
  std::ifstream in(dir() / "episode.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  for (const char* key :
       {"time_to_coverage_50_s", "time_to_coverage_90_s", "time_to_coverage_99_s"}) {
    const std::size_t at = json.find(std::string("\"") + key + "\"");
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t end = json.find(',', at);
    json.erase(at, end + 1 - at);  // the key, its null and the comma: as an older episode.json
  }
  write(dir() / "episode.json", json);
  const SuiteEpisode e = readSuiteEpisode(dir(), true);
  EXPECT_TRUE(e.has_metrics);
  for (const double t : e.record.time_to_coverage_s) EXPECT_TRUE(std::isnan(t));
}

TEST_F(SuiteEpisodeFolder, AFailedProcessHasAStatusAndNoMetrics) {
  write(dir() / "episode.json",
        failedEpisodeJson(meta(), toString(EpisodeStatus::process_crashed), "signal 11"));
  write(dir() / "suite_episode.json", suiteEpisodeMetaJson(meta()));
  const SuiteEpisode e = readSuiteEpisode(dir(), true);
  EXPECT_FALSE(e.has_metrics);
  EXPECT_EQ(e.record.status, "process_crashed");
  EXPECT_EQ(e.record.status_detail, "signal 11");
  EXPECT_FALSE(e.timing.has_value());
}

TEST_F(SuiteEpisodeFolder, PartialOrCorruptFoldersAreNotComplete) {
  EXPECT_FALSE(completedSpecHash(dir()).has_value());  // empty
  write(dir() / "suite_episode.json", suiteEpisodeMetaJson(meta()));
  EXPECT_FALSE(completedSpecHash(dir()).has_value());  // no episode.json
  write(dir() / "episode.json", "{\"schema\": \"peacock-bench/episode/1\", \"status\": ");
  EXPECT_FALSE(completedSpecHash(dir()).has_value());  // truncated JSON
  std::vector<std::string> problems;
  std::filesystem::create_directories(root_ / "other.partial.123");
  EXPECT_TRUE(readSuiteEpisodes(root_, false, problems).empty());
  ASSERT_EQ(problems.size(), 1u);  // the partial folder is skipped silently
  EXPECT_NE(problems[0].find("episode.json"), std::string::npos) << problems[0];
}

TEST_F(SuiteEpisodeFolder, EpisodesAreSortedByGroupThenSeed) {
  for (const auto& [id, label, mode, seed] :
       std::vector<std::tuple<std::string, std::string, std::string, int>>{
           {"z1", "B", "kinematic", 0},
           {"z2", "A", "dynamic", 0},
           {"z3", "A", "kinematic", 10},
           {"z4", "A", "kinematic", 2}}) {
    std::filesystem::create_directories(root_ / id);
    SuiteEpisodeMeta m = meta();
    m.label = label;
    m.mode = mode;
    m.seed = static_cast<std::uint64_t>(seed);
    write(root_ / id / "episode.json",
          failedEpisodeJson(m, toString(EpisodeStatus::wall_limit), ""));
    write(root_ / id / "suite_episode.json", suiteEpisodeMetaJson(m));
  }
  std::filesystem::remove_all(dir());
  std::vector<std::string> problems;
  const auto episodes = readSuiteEpisodes(root_, false, problems);
  ASSERT_EQ(episodes.size(), 4u);
  EXPECT_EQ(episodes[0].id, "z4");
  EXPECT_EQ(episodes[1].id, "z3");
  EXPECT_EQ(episodes[2].id, "z2");
  EXPECT_EQ(episodes[3].id, "z1");
}

// One corruption of one result file: how the file is changed, and the field the error must name
// ("" when the file is no longer JSON at all).
struct Corruption {
  std::string name;
  std::string file;
  std::string from;  // replaced by to (first occurrence); empty: truncate to half
  std::string to;
  std::string field;
};

class CorruptResultFile : public ::testing::TestWithParam<Corruption> {};

TEST_P(CorruptResultFile, IsRefusedNamingTheFileAndFieldAndTheEpisodeIsNotComplete) {
  const Corruption& c = GetParam();
  const std::filesystem::path root = peacock::testing::uniqueTempPath("peacock_corrupt_result");
  const std::filesystem::path dir = root / "wall__A__kinematic__seed3";
  std::filesystem::create_directories(dir);
  const SuiteEpisodeMeta meta{"s", "0123abcd", "wall", "peacock", "A", "", "kinematic", 3};
  writeWholeEpisode(dir, meta);
  ASSERT_EQ(completedSpecHash(dir), "0123abcd");  // intact, the folder is complete

  std::stringstream text;
  text << std::ifstream(dir / c.file).rdbuf();
  std::string edited = text.str();
  if (c.from.empty()) {
    edited.resize(edited.size() / 2);
  } else {
    const auto at = edited.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from << " not in " << edited;
    edited.replace(at, c.from.size(), c.to);
  }
  std::ofstream(dir / c.file, std::ios::trunc) << edited;

  try {
    readSuiteEpisode(dir, true);
    ADD_FAILURE() << c.name << ": read without an error";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), (dir / c.file).string()) << e.what();
    EXPECT_EQ(e.field(), c.field) << e.what();
  }
  // suite run reruns a folder that is not complete; report, baseline and compare refuse it.
  EXPECT_FALSE(completedSpecHash(dir).has_value());
  std::vector<std::string> problems;
  EXPECT_TRUE(readSuiteEpisodes(root, true, problems).empty());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find(c.file), std::string::npos) << problems[0];
  std::filesystem::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(
    EveryResultFile, CorruptResultFile,
    ::testing::Values(
        Corruption{"episode_truncated", "episode.json", "", "", ""},
        Corruption{"episode_wrong_type", "episode.json", "\"duration_s\": 12.5",
                   "\"duration_s\": \"12.5\"", "table3.duration_s"},
        Corruption{"episode_deleted", "episode.json", "\"duration_s\": 12.5,", "",
                   "table3.duration_s"},
        Corruption{"episode_nan_literal", "episode.json", "\"duration_s\": 12.5",
                   "\"duration_s\": NaN", ""},
        Corruption{"episode_null", "episode.json", "\"duration_s\": 12.5", "\"duration_s\": null",
                   "table3.duration_s"},
        Corruption{"episode_negative_count", "episode.json", "\"cycles\": 0", "\"cycles\": -1",
                   "extras.cycles"},
        Corruption{"episode_table3_cut", "episode.json", "\"table3\"", "\"table3_\"", "table3"},
        Corruption{"episode_other_seed", "episode.json", "\"seed\": 3", "\"seed\": 4", "seed"},
        // Issue 27: a status no column counts, and a value no episode can measure.
        Corruption{"episode_unknown_status", "episode.json", "\"status\": \"goal_reached\"",
                   "\"status\": \"flying_pigs\"", "status"},
        Corruption{"episode_duration_beyond_physics", "episode.json", "\"duration_s\": 12.5",
                   "\"duration_s\": 1e308", "table3.duration_s"},
        Corruption{"counter_wrong_type", "episode.json", "\"total\": 10", "\"total\": [10]",
                   "extras.planner_counters.rays.total"},
        Corruption{"timing_truncated", "timing.json", "", "", ""},
        Corruption{"timing_wrong_type", "timing.json", "\"wall_time_s\": 5",
                   "\"wall_time_s\": true", "wall_time_s"},
        Corruption{"timing_deleted", "timing.json", "\"p99\": 3,", "", "planning_cpu_ms.p99"},
        Corruption{"timing_nan_literal", "timing.json", "\"wall_time_s\": 5",
                   "\"wall_time_s\": NaN", ""},
        Corruption{"timing_null", "timing.json", "\"wall_time_s\": 5", "\"wall_time_s\": null",
                   "wall_time_s"},
        Corruption{"meta_truncated", "suite_episode.json", "", "", ""},
        Corruption{"meta_wrong_type", "suite_episode.json", "\"seed\": 3", "\"seed\": \"3\"",
                   "seed"},
        Corruption{"meta_deleted", "suite_episode.json", "\"label\": \"A\",", "", "label"},
        Corruption{"volume_truncated_line", "volume.csv", "0.1,3,4", "0.1,3", ""},
        Corruption{"volume_nan", "volume.csv", "0.1,3,4", "0.1,nan,4", ""},
        Corruption{"volume_trailing", "volume.csv", "0.1,3,4", "0.1,3,4,5", ""}),
    [](const ::testing::TestParamInfo<Corruption>& param) { return param.param.name; });

}  // namespace
}  // namespace peacock::metrics
