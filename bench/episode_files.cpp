#include "bench/episode_files.hpp"

#include "bench/silenced_stderr.hpp"
#include "metrics/atomic_file.hpp"
#include "metrics/build_info.hpp"
#include "metrics/episode_json.hpp"
#include "metrics/mapping_collector.hpp"
#include "metrics/number_format.hpp"

namespace peacock::bench {
std::string traceCsv(const std::vector<TraceSample>& trace) {
  std::string out = "time_s,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z\n";
  for (const TraceSample& s : trace) {
    const double values[] = {s.time_s,
                             s.position.x(),
                             s.position.y(),
                             s.position.z(),
                             s.velocity.x(),
                             s.velocity.y(),
                             s.velocity.z(),
                             s.yaw,
                             s.reference_position.x(),
                             s.reference_position.y(),
                             s.reference_position.z()};
    for (std::size_t i = 0; i < std::size(values); ++i) {
      if (i > 0) out += ',';
      metrics::appendShortest(out, values[i]);
    }
    out += '\n';
  }
  return out;
}

void writeEpisodeFiles(const std::filesystem::path& dir, const EpisodeOutput& output) {
  std::filesystem::create_directories(dir);
  metrics::writeFileAtomically(dir / "episode.json",
                               metrics::episodeJson(output.record, metrics::currentBuildInfo()));
  metrics::writeFileAtomically(dir / "timing.json", metrics::timingJson(output.timing));
  metrics::writeFileAtomically(dir / "volume.csv", metrics::volumeSeriesCsv(output.volume_series));
  metrics::writeFileAtomically(dir / "trace.csv", traceCsv(output.trace));
  {
    const SilencedStderr quiet;  // OctoMap prints " done." on every write
    output.map->writeBinary(dir / "map.bt");
  }
  if (output.snapshot) writePlanSnapshot(dir, *output.snapshot);
}

}  // namespace peacock::bench
