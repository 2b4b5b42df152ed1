#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "metrics/collectors/metric_collector.hpp"
#include "metrics/io/episode_record.hpp"
#include "metrics/io/episode_status.hpp"

namespace peacock::metrics {

/// Where one suite episode belongs, written by `suite episode` as suite_episode.json beside
/// episode.json: the spec hash that resume compares and the labels the report groups by.
struct SuiteEpisodeMeta {
  std::string suite;
  std::string spec_hash;
  std::string scenario;  // scenario name
  std::string planner;   // registry name
  std::string label;     // the planner entry's label
  std::string variant;   // the parameter grid point, "" when the entry has no grid
  std::string mode;
  std::uint64_t seed = 0;
};

std::string suiteEpisodeMetaJson(const SuiteEpisodeMeta& meta);

/// The episode.json of an episode whose process ended without writing one: what ran and how
/// it ended (status one of the process outcomes above), no metrics.
std::string failedEpisodeJson(const SuiteEpisodeMeta& meta, const std::string& status,
                              const std::string& detail);

/// One episode folder read back (through nlohmann-json).
struct SuiteEpisode {
  std::string id;  // the folder's name
  SuiteEpisodeMeta meta;
  bool has_metrics = false;  // false when the process did not finish its episode
  EpisodeRecord record;      // status always; the rest when has_metrics
  std::optional<EpisodeTiming> timing;
  std::vector<FrameSample> volume;  // volume.csv, when read

  /// scenario, label, variant, mode: the report's row.
  std::string group() const;
};

/// Reads suite_episode.json and episode.json (and timing.json, and volume.csv when
/// with_volume) of dir, strictly (metrics/io/strict_json.hpp): a missing, truncated or
/// hand-edited file (a field deleted, of the wrong type, a null or NaN where the writer always
/// writes a finite number, a record without table3 for a finished episode, a mode or seed that
/// differs from suite_episode.json) is an env::InputError naming the file and the field.
SuiteEpisode readSuiteEpisode(const std::filesystem::path& dir, bool with_volume);

/// The spec hash of a completed episode folder, or nothing when the folder is missing,
/// partial or corrupt (any file readSuiteEpisode needs fails to read).
std::optional<std::string> completedSpecHash(const std::filesystem::path& dir);

/// Every episode folder under episodes_dir (".partial.<pid>" and ".stale.<pid>" folders are
/// in progress and skipped), sorted by scenario, label, variant, mode (kinematic first), seed. A
/// folder that fails to read is skipped and its problem appended to problems.
std::vector<SuiteEpisode> readSuiteEpisodes(const std::filesystem::path& episodes_dir,
                                            bool with_volume, std::vector<std::string>& problems);

}  // namespace peacock::metrics
