#include "metrics/report/ompl_benchmark_log.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include "metrics/io/episode_status.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/report/suite_tables.hpp"

namespace peacock::metrics {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return "inf";
  std::string out;
  appendShortest(out, v);
  return out;
}

// A run property: name, OMPL type, and its value for an episode with metrics.
struct RunProperty {
  const char* name;
  const char* type;
  std::function<std::string(const SuiteEpisode&)> value;
};

std::string statusIndex(const SuiteEpisode& e) {
  const auto& outcomes = suiteOutcomes();
  const auto it = std::find(outcomes.begin(), outcomes.end(), e.record.status);
  return std::to_string(it - outcomes.begin());  // unknown statuses get the index past the end
}

const std::vector<RunProperty>& runProperties() {
  using R = const SuiteEpisode&;
  static const std::vector<RunProperty> all = {
      {"time", "REAL", [](R e) { return number(e.record.table3.duration_s); }},
      {"solved", "BOOLEAN",
       [](R e) {
         return std::string(isStatus(e.record.status, EpisodeStatus::goal_reached) ? "1" : "0");
       }},
      {"status", "ENUM", statusIndex},
      {"seed", "INTEGER", [](R e) { return std::to_string(e.meta.seed); }},
      {"duration_s", "REAL", [](R e) { return number(e.record.table3.duration_s); }},
      {"flight_length_m", "REAL", [](R e) { return number(e.record.table3.flight_length_m); }},
      {"average_velocity_mps", "REAL",
       [](R e) { return number(e.record.table3.average_velocity_mps); }},
      {"mapped_volume_m3", "REAL", [](R e) { return number(e.record.table3.mapped_volume_m3); }},
      {"average_rate_of_mapping_m3ps", "REAL",
       [](R e) { return number(e.record.table3.average_rate_of_mapping_m3ps); }},
      {"mapping_efficiency_m3pm", "REAL",
       [](R e) { return number(e.record.table3.mapping_efficiency_m3pm); }},
      {"mapped_volume_at_reference_time_m3", "REAL",
       [](R e) { return number(e.record.mapped_volume_at_reference_time_m3); }},
      {"coverage", "REAL", [](R e) { return number(e.record.coverage); }},
      {"tracking_error_rms_m", "REAL", [](R e) { return number(e.record.tracking_error_rms_m); }},
      {"tracking_error_max_m", "REAL", [](R e) { return number(e.record.tracking_error_max_m); }},
      {"peak_reference_speed_mps", "REAL",
       [](R e) { return number(e.record.peak_reference_speed_mps); }},
      {"peak_reference_acceleration_mps2", "REAL",
       [](R e) { return number(e.record.peak_reference_acceleration_mps2); }},
      {"speed_limit_violations", "INTEGER",
       [](R e) { return std::to_string(e.record.speed_limit_violations); }},
      {"acceleration_limit_violations", "INTEGER",
       [](R e) { return std::to_string(e.record.acceleration_limit_violations); }},
      {"cycles", "INTEGER", [](R e) { return std::to_string(e.record.cycles); }},
      {"recoveries", "INTEGER", [](R e) { return std::to_string(e.record.recoveries); }},
      {"planning_cpu_median_ms", "REAL",
       [](R e) { return e.timing ? number(e.timing->planning_cpu_ms.p50) : std::string(); }},
      {"planning_cpu_p99_ms", "REAL",
       [](R e) { return e.timing ? number(e.timing->planning_cpu_ms.p99) : std::string(); }},
      {"wall_time_s", "REAL",
       [](R e) { return e.timing ? number(e.timing->wall_time_s) : std::string(); }},
  };
  return all;
}

// The mapped volume at every whole second: the last frame at or before it.
std::string progressLine(const SuiteEpisode& e) {
  std::string line;
  if (!e.has_metrics || e.volume.empty()) return line;
  std::size_t frame = 0;
  const double end = e.volume.back().time_s;
  for (int second = 0; second <= static_cast<int>(std::floor(end)); ++second) {
    while (frame + 1 < e.volume.size() && e.volume[frame + 1].time_s <= second) ++frame;
    line += std::to_string(second) + "," + number(e.volume[frame].mapped_volume_m3) + ",;";
  }
  return line;
}

// "key = value" lines from a block YAML mapping of scalars ("key: value" lines).
std::vector<std::string> commonProperties(const SuiteEpisode& e) {
  std::vector<std::string> out;
  out.push_back("planner = " + e.meta.planner);
  std::istringstream lines(e.record.planner_resolved_params);
  std::string line;
  while (std::getline(lines, line)) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos || line.front() == ' ') continue;
    out.push_back(line.substr(0, colon) + " = " + line.substr(colon + 2));
  }
  return out;
}

}  // namespace

std::vector<OmplExperimentLog> omplBenchmarkLogs(const std::vector<SuiteEpisode>& episodes,
                                                 const OmplLogHeader& header) {
  // Experiments and planners in order of first appearance (episodes are sorted).
  std::vector<std::pair<std::string, std::string>> experiments;  // scenario, mode
  for (const SuiteEpisode& e : episodes) {
    const std::pair<std::string, std::string> key{e.meta.scenario, e.meta.mode};
    if (std::find(experiments.begin(), experiments.end(), key) == experiments.end())
      experiments.push_back(key);
  }
  std::vector<OmplExperimentLog> logs;
  for (const auto& [scenario, mode] : experiments) {
    std::vector<const SuiteEpisode*> members;
    std::vector<std::string> planners;
    const auto plannerName = [](const SuiteEpisode& e) {
      return e.meta.label + (e.meta.variant.empty() ? "" : " " + e.meta.variant);
    };
    double total_time = 0.0;
    double time_limit = 0.0;
    std::string setup;
    std::size_t max_runs = 0;
    for (const SuiteEpisode& e : episodes) {
      if (e.meta.scenario != scenario || e.meta.mode != mode) continue;
      members.push_back(&e);
      if (std::find(planners.begin(), planners.end(), plannerName(e)) == planners.end())
        planners.push_back(plannerName(e));
      if (e.timing) total_time += e.timing->wall_time_s;
      if (setup.empty()) setup = e.record.scenario_resolved;
      const auto limit = e.record.scenario_resolved.find("\ntime_limit: ");
      if (time_limit == 0.0 && limit != std::string::npos)
        time_limit = std::stod(e.record.scenario_resolved.substr(limit + 13));
    }
    std::string name;
    for (const char c : scenario + "." + mode) name += (c == ' ' || c == '\t') ? '_' : c;

    std::string t;
    t += header.version + "\n";
    t += "Experiment " + name + "\n";
    t += "Running on " + header.hostname + "\n";
    t += "Starting at " + header.date + "\n";
    t += "<<<|\n";
    std::istringstream setup_lines(setup.empty() ? "scenario " + scenario + "\n" : setup);
    std::string line;
    while (std::getline(setup_lines, line)) t += line + "\n";
    t += "|>>>\n";
    t += "0 is the random seed\n";  // each run's own seed is its seed property
    t += number(time_limit) + " seconds per run\n";
    t += "0 MB per run\n";
    for (const std::string& p : planners) {
      std::size_t runs = 0;
      for (const SuiteEpisode* e : members) runs += plannerName(*e) == p ? 1 : 0;
      max_runs = std::max(max_runs, runs);
    }
    t += std::to_string(max_runs) + " runs per planner\n";
    t += number(total_time) + " seconds spent to collect the data\n";
    t += "1 enum type\nstatus";
    for (const std::string& outcome : suiteOutcomes()) t += "|" + outcome;
    t += "\n" + std::to_string(planners.size()) + " planners\n";
    for (const std::string& p : planners) {
      std::vector<const SuiteEpisode*> runs;
      for (const SuiteEpisode* e : members)
        if (plannerName(*e) == p) runs.push_back(e);
      t += p + "\n";
      const std::vector<std::string> common = commonProperties(*runs.front());
      t += std::to_string(common.size()) + " common properties\n";
      for (const std::string& c : common) t += c + "\n";
      t += std::to_string(runProperties().size()) + " properties for each run\n";
      for (const RunProperty& property : runProperties())
        t += std::string(property.name) + " " + property.type + "\n";
      t += std::to_string(runs.size()) + " runs\n";
      for (const SuiteEpisode* e : runs) {
        for (const RunProperty& property : runProperties()) {
          const bool always = std::string(property.name) == "status" ||
                              std::string(property.name) == "solved" ||
                              std::string(property.name) == "seed";
          t += (e->has_metrics || always ? property.value(*e) : std::string()) + "; ";
        }
        t += "\n";
      }
      t += "2 progress properties for each run\ntime REAL\nmapped_volume_m3 REAL\n";
      t += std::to_string(runs.size()) + " runs\n";
      for (const SuiteEpisode* e : runs) t += progressLine(*e) + "\n";
      t += ".\n";
    }
    logs.push_back({name, t});
  }
  return logs;
}

}  // namespace peacock::metrics
