#pragma once

#include <filesystem>

#include "bench/episode_runner.hpp"

namespace peacock::bench {

/// Writes an episode's results into dir (created if needed), each file to a temporary name
/// then renamed: episode.json (deterministic record), timing.json (measured costs),
/// volume.csv (mapped volume at every frame), trace.csv (pose and reference at the camera
/// rate) and map.bt (the final OctoMap, opens in octovis); with a snapshot, also
/// snapshot.yaml and snapshot.ot (bench/plan_snapshot.hpp).
void writeEpisodeFiles(const std::filesystem::path& dir, const EpisodeOutput& output);

/// The trace as CSV: time_s,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z.
std::string traceCsv(const std::vector<TraceSample>& trace);

}  // namespace peacock::bench
