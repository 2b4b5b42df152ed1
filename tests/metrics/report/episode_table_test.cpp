#include "metrics/report/episode_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "env/core/input_error.hpp"
#include "tests/metrics/suite_test_episodes.hpp"

namespace peacock::metrics {
namespace {

using testing::crashedProcess;
using testing::episode;

std::string lineOf(const std::string& text, std::size_t k) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < k; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

TEST(EpisodeTable, EveryValueReadsBackBitForBitAndUndefinedStaysUndefined) {
  SuiteEpisode a = episode("peacock", 3, "goal_reached", 0.1 + 0.2, 12345.678901234567);
  a.record.end_time_s = 140.23999999999998;
  a.record.time_to_coverage_s = {20.5, std::nan(""), std::nan("")};
  a.record.collisions = 0;
  SuiteEpisode b = episode("mbp", 3, "crashed", 9.0, 100.0, "dynamic");
  b.record.collisions = 2;
  const std::vector<SuiteEpisode> episodes = {a, b, crashedProcess("rrt", 4)};
  const std::string csv = episodeTableCsv(episodes);
  const std::vector<EpisodeRow> rows = parseEpisodeTableCsv(csv, "episodes.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].label, "peacock");
  EXPECT_EQ(rows[0].seed, 3u);
  EXPECT_TRUE(rows[0].succeeded());
  EXPECT_EQ(rows[0].value("duration_s"), 0.1 + 0.2);  // exact, not to some digits
  EXPECT_EQ(rows[0].value("mapped_volume_m3"), 12345.678901234567);
  EXPECT_EQ(rows[0].value("end_time_s"), 140.23999999999998);
  EXPECT_EQ(rows[0].value("time_to_coverage_50_s"), 20.5);
  EXPECT_TRUE(std::isnan(rows[0].value("time_to_coverage_90_s")));
  EXPECT_EQ(rows[0].value("planning_cpu_median_ms"), 0.9);  // timing.json's p50
  EXPECT_EQ(rows[0].value("planning_cpu_p99_ms"), 2.5);
  EXPECT_EQ(rows[1].mode, "dynamic");
  EXPECT_EQ(rows[1].collisions, 2u);
  EXPECT_FALSE(rows[1].succeeded());
  // A process that crashed has a status and no numbers.
  EXPECT_EQ(rows[2].status, toString(EpisodeStatus::process_crashed));
  for (const std::string& column : episodeTableValueColumns())
    EXPECT_TRUE(std::isnan(rows[2].value(column))) << column;
  EXPECT_TRUE(std::isnan(rows[0].value("no_such_column")));
  EXPECT_EQ(lineOf(csv, 0).substr(0, 36), "scenario,planner,label,variant,mode,");
}

TEST(EpisodeTable, MalformedFilesAreRefusedNamingLineAndColumn) {
  const std::string csv = episodeTableCsv({episode("peacock", 0, "goal_reached", 10.0, 50.0)});
  const std::string header = lineOf(csv, 0), line = lineOf(csv, 1);
  const auto errorOf = [](const std::string& text) {
    try {
      parseEpisodeTableCsv(text, "r/episodes.csv");
    } catch (const env::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
  EXPECT_NE(errorOf("scenario,planner\n").find("header"), std::string::npos);
  EXPECT_NE(errorOf(header + "\n" + line + ",1\n").find("r/episodes.csv:2"), std::string::npos);
  std::string bad_seed = line;
  bad_seed.replace(bad_seed.find(",0,"), 3, ",x,");
  EXPECT_NE(errorOf(header + "\n" + bad_seed + "\n").find("seed"), std::string::npos);
  std::string bad_number = line;
  bad_number.replace(bad_number.find(",10,"), 4, ",1O,");
  const std::string message = errorOf(header + "\n" + bad_number + "\n");
  EXPECT_NE(message.find("duration_s"), std::string::npos) << message;
  EXPECT_NE(message.find("'1O'"), std::string::npos) << message;
  std::string infinite = line;
  infinite.replace(infinite.find(",10,"), 4, ",inf,");
  EXPECT_NE(errorOf(header + "\n" + infinite + "\n").find("finite"), std::string::npos);
  EXPECT_THROW(readEpisodeTableCsv("/no/such/episodes.csv"), env::InputError);
}

}  // namespace
}  // namespace peacock::metrics
