#pragma once

#include <filesystem>

#include "bench/sim/episode_runner.hpp"

namespace peacock::bench {

/// The files writeEpisodeFiles may write into an episode folder.
const std::vector<std::string>& episodeFileNames();

/// Throws env::InputError (field `field`, e.g. "--out") unless dir can take an episode's
/// files: a non-empty path, no name longer than 255 bytes, the folder (or its nearest existing
/// ancestor) a directory, and none of episodeFileNames() (nor their .tmp) an existing
/// non-file. Called before an episode flies, so a bad --out fails at once and writes nothing.
void checkEpisodeFolder(const std::filesystem::path& dir, const std::string& field);

/// Writes an episode's results into dir (created if needed), all of them first into a
/// staging folder dir/.writing, then each renamed into dir, so a failure while writing
/// leaves none of them: episode.json (deterministic record), timing.json (measured costs),
/// volume.csv (mapped volume at every frame), trace.csv (pose and reference at the camera
/// rate) and map.bt (the final OctoMap, opens in octovis); with a snapshot, also
/// snapshot.yaml and snapshot.ot (bench/sim/plan_snapshot.hpp).
void writeEpisodeFiles(const std::filesystem::path& dir, const EpisodeOutput& output);

/// The trace as CSV: time_s,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z.
std::string traceCsv(const std::vector<TraceSample>& trace);

}  // namespace peacock::bench
