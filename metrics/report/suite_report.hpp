#pragma once

#include <string>
#include <vector>

#include "metrics/io/episode_record.hpp"

namespace peacock::metrics {

/// The spread of one metric over a suite's episodes.
struct Spread {
  double median = 0.0;  // mean of the two middle values for an even count
  double min = 0.0;
  double max = 0.0;
};

/// Median, min and max of values (all zero when empty).
Spread spreadOf(std::vector<double> values);

/// A suite's results as Markdown: for each (planner, mode) group, in order of first
/// appearance, the episode count, how many reached the goal, crashed, found no feasible move or
/// ended otherwise, and median [min, max] of each Table 3 column, the volume at the reference time
/// and coverage over all its episodes; then one line per episode.
std::string suiteMarkdown(const std::vector<EpisodeRecord>& records);

/// One CSV line per episode: planner,mode,seed,status,end_time_s, the Table 3 columns,
/// volume at the reference time, coverage, tracking RMS and max, recoveries.
std::string suiteCsv(const std::vector<EpisodeRecord>& records);

}  // namespace peacock::metrics
