#include "metrics/io/scenario_yaml.hpp"

#include <numbers>

#include "env/scenario/scenario_keys.hpp"
#include "metrics/io/json_writer.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::metrics {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// Block YAML with two-space nesting; numbers shortest round-trip, strings JSON-quoted (valid
// YAML flow scalars).
class YamlText {
 public:
  void section(const char* key) {
    indent();
    text_ += key;
    text_ += ":\n";
    depth_ += 1;
  }
  void end() { depth_ -= 1; }
  void add(const char* key, double v) {
    std::string number;
    appendShortest(number, v);
    line(key, number);
  }
  void add(const char* key, int v) { line(key, std::to_string(v)); }
  void add(const char* key, unsigned v) { line(key, std::to_string(v)); }
  void add(const char* key, const std::string& v) { line(key, jsonQuoted(v)); }
  void add(const char* key, const Eigen::Vector3d& v) { line(key, vector(v)); }
  void box(const char* key, const env::Aabb& b) {
    line(key, "{min: " + vector(b.min) + ", max: " + vector(b.max) + "}");
  }
  void raw(const char* key, const std::string& v) { line(key, v); }
  const std::string& text() const { return text_; }

  static std::string vector(const Eigen::Vector3d& v) {
    std::string out = "[";
    for (int i = 0; i < 3; ++i) {
      if (i > 0) out += ", ";
      appendShortest(out, v[i]);
    }
    return out + "]";
  }

 private:
  void indent() { text_.append(2 * static_cast<std::size_t>(depth_), ' '); }
  void line(const char* key, const std::string& value) {
    indent();
    text_ += key;
    text_ += ": ";
    text_ += value;
    text_ += '\n';
  }
  std::string text_;
  int depth_ = 0;
};

// Writes one section's keys (env/scenario/scenario_keys.hpp), the list the reader reads.
struct KeyWriter {
  YamlText& y;
  template <typename T>
  void operator()(const char* key, const T& value, const char* /*doc*/) {
    y.add(key, value);
  }
  void operator()(const char* key, env::Degrees member, const char* /*doc*/) {
    y.add(key, member.radians / kDegToRad);
  }
  void operator()(const char* key, env::RangeModel model, const char* /*doc*/) {
    y.add(key, std::string(env::toString(model)));
  }
};

template <typename Keys>
void section(YamlText& y, const char* name, Keys&& keys) {
  y.section(name);
  keys(KeyWriter{y});
  y.end();
}

}  // namespace

std::string scenarioYaml(const env::Scenario& resolved) {
  env::Scenario s = resolved;  // the key lists take their struct by reference
  YamlText y;
  y.add("name", s.name);
  y.add("world", s.world_file.string());
  std::string paths = "[";
  for (const auto& path : s.model_paths)
    paths += (paths.size() > 1 ? ", " : "") + jsonQuoted(path.string());
  y.raw("model_paths", paths + "]");
  y.box("map_bounds", s.map_bounds);
  std::string volume = "[";
  for (const env::Aabb& b : s.flight_volume)
    volume += std::string(volume.size() > 1 ? ", " : "") + "{min: " + YamlText::vector(b.min) +
              ", max: " + YamlText::vector(b.max) + "}";
  y.raw("flight_volume", volume + "]");
  y.box("goal_region", s.goal_region);
  y.section("start");
  y.add("position", s.start_position);
  y.add("yaw_deg", s.start_yaw * kRadToDeg);
  y.add("jitter_position", s.start_jitter_position);
  y.add("jitter_yaw_deg", s.start_jitter_yaw * kRadToDeg);
  y.end();
  y.add("takeoff_altitude", s.takeoff_altitude);
  y.add("time_limit", s.time_limit);
  y.add("reference_time", s.reference_time);
  y.section("planning_latency");
  y.add("mode", std::string(env::toString(s.planning_latency.mode)));
  if (s.planning_latency.all_s) {
    y.add("fixed_s", *s.planning_latency.all_s);
  } else if (!s.planning_latency.by_planner_s.empty()) {
    y.section("fixed_s");
    for (const auto& [name, seconds] : s.planning_latency.by_planner_s)
      y.add(name.c_str(), seconds);
    y.end();
  }
  y.end();
  section(y, "vehicle", [&](auto&& key) { env::vehicleKeys(s, key); });
  section(y, "controller", [&](auto&& key) { env::controllerKeys(s.controller, key); });
  y.add("sensor", std::string(env::toString(s.sensor)));
  section(y, "camera", [&](auto&& key) { env::cameraKeys(s.camera, key); });
  section(y, "lidar", [&](auto&& key) { env::lidarKeys(s.lidar, key); });
  section(y, "map", [&](auto&& key) { env::mapKeys(s.map, key); });
  return y.text();
}

}  // namespace peacock::metrics
