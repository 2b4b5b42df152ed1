#include "bench/sim/episode_files.hpp"

#include <stdexcept>
#include <system_error>

#include "bench/sim/silenced_stderr.hpp"
#include "bench/sim/writable_folder.hpp"
#include "env/core/input_error.hpp"
#include "metrics/collectors/mapping_collector.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::bench {
namespace {

constexpr const char* kStagingFolder = ".writing";

}  // namespace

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

const std::vector<std::string>& episodeFileNames() {
  static const std::vector<std::string> names = {"episode.json", "timing.json", "volume.csv",
                                                 "trace.csv",    "map.bt",      "snapshot.yaml",
                                                 "snapshot.ot",  kStagingFolder};
  return names;
}

void checkEpisodeFolder(const std::filesystem::path& dir, const std::string& field) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& message) {
    throw env::InputError("", 0, field, message);
  };
  if (dir.empty()) fail("expected a folder, got an empty path");
  for (const fs::path& part : dir) {
    if (part.string().size() > 255)
      fail("expected names of at most 255 bytes, got one of " +
           std::to_string(part.string().size()));
  }
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) fail("'" + dir.string() + "' exists and is not a folder");
    for (const std::string& name : episodeFileNames()) {
      if (name == kStagingFolder) continue;  // cleared before writing
      for (const fs::path& file : {dir / name, dir / (name + ".tmp")}) {
        if (fs::exists(fs::symlink_status(file, ec)) && !fs::is_regular_file(file, ec))
          fail("'" + file.string() + "' exists and is not a file");
      }
    }
  }
  // The longest path written below: .writing/<file>.tmp.<pid> (metrics::writeFileAtomically).
  requireWritableFolder(dir, field, 64);
}

namespace {

// Writes every result file into staging, then renames them into dir.
void writeStagedFiles(const std::filesystem::path& staging, const std::filesystem::path& dir,
                      const EpisodeOutput& output) {
  namespace fs = std::filesystem;
  fs::create_directories(staging);
  std::vector<std::string> written = {"episode.json", "timing.json", "volume.csv", "trace.csv",
                                      "map.bt"};
  metrics::writeFileAtomically(staging / "episode.json",
                               metrics::episodeJson(output.record, metrics::currentBuildInfo()));
  metrics::writeFileAtomically(staging / "timing.json", metrics::timingJson(output.timing));
  metrics::writeFileAtomically(staging / "volume.csv",
                               metrics::volumeSeriesCsv(output.volume_series));
  metrics::writeFileAtomically(staging / "trace.csv", traceCsv(output.trace));
  {
    const SilencedStderr quiet;  // OctoMap prints " done." on every write
    output.map->writeBinary(staging / "map.bt");
  }
  if (output.snapshot) {
    writePlanSnapshot(staging, *output.snapshot);
    written.insert(written.end(), {"snapshot.yaml", "snapshot.ot"});
  }
  // All or nothing: a folder in the way of one file stops before any is renamed.
  for (const std::string& name : written) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir / name, ec)) && !fs::is_regular_file(dir / name, ec)) {
      fs::remove_all(staging);
      throw std::runtime_error("cannot write " + (dir / name).string() +
                               ": it exists and is not a file");
    }
  }
  for (const std::string& name : written) fs::rename(staging / name, dir / name);
  fs::remove_all(staging);
}
}  // namespace

void writeEpisodeFiles(const std::filesystem::path& dir, const EpisodeOutput& output) {
  namespace fs = std::filesystem;
  const fs::path staging = dir / kStagingFolder;
  fs::remove_all(staging);
  try {
    writeStagedFiles(staging, dir, output);
  } catch (...) {
    // A full disk or a failed write leaves nothing half-written behind (issue 27).
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace peacock::bench
