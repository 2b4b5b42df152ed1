#pragma once

#include <string>
#include <vector>

#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics {

/// Facts of the machine writing the log (kept out of the function so tests are exact).
struct OmplLogHeader {
  std::string version;   // "peacock-bench version <commit>"
  std::string hostname;  // one word
  std::string date;      // "YYYY-MM-DD HH:MM:SS"
};

/// One experiment of OMPL's benchmark log format (doc/markdown/benchmark.md, "The benchmark
/// logfile format"), which ompl_benchmark_statistics.py loads into the SQLite database that
/// Planner Arena reads.
struct OmplExperimentLog {
  std::string name;  // "<scenario>.<mode>", no spaces (the parser takes the last word)
  std::string text;
};

/// One experiment per scenario x mode, one planner per planner label x variant (its resolved
/// parameters as the common properties), one run per episode (seed), with the run properties
/// time (= duration) and solved (goal reached) that Planner Arena plots, status as an ENUM, the
/// Table 3 columns and the extras as typed properties (an episode without metrics leaves them
/// empty), and the mapped volume over time as progress properties (time, mapped_volume_m3)
/// sampled every second, so Planner Arena's progress plot is the volume-vs-time graph.
/// ompl_benchmark_statistics.py reads one experiment per file: write each to its own file.
std::vector<OmplExperimentLog> omplBenchmarkLogs(const std::vector<SuiteEpisode>& episodes,
                                                 const OmplLogHeader& header);

}  // namespace peacock::metrics
