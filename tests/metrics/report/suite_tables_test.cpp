#include "metrics/report/suite_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "tests/metrics/suite_test_episodes.hpp"

namespace peacock::metrics {
namespace {

using testing::crashedProcess;
using testing::episode;

std::vector<SuiteEpisode> twoPlanners() {
  return {episode("A", 0, "goal_reached", 10, 100), episode("A", 1, "goal_reached", 20, 300),
          episode("A", 2, "crashed", 30, 200),      episode("B", 0, "goal_reached", 12, 50),
          episode("B", 1, "time_limit", 18, 350),   episode("B", 2, "goal_reached", 40, 100)};
}

// The table.csv line of a planner as fields (labels here need no quoting).
std::vector<std::string> csvFields(const std::string& csv, const std::string& prefix,
                                   std::vector<std::string>& header) {
  std::istringstream lines(csv);
  std::string line;
  std::vector<std::string> found;
  const auto split = [](const std::string& text) {
    std::vector<std::string> out;
    std::stringstream fields(text);
    std::string field;
    while (std::getline(fields, field, ',')) out.push_back(field);
    return out;
  };
  std::getline(lines, line);
  header = split(line);
  while (std::getline(lines, line))
    if (line.rfind(prefix, 0) == 0) found = split(line);
  return found;
}

double field(const std::vector<std::string>& header, const std::vector<std::string>& row,
             const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return std::stod(row.at(i));
  ADD_FAILURE() << "no column " << name;
  return 0.0;
}

TEST(SuiteTables, CsvAggregatesMatchHandComputedValues) {
  std::vector<std::string> header;
  const auto a = csvFields(suiteTableCsv(twoPlanners()), "wall_test,A,", header);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(field(header, a, "episodes"), 3);
  EXPECT_EQ(field(header, a, "successes"), 2);
  EXPECT_EQ(field(header, a, "crashed"), 1);
  // durations 10, 20, 30: mean 20, std 10, median 20, quartiles 15 and 25
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_mean"), 20.0);
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_std"), 10.0);
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_median"), 20.0);
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_q1"), 15.0);
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_q3"), 25.0);
  // volumes 100, 300, 200
  EXPECT_DOUBLE_EQ(field(header, a, "mapped_volume_m3_mean"), 200.0);
  // Wilson 2 of 3: (0.2077, 0.9385)
  EXPECT_NEAR(field(header, a, "success_ci_low"), 0.2077, 5e-5);
  EXPECT_NEAR(field(header, a, "success_ci_high"), 0.9385, 5e-5);
}

TEST(SuiteTables, MarkdownShowsSpreadOutcomesAndPublishedRows) {
  const std::string md = suiteTableMarkdown(twoPlanners());
  EXPECT_NE(md.find("| wall_test | A | - | kinematic | 3 | 67% [21, 94] | 2 | 1 | 0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 20.00 ± 10.00 |"), std::string::npos);
  EXPECT_NE(md.find("| 20.00 [15.00, 25.00] |"), std::string::npos);
  // The paper's figures sit beside the paper's maze only (issue 27: they were in every table).
  EXPECT_EQ(md.find("published figure"), std::string::npos) << md;
  std::vector<SuiteEpisode> maze = twoPlanners();
  for (SuiteEpisode& e : maze) e.meta.scenario = "paper_maze";
  const std::string maze_md = suiteTableMarkdown(maze);
  EXPECT_NE(maze_md.find("| Ours (paper) | published figure |"), std::string::npos);
  EXPECT_NE(maze_md.find("| MBP (paper) | published figure |"), std::string::npos);
}

TEST(SuiteTables, PairwiseComparesTheSameSeeds) {
  // Durations A - B: -2, 2, -10 (median -2); lower is better: A wins seeds 0 and 2.
  // Volumes A - B: 50, -50, 100 (median 50); higher is better: A wins seeds 0 and 2.
  // Wilcoxon on the durations: |d| ranks 1.5, 1.5, 3, W+ = 1.5 of 6: 3 of the 8 sign
  // assignments are as extreme on one side, p = 0.75; one pair of groups, so Holm's is the same.
  const std::string md = suiteTableMarkdown(twoPlanners());
  EXPECT_NE(md.find("| wall_test | kinematic | A | B | Duration (s) | 3 | -2.00 ["),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("] | 2 | 1 | 0 | 0.75 | 0.75 | no significant difference |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| wall_test | kinematic | A | B | Mapped volume (m^3) | 3 | 50 ["),
            std::string::npos);
  EXPECT_NE(md.find("| wall_test | kinematic | A | B | Goal reached | 3 |"), std::string::npos)
      << md;
}

TEST(SuiteTables, ASignificantPairedDifferenceGetsAVerdict) {
  // Ten seeds where A is faster by 1-10 s every time: Wilcoxon p = 2/1024; A better.
  std::vector<SuiteEpisode> episodes;
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    episodes.push_back(episode("A", seed, "goal_reached", 50.0, 100.0));
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    episodes.push_back(episode("B", seed, "goal_reached", 51.0 + static_cast<double>(seed), 100.0));
  const std::string md = suiteTableMarkdown(episodes);
  EXPECT_NE(md.find("| A | B | Duration (s) | 10 | -5.50 ["), std::string::npos) << md;
  EXPECT_NE(md.find("| 10 | 0 | 0 | 0.00195 | 0.00195 | **A better** |"), std::string::npos) << md;
  // The same data reversed in time: B better, never both.
  for (std::size_t i = 10; i < 20; ++i) episodes[i].record.table3.duration_s = 40.0;
  const std::string reversed = suiteTableMarkdown(episodes);
  EXPECT_NE(reversed.find("| 0 | 10 | 0 | 0.00195 | 0.00195 | **B better** |"), std::string::npos)
      << reversed;
}

TEST(SuiteTables, AProcessFailureCountsAsAnOutcomeWithoutMetrics) {
  std::vector<SuiteEpisode> episodes = twoPlanners();
  episodes.insert(episodes.begin() + 3, crashedProcess("A", 3));
  std::vector<std::string> header;
  const auto a = csvFields(suiteTableCsv(episodes), "wall_test,A,", header);
  EXPECT_EQ(field(header, a, "episodes"), 4);
  EXPECT_EQ(field(header, a, "process_crashed"), 1);
  EXPECT_EQ(field(header, a, "duration_s_n"), 3);
  EXPECT_DOUBLE_EQ(field(header, a, "duration_s_mean"), 20.0);
  // seed 3 has no B partner and no metrics: the pairs stay 3
  EXPECT_NE(suiteTableMarkdown(episodes).find("| A | B | Duration (s) | 3 |"), std::string::npos);
}

TEST(SuiteTables, AnUndefinedValueIsLeftOutAndTheCellSaysOverHowMany) {
  // Seed 2 of A ended before the reference time: its volume there is undefined (NaN), so A's
  // mean is over seeds 0 and 1 only, the cell says n=2, and no pair with seed 2 is compared.
  std::vector<SuiteEpisode> episodes = twoPlanners();
  for (SuiteEpisode& e : episodes) e.record.mapped_volume_at_reference_time_m3 = 100.0;
  episodes[0].record.mapped_volume_at_reference_time_m3 = 80.0;
  episodes[2].record.mapped_volume_at_reference_time_m3 = std::nan("");
  std::vector<std::string> header;
  const auto a = csvFields(suiteTableCsv(episodes), "wall_test,A,", header);
  EXPECT_EQ(field(header, a, "mapped_volume_at_reference_time_m3_n"), 2);
  EXPECT_DOUBLE_EQ(field(header, a, "mapped_volume_at_reference_time_m3_mean"), 90.0);
  const std::string md = suiteTableMarkdown(episodes);
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
  EXPECT_NE(md.find("| 90 ± 14 (n=2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| A | B | Volume at reference time (m^3) | 2 | -10 ["), std::string::npos)
      << md;
  // Every value undefined: a dash, not nan.
  for (SuiteEpisode& e : episodes) e.record.mapped_volume_at_reference_time_m3 = std::nan("");
  EXPECT_EQ(suiteTableMarkdown(episodes).find("nan"), std::string::npos);
}

TEST(SuiteTables, TimingIsKeptOutOfTheDeterministicTables) {
  std::vector<SuiteEpisode> episodes = twoPlanners();
  const std::string md = suiteTableMarkdown(episodes);
  const std::string csv = suiteTableCsv(episodes);
  for (SuiteEpisode& e : episodes) e.timing->planning_cpu_ms.p50 *= 3.0;
  EXPECT_EQ(suiteTableMarkdown(episodes), md);
  EXPECT_EQ(suiteTableCsv(episodes), csv);
  EXPECT_NE(suiteTimingMarkdown(episodes).find("| 2.700 [2.700, 2.700] |"), std::string::npos)
      << suiteTimingMarkdown(episodes);
}

}  // namespace
}  // namespace peacock::metrics
