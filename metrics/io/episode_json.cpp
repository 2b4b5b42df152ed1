#include "metrics/io/episode_json.hpp"

#include <cmath>

#include "metrics/io/json_writer.hpp"

namespace peacock::metrics {
namespace {

void writeSummary(JsonWriter& json, const Summary& summary) {
  json.beginObject();
  json.key("mean").value(summary.mean);
  json.key("p50").value(summary.p50);
  json.key("p99").value(summary.p99);
  json.key("max").value(summary.max);
  json.endObject();
}

}  // namespace

std::string episodeJson(const EpisodeRecord& r, const BuildInfo& build) {
  JsonWriter json;
  json.beginObject();
  json.key("schema").value("peacock-bench/episode/1");
  json.key("scenario").beginObject();
  json.key("file").value(r.scenario_file);
  json.key("name").value(r.scenario_name);
  json.key("resolved_yaml").value(r.scenario_resolved);
  json.endObject();
  json.key("planner").beginObject();
  json.key("name").value(r.planner);
  json.key("parameters_yaml").value(r.planner_params);
  json.key("resolved_parameters_yaml").value(r.planner_resolved_params);
  // What setup() resolved the vehicle limits to (docs/fair_baselines.md); null:
  // not kept (a variant with its check off) or never set up.
  json.key("effective_limits").beginObject();
  json.key("max_speed_mps").value(r.planner_max_speed_mps);
  json.key("max_acceleration_mps2").value(r.planner_max_acceleration_mps2);
  json.endObject();
  json.endObject();
  json.key("mode").value(r.mode);
  json.key("seed").value(r.seed);
  json.key("start_position_m").beginArray();
  for (int i = 0; i < 3; ++i) json.value(r.start_position[i]);
  json.endArray();
  json.key("start_yaw_rad").value(r.start_yaw);
  json.key("build").beginObject();
  json.key("git_commit").value(build.git_commit);
  json.key("compiler").value(build.compiler);
  json.key("build_type").value(build.build_type);
  json.key("libraries").value(build.libraries);
  json.endObject();
  writeHostJson(json, build.host);

  json.key("status").value(r.status);
  json.key("status_detail").value(r.status_detail);
  json.key("end_time_s").value(r.end_time_s);
  json.key("end_position_m").beginArray();
  for (int i = 0; i < 3; ++i) json.value(r.end_position[i]);
  json.endArray();
  json.key("takeoff_duration_s").value(r.takeoff_duration_s);
  json.key("planning_latency").beginObject();
  json.key("mode").value(r.planning_latency_mode);
  json.key("charged_s").value(r.planning_latency_charged_s);
  json.key("max_switch_m").value(r.planning_latency_max_switch_m);
  json.endObject();

  json.key("table3").beginObject();
  json.key("duration_s").value(r.table3.duration_s);
  json.key("flight_length_m").value(r.table3.flight_length_m);
  json.key("average_velocity_mps").value(r.table3.average_velocity_mps);
  json.key("mapped_volume_m3").value(r.table3.mapped_volume_m3);
  json.key("average_rate_of_mapping_m3ps").value(r.table3.average_rate_of_mapping_m3ps);
  json.key("mapping_efficiency_m3pm").value(r.table3.mapping_efficiency_m3pm);
  json.endObject();

  json.key("extras").beginObject();
  json.key("mapped_volume_unbounded_m3").value(r.mapped_volume_unbounded_m3);
  json.key("true_free_volume_m3").value(r.true_free_volume_m3);
  json.key("observable_volume_m3").value(r.observable_volume_m3);
  json.key("coverage").value(r.coverage);
  json.key("reference_time_s").value(r.reference_time_s);
  json.key("reference_time_reached").value(r.reference_time_reached);
  json.key("mapped_volume_at_reference_time_m3");
  if (r.reference_time_reached) {
    json.value(r.mapped_volume_at_reference_time_m3);
  } else {
    json.null();  // the episode ended earlier: there is no volume at that time
  }
  for (std::size_t k = 0; k < EpisodeRecord::kCoverageLevels.size(); ++k) {
    json.key(timeToCoverageKey(k));
    if (std::isnan(r.time_to_coverage_s[k])) {
      json.null();  // not reached before the episode ended
    } else {
      json.value(r.time_to_coverage_s[k]);
    }
  }
  json.key("tracking_error_rms_m").value(r.tracking_error_rms_m);
  json.key("tracking_error_max_m").value(r.tracking_error_max_m);
  json.key("control_effort_jerk_sq").value(r.control_effort_jerk_sq);
  json.key("control_effort_snap_sq").value(r.control_effort_snap_sq);
  json.key("cycles").value(r.cycles);
  json.key("recoveries").value(r.recoveries);
  json.key("collisions").value(r.collisions);
  json.key("frames").value(r.frames);
  json.key("candidates_evaluated").value(r.candidates_evaluated);
  json.key("map_lookups").value(r.map_lookups);
  json.key("map_hash").value(r.map_hash);
  json.key("peak_reference_speed_mps").value(r.peak_reference_speed_mps);
  json.key("peak_reference_acceleration_mps2").value(r.peak_reference_acceleration_mps2);
  json.key("speed_limit_violations").value(r.speed_limit_violations);
  json.key("acceleration_limit_violations").value(r.acceleration_limit_violations);
  json.key("planner_counters").beginObject();
  for (const CounterSummary& counter : r.planner_counters) {
    json.key(counter.name).beginObject();
    json.key("total").value(counter.total);
    json.key("mean").value(counter.mean);
    json.key("max").value(counter.max);
    json.endObject();
  }
  json.endObject();
  json.endObject();
  json.endObject();
  return json.str();
}

std::string timingJson(const EpisodeTiming& timing) {
  JsonWriter json;
  json.beginObject();
  json.key("schema").value("peacock-bench/timing/1");
  json.key("planning_cpu_ms");
  writeSummary(json, timing.planning_cpu_ms);
  json.key("wall_time_s").value(timing.wall_time_s);
  json.key("real_time_factor").value(timing.real_time_factor);
  json.endObject();
  return json.str();
}

}  // namespace peacock::metrics
