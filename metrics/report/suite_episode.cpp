#include "metrics/report/suite_episode.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "env/core/input_error.hpp"
#include "metrics/io/json_writer.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/io/strict_json.hpp"
#include "metrics/report/suite_tables.hpp"

namespace peacock::metrics {
namespace {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw env::InputError(file.string(), 0, "", "missing or unreadable");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using Path = std::vector<std::string>;

Eigen::Vector3d finiteVector3(const StrictJson& j, const Path& path) {
  const nlohmann::json& v = j.at(path);
  if (!v.is_array() || v.size() != 3) j.fail(path, "expected three numbers");
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number()) j.fail(path, "expected three numbers");
    out[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  }
  if (!out.allFinite()) j.fail(path, "expected three finite numbers");
  return out;
}

void writeMeta(JsonWriter& w, const SuiteEpisodeMeta& m) {
  w.key("suite").value(m.suite);
  w.key("spec_hash").value(m.spec_hash);
  w.key("scenario").value(m.scenario);
  w.key("planner").value(m.planner);
  w.key("label").value(m.label);
  w.key("variant").value(m.variant);
  w.key("mode").value(m.mode);
  w.key("seed").value(m.seed);
}

SuiteEpisodeMeta readMeta(const std::filesystem::path& file) {
  const StrictJson j(file);
  SuiteEpisodeMeta m;
  m.suite = j.text({"suite"});
  m.spec_hash = j.text({"spec_hash"});
  m.scenario = j.text({"scenario"});
  m.planner = j.text({"planner"});
  m.label = j.text({"label"});
  m.variant = j.text({"variant"});
  m.mode = j.text({"mode"});
  m.seed = j.count({"seed"});
  return m;
}

bool isProcessOutcome(const std::string& status) {
  return isStatus(status, EpisodeStatus::process_crashed) ||
         isStatus(status, EpisodeStatus::wall_limit) ||
         isStatus(status, EpisodeStatus::process_failed);
}

// Physical ranges of what an episode can measure: a value beyond them was not measured (a
// hand edit or a corrupt file: 1e308 s showed as "5...e307 +- inf" in a table). Generous, so no
// real episode comes near: a year of flight, a million kilometres, a cubic kilometre of map.
constexpr double kMaxSeconds = 3.2e7;
constexpr double kMaxMetres = 1e9;
constexpr double kMaxCubicMetres = 1e9;
constexpr double kMaxSpeed = 1e4;  // m/s, for average and peak reference speed

double withinRange(const StrictJson& j, double value, const std::vector<std::string>& path,
                   double most) {
  if (value > most || value < -most) {
    std::string bound;
    appendShortest(bound, most);
    j.fail(path, "expected at most " + bound +
                     " in magnitude (more than an episode can measure), got " + j.at(path).dump());
  }
  return value;
}

// Every value a report or comparison uses is checked: a number the writer always writes
// finite must be finite (a null there is a hand edit), a value it may write as null (a ratio
// over nothing, a volume at a time not reached) reads as NaN.
void readRecord(const StrictJson& j, EpisodeRecord& r, bool& has_metrics) {
  r.scenario_file = j.text({"scenario", "file"});
  r.scenario_name = j.text({"scenario", "name"});
  r.planner = j.text({"planner", "name"});
  r.mode = j.text({"mode"});
  r.seed = j.count({"seed"});
  r.status = j.text({"status"});
  const std::vector<std::string>& known = suiteOutcomes();
  if (std::find(known.begin(), known.end(), r.status) == known.end())
    j.fail({"status"},
           "expected an episode status (goal_reached, crashed, time_limit, ...), got '" + r.status +
               "'");
  r.status_detail = j.text({"status_detail"});
  has_metrics = j.has({"table3"});
  if (!has_metrics) {
    // Only an episode whose process did not finish has no metrics: a record of the runner's
    // own outcome without table3 was cut or edited.
    if (!isProcessOutcome(r.status)) j.fail({"table3"}, "missing for status '" + r.status + "'");
    return;
  }
  r.planner_params = j.text({"planner", "parameters_yaml"});
  if (j.has({"planner", "resolved_parameters_yaml"}))
    r.planner_resolved_params = j.text({"planner", "resolved_parameters_yaml"});
  if (j.has({"scenario", "resolved_yaml"}))
    r.scenario_resolved = j.text({"scenario", "resolved_yaml"});
  r.start_position = finiteVector3(j, {"start_position_m"});
  r.start_yaw = j.finite({"start_yaw_rad"});
  r.end_time_s = withinRange(j, j.nonNegative({"end_time_s"}), {"end_time_s"}, kMaxSeconds);
  r.end_position = finiteVector3(j, {"end_position_m"});
  r.takeoff_duration_s = j.nonNegative({"takeoff_duration_s"});
  r.table3.duration_s = withinRange(j, j.nonNegative({"table3", "duration_s"}),
                                    {"table3", "duration_s"}, kMaxSeconds);
  r.table3.flight_length_m = withinRange(j, j.nonNegative({"table3", "flight_length_m"}),
                                         {"table3", "flight_length_m"}, kMaxMetres);
  r.table3.average_velocity_mps = withinRange(j, j.numberOrNull({"table3", "average_velocity_mps"}),
                                              {"table3", "average_velocity_mps"}, kMaxSpeed);
  r.table3.mapped_volume_m3 = withinRange(j, j.nonNegative({"table3", "mapped_volume_m3"}),
                                          {"table3", "mapped_volume_m3"}, kMaxCubicMetres);
  r.table3.average_rate_of_mapping_m3ps =
      j.numberOrNull({"table3", "average_rate_of_mapping_m3ps"});
  r.table3.mapping_efficiency_m3pm = j.numberOrNull({"table3", "mapping_efficiency_m3pm"});
  r.mapped_volume_unbounded_m3 = j.nonNegative({"extras", "mapped_volume_unbounded_m3"});
  r.true_free_volume_m3 = j.nonNegative({"extras", "true_free_volume_m3"});
  r.observable_volume_m3 = j.nonNegative({"extras", "observable_volume_m3"});
  r.coverage = j.numberOrNull({"extras", "coverage"});
  r.reference_time_s = j.numberOrNull({"extras", "reference_time_s"});
  r.mapped_volume_at_reference_time_m3 =
      j.numberOrNull({"extras", "mapped_volume_at_reference_time_m3"});
  // Absent from episodes written before issue 24's time-to-coverage metrics: undefined.
  for (std::size_t k = 0; k < EpisodeRecord::kCoverageLevels.size(); ++k) {
    const std::vector<std::string> path = {"extras", timeToCoverageKey(k)};
    r.time_to_coverage_s[k] =
        j.has(path) ? j.numberOrNull(path) : std::numeric_limits<double>::quiet_NaN();
  }
  r.tracking_error_rms_m = j.numberOrNull({"extras", "tracking_error_rms_m"});
  r.tracking_error_max_m = j.numberOrNull({"extras", "tracking_error_max_m"});
  r.control_effort_jerk_sq = j.numberOrNull({"extras", "control_effort_jerk_sq"});
  r.control_effort_snap_sq = j.numberOrNull({"extras", "control_effort_snap_sq"});
  r.cycles = j.count({"extras", "cycles"});
  r.recoveries = j.count({"extras", "recoveries"});
  r.collisions = j.count({"extras", "collisions"});
  r.frames = j.count({"extras", "frames"});
  r.candidates_evaluated = j.count({"extras", "candidates_evaluated"});
  r.map_lookups = j.count({"extras", "map_lookups"});
  r.map_hash = j.count({"extras", "map_hash"});
  r.peak_reference_speed_mps = j.numberOrNull({"extras", "peak_reference_speed_mps"});
  r.peak_reference_acceleration_mps2 =
      j.numberOrNull({"extras", "peak_reference_acceleration_mps2"});
  r.speed_limit_violations = j.count({"extras", "speed_limit_violations"});
  r.acceleration_limit_violations = j.count({"extras", "acceleration_limit_violations"});
  for (const std::string& name : j.keys({"extras", "planner_counters"})) {
    r.planner_counters.push_back({name,
                                  j.numberOrNull({"extras", "planner_counters", name, "total"}),
                                  j.numberOrNull({"extras", "planner_counters", name, "mean"}),
                                  j.numberOrNull({"extras", "planner_counters", name, "max"})});
  }
}

EpisodeTiming readTiming(const StrictJson& j) {
  EpisodeTiming t;
  t.planning_cpu_ms = {
      j.numberOrNull({"planning_cpu_ms", "mean"}), j.numberOrNull({"planning_cpu_ms", "p50"}),
      j.numberOrNull({"planning_cpu_ms", "p99"}), j.numberOrNull({"planning_cpu_ms", "max"})};
  t.wall_time_s = j.nonNegative({"wall_time_s"});
  t.real_time_factor = j.numberOrNull({"real_time_factor"});
  return t;
}

// volume.csv: the header, then "time,bounded,unbounded" lines of finite numbers, nothing else.
std::vector<FrameSample> readVolume(const std::filesystem::path& file) {
  std::istringstream in(readText(file));
  std::string line;
  std::getline(in, line);
  if (line.rfind("time_s,mapped_volume_m3", 0) != 0)
    throw env::InputError(file.string(), 1, "", "not a volume series (header)");
  std::vector<FrameSample> series;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    FrameSample s;
    char comma1 = 0;
    char comma2 = 0;
    std::istringstream fields(line);
    if (!(fields >> s.time_s >> comma1 >> s.mapped_volume_m3 >> comma2 >>
          s.mapped_volume_unbounded_m3) ||
        comma1 != ',' || comma2 != ',' || !(fields >> std::ws).eof() || !std::isfinite(s.time_s) ||
        !std::isfinite(s.mapped_volume_m3) || !std::isfinite(s.mapped_volume_unbounded_m3))
      throw env::InputError(file.string(), number, "",
                            "expected three finite numbers, got '" + line + "'");
    series.push_back(s);
  }
  return series;
}

// "<id>.partial.<pid>" (being written) and "<id>.stale.<pid>" (being replaced).
bool isInProgressName(const std::string& name) {
  return name.find(".partial.") != std::string::npos || name.find(".stale.") != std::string::npos;
}

int modeOrder(const std::string& mode) {
  return mode == "kinematic" ? 0 : mode == "dynamic" ? 1 : 2;
}

}  // namespace

std::string SuiteEpisode::group() const {
  return meta.scenario + " | " + meta.label + (meta.variant.empty() ? "" : " " + meta.variant) +
         " | " + meta.mode;
}

std::string suiteEpisodeMetaJson(const SuiteEpisodeMeta& meta) {
  JsonWriter w;
  w.beginObject();
  w.key("schema").value("peacock-bench/suite/suite-episode/1");
  writeMeta(w, meta);
  w.endObject();
  return w.str();
}

std::string failedEpisodeJson(const SuiteEpisodeMeta& meta, const std::string& status,
                              const std::string& detail) {
  JsonWriter w;
  w.beginObject();
  w.key("schema").value("peacock-bench/episode/1");
  w.key("scenario").beginObject();
  w.key("file").value("");
  w.key("name").value(meta.scenario);
  w.endObject();
  w.key("planner").beginObject();
  w.key("name").value(meta.planner);
  w.endObject();
  w.key("mode").value(meta.mode);
  w.key("seed").value(meta.seed);
  w.key("status").value(status);
  w.key("status_detail").value(detail);
  w.endObject();
  return w.str();
}

SuiteEpisode readSuiteEpisode(const std::filesystem::path& dir, bool with_volume) {
  SuiteEpisode e;
  e.id = dir.filename().string();
  e.meta = readMeta(dir / "suite_episode.json");
  const StrictJson record(dir / "episode.json");
  readRecord(record, e.record, e.has_metrics);
  // The record must be the episode its folder says it is (a copied or edited file is not).
  if (e.record.mode != e.meta.mode) {
    record.fail({"mode"},
                "'" + e.record.mode + "', but suite_episode.json says '" + e.meta.mode + "'");
  }
  if (e.record.seed != e.meta.seed) {
    record.fail({"seed"}, std::to_string(e.record.seed) + ", but suite_episode.json says " +
                              std::to_string(e.meta.seed));
  }
  if (e.has_metrics) {
    e.timing = readTiming(StrictJson(dir / "timing.json"));
    if (with_volume) e.volume = readVolume(dir / "volume.csv");
  }
  return e;
}

std::optional<std::string> completedSpecHash(const std::filesystem::path& dir) {
  try {
    const SuiteEpisode e = readSuiteEpisode(dir, true);
    return e.meta.spec_hash;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<SuiteEpisode> readSuiteEpisodes(const std::filesystem::path& episodes_dir,
                                            bool with_volume, std::vector<std::string>& problems) {
  std::vector<SuiteEpisode> episodes;
  if (!std::filesystem::is_directory(episodes_dir)) return episodes;
  std::vector<std::filesystem::path> dirs;
  for (const auto& entry : std::filesystem::directory_iterator(episodes_dir))
    if (entry.is_directory() && !isInProgressName(entry.path().filename().string()))
      dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& dir : dirs) {
    try {
      episodes.push_back(readSuiteEpisode(dir, with_volume));
    } catch (const std::exception& error) {
      problems.push_back(error.what());
    }
  }
  std::sort(episodes.begin(), episodes.end(), [](const SuiteEpisode& a, const SuiteEpisode& b) {
    return std::make_tuple(a.meta.scenario, a.meta.label, a.meta.variant, modeOrder(a.meta.mode),
                           a.meta.seed,
                           a.id) < std::make_tuple(b.meta.scenario, b.meta.label, b.meta.variant,
                                                   modeOrder(b.meta.mode), b.meta.seed, b.id);
  });
  return episodes;
}

}  // namespace peacock::metrics
