#pragma once

#include <string>
#include <vector>

#include "metrics/report/episode_table.hpp"

namespace peacock::metrics {

/// The across-worlds table (issue 24 item 4): which planner is good where. For each world x
/// mode, every planner label is measured three ways over its episodes:
///  - success rate (goal reached with no crash),
///  - median mapped volume at the world's reference time (an episode that ended earlier keeps
///    the volume it ended with: its map stopped growing there, as the tuning protocol counts it),
///  - median time to 90 % coverage of the observable volume (not reached counts as never, so a
///    median of "never" is possible);
/// ranked on each (1 best, ties share the mean rank); the world rank is the rank of the mean
/// of the three. The aggregate is the mean world rank over every world x mode with its range.

struct WorldPlannerCell {
  std::string world;
  std::string mode;
  std::string label;
  std::size_t episodes = 0;
  double success_rate = 0.0;
  double volume_median = 0.0;      // m^3
  double time_to_90_median = 0.0;  // s; +inf when the median episode never reached 90 %
  double measure_rank_mean = 0.0;  // mean of the three ranks
  double world_rank = 0.0;         // rank of measure_rank_mean among the world x mode's labels
};

struct PlannerAggregate {
  std::string label;
  std::size_t cells = 0;  // world x mode cells it flew
  double mean_rank = 0.0;
  double best_rank = 0.0;
  double worst_rank = 0.0;
  std::size_t episodes = 0;
  double success_rate = 0.0;  // the mean of its cells' success rates (each cell weighs alike)
};

struct WorldRanking {
  std::vector<WorldPlannerCell> cells;     // by world (first appearance), mode, world rank
  std::vector<PlannerAggregate> planners;  // by mean rank
};

/// Ranks the rows of the given labels (every label present when labels is empty). A world x
/// mode where fewer than two of the labels flew is left out (nothing to rank).
WorldRanking rankWorlds(const std::vector<EpisodeRow>& rows,
                        const std::vector<std::string>& labels);

/// ranking.md body: the aggregate table, then one table per world x mode. sources names the
/// results folders the rows came from (one line each, for the header).
std::string worldRankingMarkdown(const WorldRanking& ranking,
                                 const std::vector<std::string>& sources);

}  // namespace peacock::metrics
