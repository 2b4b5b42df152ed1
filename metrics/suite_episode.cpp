#include "metrics/suite_episode.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "metrics/json_writer.hpp"

namespace peacock::metrics {
namespace {

using nlohmann::json;

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json readJson(const std::filesystem::path& file) {
  try {
    return json::parse(readText(file));
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// A JSON null (how the writer stores non-finite numbers) reads back as NaN.
double number(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

Eigen::Vector3d vector3(const json& j) {
  return {number(j.at(0)), number(j.at(1)), number(j.at(2))};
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
  const json j = readJson(file);
  try {
    SuiteEpisodeMeta m;
    m.suite = j.at("suite").get<std::string>();
    m.spec_hash = j.at("spec_hash").get<std::string>();
    m.scenario = j.at("scenario").get<std::string>();
    m.planner = j.at("planner").get<std::string>();
    m.label = j.at("label").get<std::string>();
    m.variant = j.at("variant").get<std::string>();
    m.mode = j.at("mode").get<std::string>();
    m.seed = j.at("seed").get<std::uint64_t>();
    return m;
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

void readRecord(const json& j, EpisodeRecord& r, bool& has_metrics) {
  r.scenario_file = j.at("scenario").at("file").get<std::string>();
  r.scenario_name = j.at("scenario").at("name").get<std::string>();
  r.planner = j.at("planner").at("name").get<std::string>();
  r.mode = j.at("mode").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.status = j.at("status").get<std::string>();
  r.status_detail = j.at("status_detail").get<std::string>();
  has_metrics = j.contains("table3");
  if (!has_metrics) return;
  r.planner_params = j.at("planner").at("parameters_yaml").get<std::string>();
  r.planner_resolved_params = j.at("planner").value("resolved_parameters_yaml", "");
  r.scenario_resolved = j.at("scenario").value("resolved_yaml", "");
  r.start_position = vector3(j.at("start_position_m"));
  r.start_yaw = number(j.at("start_yaw_rad"));
  r.end_time_s = number(j.at("end_time_s"));
  r.end_position = vector3(j.at("end_position_m"));
  r.takeoff_duration_s = number(j.at("takeoff_duration_s"));
  const json& t = j.at("table3");
  r.table3.duration_s = number(t.at("duration_s"));
  r.table3.flight_length_m = number(t.at("flight_length_m"));
  r.table3.average_velocity_mps = number(t.at("average_velocity_mps"));
  r.table3.mapped_volume_m3 = number(t.at("mapped_volume_m3"));
  r.table3.average_rate_of_mapping_m3ps = number(t.at("average_rate_of_mapping_m3ps"));
  r.table3.mapping_efficiency_m3pm = number(t.at("mapping_efficiency_m3pm"));
  const json& e = j.at("extras");
  r.mapped_volume_unbounded_m3 = number(e.at("mapped_volume_unbounded_m3"));
  r.true_free_volume_m3 = number(e.at("true_free_volume_m3"));
  r.observable_volume_m3 = number(e.at("observable_volume_m3"));
  r.coverage = number(e.at("coverage"));
  r.reference_time_s = number(e.at("reference_time_s"));
  r.mapped_volume_at_reference_time_m3 = number(e.at("mapped_volume_at_reference_time_m3"));
  r.tracking_error_rms_m = number(e.at("tracking_error_rms_m"));
  r.tracking_error_max_m = number(e.at("tracking_error_max_m"));
  r.control_effort_jerk_sq = number(e.at("control_effort_jerk_sq"));
  r.control_effort_snap_sq = number(e.at("control_effort_snap_sq"));
  r.cycles = e.at("cycles").get<std::uint64_t>();
  r.recoveries = e.at("recoveries").get<std::uint64_t>();
  r.collisions = e.at("collisions").get<std::uint64_t>();
  r.frames = e.at("frames").get<std::uint64_t>();
  r.candidates_evaluated = e.at("candidates_evaluated").get<std::uint64_t>();
  r.map_lookups = e.at("map_lookups").get<std::uint64_t>();
  r.map_hash = e.at("map_hash").get<std::uint64_t>();
  r.peak_reference_speed_mps = number(e.at("peak_reference_speed_mps"));
  r.peak_reference_acceleration_mps2 = number(e.at("peak_reference_acceleration_mps2"));
  r.speed_limit_violations = e.at("speed_limit_violations").get<std::uint64_t>();
  r.acceleration_limit_violations = e.at("acceleration_limit_violations").get<std::uint64_t>();
  for (const auto& [name, counter] : e.at("planner_counters").items()) {
    r.planner_counters.push_back(
        {name, number(counter.at("total")), number(counter.at("mean")), number(counter.at("max"))});
  }
}

EpisodeTiming readTiming(const json& j) {
  EpisodeTiming t;
  const json& cpu = j.at("planning_cpu_ms");
  t.planning_cpu_ms = {number(cpu.at("mean")), number(cpu.at("p50")), number(cpu.at("p99")),
                       number(cpu.at("max"))};
  t.wall_time_s = number(j.at("wall_time_s"));
  t.real_time_factor = number(j.at("real_time_factor"));
  return t;
}

std::vector<FrameSample> readVolume(const std::filesystem::path& file) {
  std::istringstream in(readText(file));
  std::string line;
  std::getline(in, line);
  if (line.rfind("time_s,mapped_volume_m3", 0) != 0)
    throw std::runtime_error(file.string() + ": not a volume series");
  std::vector<FrameSample> series;
  while (std::getline(in, line)) {
    FrameSample s;
    char comma1 = 0;
    char comma2 = 0;
    std::istringstream fields(line);
    if (!(fields >> s.time_s >> comma1 >> s.mapped_volume_m3 >> comma2 >>
          s.mapped_volume_unbounded_m3))
      throw std::runtime_error(file.string() + ": bad line '" + line + "'");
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
  w.key("schema").value("peacock-bench/suite-episode/1");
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
  const std::filesystem::path record_file = dir / "episode.json";
  const json record = readJson(record_file);
  try {
    readRecord(record, e.record, e.has_metrics);
  } catch (const json::exception& error) {
    throw std::runtime_error(record_file.string() + ": " + error.what());
  }
  if (e.has_metrics) {
    const std::filesystem::path timing_file = dir / "timing.json";
    try {
      e.timing = readTiming(readJson(timing_file));
    } catch (const json::exception& error) {
      throw std::runtime_error(timing_file.string() + ": " + error.what());
    }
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
