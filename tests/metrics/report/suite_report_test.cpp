#include "metrics/report/suite_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace peacock::metrics {
namespace {

EpisodeRecord record(const std::string& mode, std::uint64_t seed, const std::string& status,
                     double duration, double volume) {
  EpisodeRecord r;
  r.planner = "peacock";
  r.mode = mode;
  r.seed = seed;
  r.status = status;
  r.end_time_s = duration;
  r.table3.duration_s = duration;
  r.table3.mapped_volume_m3 = volume;
  r.coverage = volume / 1000.0;
  return r;
}

TEST(SuiteReport, SpreadIsMedianMinMax) {
  const Spread odd = spreadOf({3.0, 1.0, 2.0});
  EXPECT_EQ(odd.median, 2.0);
  EXPECT_EQ(odd.min, 1.0);
  EXPECT_EQ(odd.max, 3.0);
  EXPECT_EQ(spreadOf({4.0, 1.0, 2.0, 3.0}).median, 2.5);
  const Spread none = spreadOf({});
  EXPECT_EQ(none.median, 0.0);
  EXPECT_EQ(none.max, 0.0);
}

TEST(SuiteReport, MarkdownGroupsByPlannerAndModeAndCountsOutcomes) {
  const std::vector<EpisodeRecord> records = {
      record("kinematic", 0, "goal_reached", 100.0, 500.0),
      record("kinematic", 1, "crashed", 20.0, 100.0),
      record("kinematic", 2, "time_limit", 400.0, 700.0),
      record("dynamic", 0, "goal_reached", 150.0, 600.0),
  };
  const std::string md = suiteMarkdown(records);
  EXPECT_NE(md.find("| Goal reached | Crashed | No feasible move | Other |"), std::string::npos);
  EXPECT_NE(md.find("| peacock, kinematic | 3 | 1 | 1 | 0 | 1 | 100.00 [20.00, 400.00] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| peacock, dynamic | 1 | 1 | 0 | 0 | 0 | 150.00 [150.00, 150.00] |"),
            std::string::npos)
      << md;
  EXPECT_LT(md.find("peacock, kinematic"), md.find("peacock, dynamic"));  // first appearance
  EXPECT_NE(md.find("| peacock, kinematic | 1 | crashed | 20.00 | 100 | 0.100 |"),
            std::string::npos)
      << md;
}

TEST(SuiteReport, NoFeasibleMoveIsCountedApartFromOtherEndings) {
  const std::string md = suiteMarkdown({record("kinematic", 0, "no_feasible_move", 8.0, 50.0),
                                        record("kinematic", 1, "exploration_complete", 9.0, 60.0),
                                        record("kinematic", 2, "no_feasible_move", 8.0, 50.0)});
  EXPECT_NE(md.find("| peacock, kinematic | 3 | 0 | 0 | 2 | 1 |"), std::string::npos) << md;
}

TEST(SuiteReport, CsvHasAHeaderAndOneLinePerEpisode) {
  const std::string csv = suiteCsv({record("dynamic", 7, "goal_reached", 12.5, 250.0)});
  EXPECT_EQ(csv.rfind("planner,mode,seed,status,end_time_s,", 0), 0u);
  EXPECT_NE(csv.find("\npeacock,dynamic,7,goal_reached,12.5,12.5,0,0,250,"), std::string::npos)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
}

}  // namespace
}  // namespace peacock::metrics
