#pragma once

#include <string>
#include <vector>

#include "metrics/report/suite_episode.hpp"

namespace peacock::metrics::testing {

/// A suite episode with metrics: duration d, mapped volume v, the rest derived.
inline SuiteEpisode episode(const std::string& label, std::uint64_t seed, const std::string& status,
                            double duration, double volume, const std::string& mode = "kinematic") {
  SuiteEpisode e;
  e.id = label + "_" + mode + "_" + std::to_string(seed);
  e.meta = {"test", "hash", "wall_test", "peacock", label, "", mode, seed};
  e.has_metrics = true;
  e.record.status = status;
  e.record.seed = seed;
  e.record.mode = mode;
  e.record.table3.duration_s = duration;
  e.record.table3.mapped_volume_m3 = volume;
  e.record.table3.flight_length_m = 2.0 * duration;
  e.record.coverage = volume / 1000.0;
  e.record.planner_resolved_params = "speed: 5\nperiod: 1\n";
  e.record.scenario_resolved = "name: \"wall_test\"\ntime_limit: 60\n";
  e.timing = EpisodeTiming{{1.0, 0.9, 2.5, 3.0}, 4.0, 10.0};
  e.volume = {{0.0, 0.0, 0.0}, {0.5, 10.0, 10.0}, {1.0, 20.0, 20.0}, {duration, volume, volume}};
  return e;
}

/// An episode whose process crashed: status only.
inline SuiteEpisode crashedProcess(const std::string& label, std::uint64_t seed) {
  SuiteEpisode e;
  e.id = label + "_crash_" + std::to_string(seed);
  e.meta = {"test", "hash", "wall_test", "peacock", label, "", "kinematic", seed};
  e.record.status = toString(EpisodeStatus::process_crashed);
  e.record.status_detail = "signal 11";
  return e;
}

}  // namespace peacock::metrics::testing
