#include "bench/sim/plan_snapshot.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::bench {
namespace {

constexpr const char* kMapFile = "snapshot.ot";

void appendVector(std::string& out, const Eigen::Vector3d& v) {
  out += '[';
  for (int i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    metrics::appendShortest(out, v(i));
  }
  out += ']';
}

void appendKey(std::string& out, const char* key, double value, const char* indent = "") {
  out += indent;
  out += key;
  out += ": ";
  metrics::appendShortest(out, value);
  out += '\n';
}

void appendKey(std::string& out, const char* key, const Eigen::Vector3d& value) {
  out += key;
  out += ": ";
  appendVector(out, value);
  out += '\n';
}

}  // namespace

void writePlanSnapshot(const std::filesystem::path& dir, const PlanSnapshot& snapshot) {
  std::filesystem::create_directories(dir);
  std::string yaml =
      "# One planning cycle's inputs (bench/sim/plan_snapshot.hpp). Numbers round-trip.\n";
  yaml += "source: \"";
  for (const char c : snapshot.source) {  // a YAML double-quoted scalar
    if (c == '\n') {
      yaml += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') yaml += '\\';
    yaml += c;
  }
  yaml += "\"\n";
  appendKey(yaml, "time_s", snapshot.time_s);
  appendKey(yaml, "position", snapshot.state.position);
  appendKey(yaml, "velocity", snapshot.state.velocity);
  appendKey(yaml, "yaw", snapshot.state.yaw);
  if (snapshot.has_reference) {
    appendKey(yaml, "reference_position", snapshot.reference.position);
    appendKey(yaml, "reference_velocity", snapshot.reference.velocity);
  }
  const env::MapParams& m = snapshot.map_params;
  yaml += "map:\n";
  appendKey(yaml, "resolution", m.resolution, "  ");
  appendKey(yaml, "prob_hit", m.prob_hit, "  ");
  appendKey(yaml, "prob_miss", m.prob_miss, "  ");
  appendKey(yaml, "clamping_min", m.clamping_min, "  ");
  appendKey(yaml, "clamping_max", m.clamping_max, "  ");
  appendKey(yaml, "occupancy_threshold", m.occupancy_threshold, "  ");
  appendKey(yaml, "max_range", m.max_range, "  ");
  yaml += std::string("  range_model: ") + env::toString(m.range_model) + "\n";
  yaml += std::string("map_file: ") + kMapFile + "\n";
  yaml += "map_hash: " + std::to_string(snapshot.map_hash) + "\n";
  // The map first: a reader that finds the YAML finds its map too.
  metrics::writeFileAtomically(dir / kMapFile, snapshot.map_serialized);
  metrics::writeFileAtomically(dir / "snapshot.yaml", yaml);
}

LoadedPlanSnapshot loadPlanSnapshot(const std::filesystem::path& yaml_file) {
  const std::string file = yaml_file.string();
  env::YamlFields root(env::loadYamlFile(file), file);
  PlanSnapshot s;
  root.read("source", s.source);
  root.require("time_s", s.time_s);
  root.require("position", s.state.position);
  root.require("velocity", s.state.velocity);
  root.require("yaw", s.state.yaw);
  s.state.rotation = Eigen::AngleAxisd(s.state.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.has_reference = root.has("reference_position");
  if (s.has_reference) {
    root.require("reference_position", s.reference.position);
    root.require("reference_velocity", s.reference.velocity);
  }
  {
    env::YamlFields map = root.child("map");
    map.require("resolution", s.map_params.resolution);
    map.require("prob_hit", s.map_params.prob_hit);
    map.require("prob_miss", s.map_params.prob_miss);
    map.require("clamping_min", s.map_params.clamping_min);
    map.require("clamping_max", s.map_params.clamping_max);
    map.require("occupancy_threshold", s.map_params.occupancy_threshold);
    map.require("max_range", s.map_params.max_range);
    std::string range_model = env::toString(s.map_params.range_model);
    map.read("range_model", range_model);  // absent in older snapshots: the default
    if (range_model == "depth") {
      s.map_params.range_model = env::RangeModel::depth;
    } else if (range_model != "euclidean") {
      map.fail("range_model", "expected euclidean or depth, got '" + range_model + "'");
    }
    map.finish();
  }
  std::string map_file;
  root.require("map_file", map_file);
  root.require("map_hash", s.map_hash);
  root.finish();
  if (!std::isfinite(s.time_s) || !s.state.position.allFinite() || !s.state.velocity.allFinite() ||
      !std::isfinite(s.state.yaw))
    root.fail("position", "expected finite time, position, velocity and yaw");

  const std::filesystem::path map_path = yaml_file.parent_path() / map_file;
  env::OccupancyMap map = env::OccupancyMap::readFull(map_path, s.map_params);
  if (map.hash() != s.map_hash) {
    root.fail("map_hash", "the map in " + map_path.string() + " has hash " +
                              std::to_string(map.hash()) + ", not the recorded " +
                              std::to_string(s.map_hash) + " (stale or corrupted)");
  }
  return {s, std::move(map)};
}

}  // namespace peacock::bench
