#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "metrics/io/episode_status.hpp"
#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics {

/// episodes.csv: one line per suite episode with every value the report's paired tests and
/// results/claims.md use, so claims can be recomputed from a committed results folder without
/// its (large) episode folders. Numbers are written shortest round-trip, so a value read back is
/// the value in episode.json bit for bit; an undefined value (no metrics, a level not reached)
/// is an empty field.

/// The value columns, in file order: "end_time_s", every suiteMetrics() csv_name, then the
/// measured planning CPU per cycle ("planning_cpu_median_ms", "planning_cpu_p99_ms", from
/// timing.json: host-dependent).
const std::vector<std::string>& episodeTableValueColumns();

/// One line of episodes.csv read back.
struct EpisodeRow {
  std::string scenario;
  std::string planner;
  std::string label;
  std::string variant;
  std::string mode;
  std::uint64_t seed = 0;
  std::string status;
  std::uint64_t collisions = 0;
  std::map<std::string, double> values;  // every value column; NaN when undefined

  /// Goal reached with no crash: the report's success.
  bool succeeded() const {
    return isStatus(status, EpisodeStatus::goal_reached) && collisions == 0;
  }
  /// values.at(column), NaN when the column is not one of the value columns.
  double value(const std::string& column) const;
};

/// The episodes (readSuiteEpisodes order) as episodes.csv text.
std::string episodeTableCsv(const std::vector<SuiteEpisode>& episodes);

/// Parses episodes.csv text strictly: the header must be exactly today's, every line must have
/// its fields, every number must parse whole and (seed, collisions) be a whole number. A problem
/// is an env::InputError naming file, line and column.
std::vector<EpisodeRow> parseEpisodeTableCsv(const std::string& text, const std::string& file);

/// Reads and parses file (a missing file is an InputError too).
std::vector<EpisodeRow> readEpisodeTableCsv(const std::filesystem::path& file);

}  // namespace peacock::metrics
