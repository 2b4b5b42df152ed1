#include "metrics/report/world_ranking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace peacock::metrics {
namespace {

EpisodeRow row(const std::string& world, const std::string& mode, const std::string& label,
               bool goal, double volume_at_reference, double time_to_90) {
  EpisodeRow r;
  r.scenario = world;
  r.mode = mode;
  r.label = label;
  r.planner = label;
  r.status = goal ? "goal_reached" : "time_limit";
  r.values["mapped_volume_at_reference_time_m3"] = volume_at_reference;
  r.values["mapped_volume_m3"] = 999999.0;  // only used when the reference volume is undefined
  r.values["time_to_coverage_90_s"] = time_to_90;
  return r;
}

const double kNever = std::numeric_limits<double>::quiet_NaN();

TEST(WorldRanking, EachWorldRanksOnThreeMeasuresAndTheAggregateAveragesWorldRanks) {
  std::vector<EpisodeRow> rows;
  // World "corridor": a best on every measure, b second, c never reaches 90 %.
  for (int s = 0; s < 3; ++s) {
    rows.push_back(row("corridor", "kinematic", "a", true, 100.0, 10.0));
    rows.push_back(row("corridor", "kinematic", "b", s < 2, 80.0, 20.0));
    rows.push_back(row("corridor", "kinematic", "c", false, 50.0, kNever));
  }
  // World "field": c best, a and b tie on everything.
  for (int s = 0; s < 2; ++s) {
    rows.push_back(row("field", "kinematic", "a", false, 10.0, 50.0));
    rows.push_back(row("field", "kinematic", "b", false, 10.0, 50.0));
    rows.push_back(row("field", "kinematic", "c", true, 30.0, 5.0));
  }
  // Only one label flew dynamic on field: nothing to rank there.
  rows.push_back(row("field", "dynamic", "a", true, 10.0, 5.0));
  const WorldRanking ranking = rankWorlds(rows, {});
  ASSERT_EQ(ranking.cells.size(), 6u);
  EXPECT_EQ(ranking.cells[0].label, "a");
  EXPECT_EQ(ranking.cells[0].world_rank, 1.0);
  EXPECT_EQ(ranking.cells[1].label, "b");
  EXPECT_NEAR(ranking.cells[1].success_rate, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(ranking.cells[2].label, "c");
  EXPECT_TRUE(std::isinf(ranking.cells[2].time_to_90_median));
  EXPECT_EQ(ranking.cells[3].label, "c");       // field
  EXPECT_EQ(ranking.cells[4].world_rank, 2.5);  // a and b tie
  EXPECT_EQ(ranking.cells[5].world_rank, 2.5);
  ASSERT_EQ(ranking.planners.size(), 3u);
  // a: (1 + 2.5) / 2 = 1.75; c: (3 + 1) / 2 = 2; b: (2 + 2.5) / 2 = 2.25.
  EXPECT_EQ(ranking.planners[0].label, "a");
  EXPECT_EQ(ranking.planners[0].mean_rank, 1.75);
  EXPECT_EQ(ranking.planners[0].best_rank, 1.0);
  EXPECT_EQ(ranking.planners[0].worst_rank, 2.5);
  EXPECT_EQ(ranking.planners[1].label, "c");
  EXPECT_EQ(ranking.planners[2].label, "b");
  EXPECT_EQ(ranking.planners[0].episodes, 5u);  // the unranked dynamic episode is not counted
  const std::string md = worldRankingMarkdown(ranking, {"results/x"});
  // a: 3 of 3 on the corridor, 0 of 2 on the field: the mean of 100 % and 0 %, not 3 of 5.
  EXPECT_NE(md.find("| 1 | a | 1.75 | 1 – 2.5 | 2 | 5 | 50% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| corridor | kinematic | 3 | c | 3 | 0% | 50 | not reached |"),
            std::string::npos)
      << md;
}

TEST(WorldRanking, LabelsFilterTheRowsAndAnEarlyEndKeepsItsFinalVolume) {
  std::vector<EpisodeRow> rows = {row("w", "kinematic", "a", true, kNever, 3.0),
                                  row("w", "kinematic", "b", false, 500.0, kNever),
                                  row("w", "kinematic", "z", true, 1e9, 1.0)};
  const WorldRanking ranking = rankWorlds(rows, {"a", "b"});
  ASSERT_EQ(ranking.cells.size(), 2u);
  EXPECT_EQ(ranking.cells[0].label, "a");
  EXPECT_EQ(ranking.cells[0].volume_median, 999999.0);  // ended at the goal before the reference
  EXPECT_TRUE(rankWorlds(rows, {"a"}).cells.empty());
}

// The README shows the across-worlds ranking; it must be the committed ranking's table, not a
// hand copy that went stale (rerun `peacock-bench rank` and paste its "Across worlds" table).
TEST(WorldRanking, TheReadmeShowsTheCommittedAcrossWorldsTable) {
  const auto tableLines = [](const std::string& file, const std::string& from,
                             const std::string& to) {
    std::ifstream in(std::string(PEACOCK_SOURCE_DIR) + "/" + file);
    EXPECT_TRUE(in) << file;
    std::string line, out;
    bool inside = false;
    while (std::getline(in, line)) {
      if (line.rfind(from, 0) == 0)
        inside = true;
      else if (inside && line.rfind(to, 0) == 0)
        break;
      else if (inside && line.rfind("|", 0) == 0)
        out += line + "\n";
    }
    return out;
  };
  const std::string readme = tableLines("README.md", "<!-- across-worlds ranking: begin",
                                        "<!-- across-worlds ranking: end");
  const std::string ranking =
      tableLines("results/across_worlds/ranking.md", "## Across worlds", "## Per world");
  EXPECT_FALSE(ranking.empty());
  EXPECT_EQ(readme, ranking);
}

}  // namespace
}  // namespace peacock::metrics
