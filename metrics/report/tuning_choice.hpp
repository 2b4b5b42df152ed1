#pragma once

#include <string>
#include <vector>

#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics {

/// The tuning protocol's score of one parameter grid point of one planner entry
/// (docs/fair_baselines.md "Fair baselines"): on each scenario, every grid point of the entry is
/// ranked by three measures (success rate, median coverage, median volume at the reference time or
/// at the episode's end when it ended earlier), 1 for the best and tied points sharing the mean of
/// their ranks; the score is the sum of those ranks over the scenarios and the three measures
/// (lower is better). Every planner gets the same budget by construction of the suite (the same
/// number of grid points, scenarios, modes and seeds), which tuning.md states per entry.
struct TuningPoint {
  std::string label;    // the planner entry
  std::string variant;  // its grid point ("key=value,...")
  double rank_sum = 0.0;
  // The lowest rank sum; ties go to the first point in the episodes' order (the report reads
  // episode folders sorted by name, so the alphabetically first grid point).
  bool chosen = false;
  struct PerScenario {
    std::string scenario;
    std::size_t episodes = 0;
    double success_rate = 0.0;
    double coverage_median = 0.0;
    double volume_median = 0.0;
  };
  std::vector<PerScenario> scenarios;  // in order of first appearance
};

/// Every grid point of every planner entry with at least two, in suite order.
std::vector<TuningPoint> tuningPoints(const std::vector<SuiteEpisode>& episodes);

/// tuning.md: per entry, a table of its grid points (each scenario's success, coverage and
/// volume, the rank sum, the chosen point marked) and the budget; "" when no entry has two grid
/// points.
std::string tuningMarkdown(const std::vector<SuiteEpisode>& episodes);

}  // namespace peacock::metrics
