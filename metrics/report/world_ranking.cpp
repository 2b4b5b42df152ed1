#include "metrics/report/world_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "metrics/io/number_format.hpp"
#include "metrics/stats/statistics.hpp"

namespace peacock::metrics {
namespace {

double medianOf(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  // The middle value, or the mean of the two middle ones; "never" stays never.
  if (n % 2 == 1) return values[n / 2];
  const double low = values[n / 2 - 1], high = values[n / 2];
  return std::isinf(high) ? high : 0.5 * (low + high);
}

std::string rankText(double rank) { return fixedDigits(rank, rank == std::floor(rank) ? 0 : 1); }

std::string secondsText(double s) {
  if (std::isnan(s)) return "–";
  return std::isinf(s) ? "not reached" : fixedDigits(s, 1);
}

}  // namespace

WorldRanking rankWorlds(const std::vector<EpisodeRow>& rows,
                        const std::vector<std::string>& labels) {
  const auto wanted = [&](const std::string& label) {
    return labels.empty() || std::find(labels.begin(), labels.end(), label) != labels.end();
  };
  // Worlds in order of first appearance; modes kinematic before dynamic.
  std::vector<std::string> worlds;
  for (const EpisodeRow& r : rows)
    if (wanted(r.label) && std::find(worlds.begin(), worlds.end(), r.scenario) == worlds.end())
      worlds.push_back(r.scenario);
  WorldRanking ranking;
  std::map<std::string, PlannerAggregate> aggregates;
  for (const std::string& world : worlds) {
    for (const std::string mode : {"kinematic", "dynamic"}) {
      std::vector<WorldPlannerCell> cells;
      std::map<std::string, std::vector<const EpisodeRow*>> by_label;
      std::vector<std::string> order;
      for (const EpisodeRow& r : rows) {
        if (r.scenario != world || r.mode != mode || !wanted(r.label)) continue;
        if (!by_label.count(r.label)) order.push_back(r.label);
        by_label[r.label].push_back(&r);
      }
      if (order.size() < 2) continue;
      for (const std::string& label : order) {
        WorldPlannerCell c;
        c.world = world;
        c.mode = mode;
        c.label = label;
        std::size_t successes = 0;
        std::vector<double> volumes, times;
        for (const EpisodeRow* r : by_label[label]) {
          ++c.episodes;
          successes += r->succeeded() ? 1 : 0;
          double v = r->value("mapped_volume_at_reference_time_m3");
          if (std::isnan(v)) v = r->value("mapped_volume_m3");
          if (std::isnan(v)) v = 0.0;  // a process that crashed mapped nothing we can read
          volumes.push_back(v);
          const double t = r->value("time_to_coverage_90_s");
          times.push_back(std::isnan(t) ? std::numeric_limits<double>::infinity() : t);
        }
        c.success_rate = static_cast<double>(successes) / static_cast<double>(c.episodes);
        c.volume_median = medianOf(volumes);
        c.time_to_90_median = medianOf(times);
        aggregates[label].episodes += c.episodes;
        cells.push_back(c);
      }
      std::vector<double> success, volume, time;
      for (const WorldPlannerCell& c : cells) {
        success.push_back(c.success_rate);
        volume.push_back(c.volume_median);
        time.push_back(-c.time_to_90_median);  // lower is better
      }
      const std::vector<double> r1 = ranksHigherBetter(success), r2 = ranksHigherBetter(volume),
                                r3 = ranksHigherBetter(time);
      std::vector<double> negated_means;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        cells[i].measure_rank_mean = (r1[i] + r2[i] + r3[i]) / 3.0;
        negated_means.push_back(-cells[i].measure_rank_mean);
      }
      const std::vector<double> world_ranks = ranksHigherBetter(negated_means);
      for (std::size_t i = 0; i < cells.size(); ++i) cells[i].world_rank = world_ranks[i];
      std::stable_sort(cells.begin(), cells.end(),
                       [](const WorldPlannerCell& a, const WorldPlannerCell& b) {
                         return a.world_rank < b.world_rank;
                       });
      for (const WorldPlannerCell& c : cells) {
        PlannerAggregate& a = aggregates[c.label];
        a.label = c.label;
        a.best_rank = a.cells == 0 ? c.world_rank : std::min(a.best_rank, c.world_rank);
        a.worst_rank = a.cells == 0 ? c.world_rank : std::max(a.worst_rank, c.world_rank);
        a.mean_rank += c.world_rank;
        a.success_rate += c.success_rate;
        ++a.cells;
        ranking.cells.push_back(c);
      }
    }
  }
  for (auto& [label, a] : aggregates) {
    if (a.cells == 0) continue;
    a.mean_rank /= static_cast<double>(a.cells);
    a.success_rate /= static_cast<double>(a.cells);
    ranking.planners.push_back(a);
  }
  std::stable_sort(ranking.planners.begin(), ranking.planners.end(),
                   [](const PlannerAggregate& a, const PlannerAggregate& b) {
                     return a.mean_rank < b.mean_rank;
                   });
  return ranking;
}

std::string worldRankingMarkdown(const WorldRanking& ranking,
                                 const std::vector<std::string>& sources) {
  std::string out = "Episodes from:";
  for (const std::string& s : sources) out += " `" + s + "`";
  out +=
      ".\n\nEach world x mode ranks its planners on three measures: success rate (goal reached, "
      "no crash), median mapped volume at the world's reference time (an episode that ended "
      "earlier keeps its final volume) and median time to 90 % coverage of the observable "
      "volume (never reached counts as never); 1 is the best, ties share the mean rank. The "
      "world rank is the rank of the mean of the three. Ranks describe these episodes; whether "
      "two planners' difference on a world is significant is in each folder's table.md "
      "(\"Pairwise\"). The mean success rate weighs every world x mode alike, however many "
      "starts it has.\n\n## Across worlds\n\n"
      "| Rank | Planner | Mean world rank | Best – worst | Worlds x modes | Episodes | Mean "
      "success rate |\n|---:|---|---:|---:|---:|---:|---:|\n";
  std::vector<double> negated;
  for (const PlannerAggregate& a : ranking.planners) negated.push_back(-a.mean_rank);
  const std::vector<double> overall = ranksHigherBetter(negated);
  for (std::size_t i = 0; i < ranking.planners.size(); ++i) {
    const PlannerAggregate& a = ranking.planners[i];
    out += "| " + rankText(overall[i]) + " | " + a.label + " | " + fixedDigits(a.mean_rank, 2) +
           " | " + rankText(a.best_rank) + " – " + rankText(a.worst_rank) + " | " +
           std::to_string(a.cells) + " | " + std::to_string(a.episodes) + " | " +
           fixedDigits(100.0 * a.success_rate, 0) + "% |\n";
  }
  out +=
      "\n## Per world\n\n| World | Mode | Rank | Planner | Episodes | Success rate | Median "
      "volume at reference time (m^3) | Median time to 90% coverage (s) |\n"
      "|---|---|---:|---|---:|---:|---:|---:|\n";
  for (const WorldPlannerCell& c : ranking.cells)
    out += "| " + c.world + " | " + c.mode + " | " + rankText(c.world_rank) + " | " + c.label +
           " | " + std::to_string(c.episodes) + " | " + fixedDigits(100.0 * c.success_rate, 0) +
           "% | " + fixedDigits(c.volume_median, 0) + " | " + secondsText(c.time_to_90_median) +
           " |\n";
  return out;
}

}  // namespace peacock::metrics
