#include "metrics/report/tuning_choice.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "metrics/io/episode_status.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/stats/statistics.hpp"

namespace peacock::metrics {
namespace {

template <typename T>
std::size_t indexOf(std::vector<T>& order, const T& value) {
  const auto it = std::find(order.begin(), order.end(), value);
  if (it != order.end()) return static_cast<std::size_t>(it - order.begin());
  order.push_back(value);
  return order.size() - 1;
}

}  // namespace

std::vector<TuningPoint> tuningPoints(const std::vector<SuiteEpisode>& episodes) {
  std::vector<std::string> labels;
  std::map<std::string, std::vector<std::string>> variants;   // label -> in suite order
  std::map<std::string, std::vector<std::string>> scenarios;  // label -> in suite order
  for (const SuiteEpisode& e : episodes) {
    indexOf(labels, e.meta.label);
    indexOf(variants[e.meta.label], e.meta.variant);
    indexOf(scenarios[e.meta.label], e.meta.scenario);
  }
  std::vector<TuningPoint> out;
  for (const std::string& label : labels) {
    const std::vector<std::string>& points = variants[label];
    if (points.size() < 2) continue;
    std::vector<TuningPoint> entry(points.size());
    for (std::size_t v = 0; v < points.size(); ++v) {
      entry[v].label = label;
      entry[v].variant = points[v];
    }
    for (const std::string& scenario : scenarios[label]) {
      std::vector<double> success(points.size()), coverage(points.size()), volume(points.size());
      for (std::size_t v = 0; v < points.size(); ++v) {
        std::vector<double> cov, vol;
        std::size_t n = 0;
        std::size_t successes = 0;
        for (const SuiteEpisode& e : episodes) {
          if (e.meta.label != label || e.meta.variant != points[v] || e.meta.scenario != scenario)
            continue;
          ++n;
          if (isStatus(e.record.status, EpisodeStatus::goal_reached) && e.record.collisions == 0)
            ++successes;
          // A process that did not finish has no metrics: it maps nothing, as a crash at once.
          cov.push_back(e.has_metrics ? e.record.coverage : 0.0);
          // An episode that ended before the reference time has no volume there (NaN when
          // read back): it counts with the volume it had mapped at its end.
          const double at_reference = e.record.mapped_volume_at_reference_time_m3;
          vol.push_back(!e.has_metrics                ? 0.0
                        : std::isfinite(at_reference) ? at_reference
                                                      : e.record.table3.mapped_volume_m3);
        }
        TuningPoint::PerScenario s;
        s.scenario = scenario;
        s.episodes = n;
        s.success_rate = n == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(n);
        s.coverage_median = spreadOf(cov).median;
        s.volume_median = spreadOf(vol).median;
        success[v] = s.success_rate;
        coverage[v] = s.coverage_median;
        volume[v] = s.volume_median;
        entry[v].scenarios.push_back(s);
      }
      for (const std::vector<double>* measure : {&success, &coverage, &volume}) {
        const std::vector<double> ranks = ranksHigherBetter(*measure);
        for (std::size_t v = 0; v < points.size(); ++v) entry[v].rank_sum += ranks[v];
      }
    }
    std::size_t best = 0;
    for (std::size_t v = 1; v < entry.size(); ++v) {
      if (entry[v].rank_sum < entry[best].rank_sum) best = v;
    }
    entry[best].chosen = true;
    out.insert(out.end(), entry.begin(), entry.end());
  }
  return out;
}

std::string tuningMarkdown(const std::vector<SuiteEpisode>& episodes) {
  const std::vector<TuningPoint> points = tuningPoints(episodes);
  if (points.empty()) return "";
  std::string md =
      "Each planner entry's grid points ranked on every scenario by success rate, median "
      "coverage and median volume at the reference time (at the episode's end when it ended "
      "earlier): 1 is the best, ties share the mean rank. The rank sum over scenarios and the "
      "three measures decides (lowest; ties go to the first point listed). Cells: success rate / "
      "coverage / volume (m^3).\n";
  std::string label;
  for (const TuningPoint& p : points) {
    if (p.label != label) {
      label = p.label;
      std::set<std::string> modes;
      std::set<std::uint64_t> seeds;
      std::size_t points_of_label = 0;
      for (const TuningPoint& q : points) points_of_label += q.label == label ? 1 : 0;
      for (const SuiteEpisode& e : episodes) {
        if (e.meta.label != label) continue;
        modes.insert(e.meta.mode);
        seeds.insert(e.meta.seed);
      }
      std::string mode_list;
      for (const std::string& m : modes) mode_list += (mode_list.empty() ? "" : ", ") + m;
      md += "\n## " + label + "\n\nBudget: " + std::to_string(points_of_label) + " grid points x " +
            std::to_string(p.scenarios.size()) + " scenarios x " + std::to_string(modes.size()) +
            " mode(s) (" + mode_list + ") x " + std::to_string(seeds.size()) +
            " seeds.\n\n| Grid point |";
      std::string rule = "|---|";
      for (const TuningPoint::PerScenario& s : p.scenarios) {
        md += " " + s.scenario + " |";
        rule += "---:|";
      }
      md += " Rank sum | Chosen |\n" + rule + "---:|---|\n";
    }
    md += "| " + (p.variant.empty() ? std::string("-") : p.variant) + " |";
    for (const TuningPoint::PerScenario& s : p.scenarios) {
      md += " " + fixedDigits(s.success_rate, 2) + " / " + fixedDigits(s.coverage_median, 3) +
            " / " + fixedDigits(s.volume_median, 0) + " |";
    }
    md += " " + fixedDigits(p.rank_sum, 1) + " | " + (p.chosen ? "**chosen**" : "") + " |\n";
  }
  return md;
}

}  // namespace peacock::metrics
