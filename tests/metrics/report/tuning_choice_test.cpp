#include "metrics/report/tuning_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/metrics/suite_test_episodes.hpp"

namespace peacock::metrics {
namespace {

SuiteEpisode point(const std::string& label, const std::string& variant,
                   const std::string& scenario, std::uint64_t seed, const std::string& status,
                   double volume, double coverage) {
  SuiteEpisode e = testing::episode(label, seed, status, 60.0, volume);
  e.meta.variant = variant;
  e.meta.scenario = scenario;
  e.record.coverage = coverage;
  e.record.mapped_volume_at_reference_time_m3 = volume;
  return e;
}

TEST(TuningChoice, RanksEveryGridPointOnEachScenarioAndMeasureAndPicksTheLowestSum) {
  const std::vector<SuiteEpisode> episodes{
      // a: best on the corridor, worst in the field; b: second on both; c: goal-less.
      point("rrt", "a=1", "corridor", 0, "goal_reached", 900, 0.9),
      point("rrt", "a=1", "corridor", 1, "goal_reached", 800, 0.8),
      point("rrt", "a=1", "field", 0, "time_limit", 100, 0.1),
      point("rrt", "a=1", "field", 1, "time_limit", 100, 0.1),
      point("rrt", "a=2", "corridor", 0, "goal_reached", 700, 0.7),
      point("rrt", "a=2", "corridor", 1, "time_limit", 700, 0.7),
      point("rrt", "a=2", "field", 0, "goal_reached", 600, 0.6),
      point("rrt", "a=2", "field", 1, "goal_reached", 600, 0.6),
      point("rrt", "a=3", "corridor", 0, "time_limit", 100, 0.1),
      point("rrt", "a=3", "corridor", 1, "time_limit", 100, 0.1),
      point("rrt", "a=3", "field", 0, "time_limit", 500, 0.5),
      point("rrt", "a=3", "field", 1, "time_limit", 500, 0.5),
      // One grid point only: nothing to tune, not listed.
      point("frontier", "", "corridor", 0, "goal_reached", 900, 0.9),
  };
  const std::vector<TuningPoint> points = tuningPoints(episodes);
  ASSERT_EQ(points.size(), 3u);
  // corridor: success 1, 0.5, 0 -> ranks 1, 2, 3; coverage and volume the same.
  // field: success 0, 1, 0 -> 2.5, 1, 2.5; coverage 0.1, 0.6, 0.5 -> 3, 1, 2; volume alike.
  EXPECT_DOUBLE_EQ(points[0].rank_sum, 3 * 1 + 2.5 + 3 + 3);
  EXPECT_DOUBLE_EQ(points[1].rank_sum, 3 * 2 + 1 + 1 + 1);
  EXPECT_DOUBLE_EQ(points[2].rank_sum, 3 * 3 + 2.5 + 2 + 2);
  EXPECT_FALSE(points[0].chosen);
  EXPECT_TRUE(points[1].chosen);
  EXPECT_FALSE(points[2].chosen);
  ASSERT_EQ(points[1].scenarios.size(), 2u);
  EXPECT_EQ(points[1].scenarios[0].scenario, "corridor");
  EXPECT_DOUBLE_EQ(points[1].scenarios[0].success_rate, 0.5);
  EXPECT_DOUBLE_EQ(points[1].scenarios[1].volume_median, 600.0);
  const std::string md = tuningMarkdown(episodes);
  EXPECT_NE(md.find("## rrt"), std::string::npos) << md;
  EXPECT_NE(md.find("Budget: 3 grid points x 2 scenarios x 1 mode(s) (kinematic) x 2 seeds."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a=2 | 0.50 / 0.700 / 700 | 1.00 / 0.600 / 600 | 9.0 | **chosen** |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("## frontier"), std::string::npos) << md;
}

TEST(TuningChoice, TiesGoToTheFirstPointAndACrashedProcessCountsAsNothingMapped) {
  const std::vector<SuiteEpisode> tied{
      point("mbp", "x=1", "hall", 0, "time_limit", 100, 0.1),
      point("mbp", "x=2", "hall", 0, "time_limit", 100, 0.1),
  };
  const std::vector<TuningPoint> points = tuningPoints(tied);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].chosen);
  EXPECT_FALSE(points[1].chosen);

  SuiteEpisode crashed = testing::crashedProcess("mbp", 0);
  crashed.meta.variant = "x=2";
  crashed.meta.scenario = "hall";
  const std::vector<TuningPoint> with_crash =
      tuningPoints({point("mbp", "x=1", "hall", 0, "time_limit", 10, 0.01), crashed});
  EXPECT_TRUE(with_crash[0].chosen);
  EXPECT_DOUBLE_EQ(with_crash[1].scenarios[0].volume_median, 0.0);
  EXPECT_EQ(tuningMarkdown({point("mbp", "", "hall", 0, "time_limit", 1, 0.1)}), "");

  // An episode that ended before the reference time (its volume there NaN, as read back)
  // counts with its volume at the end.
  SuiteEpisode early = point("mbp", "x=2", "hall", 0, "goal_reached", 0, 0.5);
  early.record.mapped_volume_at_reference_time_m3 = std::nan("");
  early.record.table3.mapped_volume_m3 = 321.0;
  const std::vector<TuningPoint> ended =
      tuningPoints({point("mbp", "x=1", "hall", 0, "time_limit", 10, 0.01), early});
  EXPECT_DOUBLE_EQ(ended[1].scenarios[0].volume_median, 321.0);
  EXPECT_TRUE(ended[1].chosen);
}

}  // namespace
}  // namespace peacock::metrics
