#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/io/build_info.hpp"
#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics {

/// A metric a baseline pins. A change is a regression when it exceeds both the relative and the
/// absolute tolerance (the absolute floor keeps a 2 ms step of duration or 0.3 m^3 of a tiny
/// volume from failing).
struct BaselineMetric {
  const char* name;  // the baseline's key
  double relative_tolerance;
  double absolute_tolerance;
  double (*value)(const EpisodeRecord&);  // NaN where undefined (written as null)
};

/// Table 3's columns, the reference-time volume (undefined for an episode that ended before
/// the reference time) and coverage. Episodes are deterministic on one toolchain, so the
/// tolerances are for another compiler or libm, where rounding differs (docs/ci.md "CI").
const std::vector<BaselineMetric>& baselineMetrics();

/// The baseline document of a suite's episodes: the suite's name, per episode (by folder id)
/// its status, the baseline metrics and its map hash, plus the build that made them.
/// Deterministic.
std::string baselineJson(const std::vector<SuiteEpisode>& episodes, const BuildInfo& build);

/// What compareToBaseline found.
struct BaselineComparison {
  std::string report;           // Markdown: every episode and metric that moved, and a summary
  std::size_t regressions = 0;  // status changes, metrics beyond tolerance, missing/new episodes
  std::size_t identical_maps = 0;
  std::size_t compared = 0;
};

/// Compares episodes with the baseline file. Throws env::InputError naming the file when it is
/// missing, not JSON or lacks a field. When the episodes are of another suite than the
/// baseline's, the report says so first and that counts as a regression; then a line names
/// the baseline's host and this one, and says when they differ. With `exact`, every difference is a
/// regression: any metric that moved at all, and a map hash that differs (the host emulation test's
/// rule).
BaselineComparison compareToBaseline(const std::vector<SuiteEpisode>& episodes,
                                     const std::filesystem::path& baseline_file,
                                     bool exact = false);

}  // namespace peacock::metrics
