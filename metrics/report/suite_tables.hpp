#pragma once

#include <string>
#include <vector>

#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics {

/// The report's tables over a suite's episodes (readSuiteEpisodes order; one group per
/// scenario x planner label x variant x mode). Deterministic: only episode.json values enter,
/// so the same episodes give byte-identical text however they were run. Measured costs (CPU,
/// wall time), which vary run to run, are in suiteTimingMarkdown() instead.

/// One metric column: its title, how many decimals, whether higher is better (for the
/// pairwise comparison) and how to read it from a record.
struct SuiteMetric {
  const char* title;
  const char* csv_name;
  int digits;
  bool higher_is_better;
  double (*value)(const EpisodeRecord&);
};
const std::vector<SuiteMetric>& suiteMetrics();

/// table.md: outcomes per group (episodes, success rate = goal reached with no crash, with its
/// 95 % Wilson interval, every outcome's count, limit violations), then each metric as
/// mean ± std and as median [IQR] over the group's episodes with metrics, with the paper's two
/// published rows for reference, then the pairwise comparison of every two planner variants
/// over their common seeds, then one line per episode.
std::string suiteTableMarkdown(const std::vector<SuiteEpisode>& episodes);

/// table.csv: one line per group with the same numbers (every metric's n, mean, std, median,
/// q1, q3), shortest round-trip numbers.
std::string suiteTableCsv(const std::vector<SuiteEpisode>& episodes);

/// timing.md: planning CPU per cycle (median over episodes of each episode's median and p99)
/// and episode wall time per group. Measured, so it differs from run to run.
std::string suiteTimingMarkdown(const std::vector<SuiteEpisode>& episodes);

/// The outcome names the tables count, in column order.
const std::vector<std::string>& suiteOutcomes();

}  // namespace peacock::metrics
