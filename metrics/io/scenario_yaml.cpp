#include "metrics/io/scenario_yaml.hpp"

#include <numbers>

#include "metrics/io/json_writer.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::metrics {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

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

}  // namespace

std::string scenarioYaml(const env::Scenario& s) {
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
  y.section("vehicle");
  y.add("radius", s.vehicle_radius);
  y.add("max_speed", s.max_speed);
  y.add("max_acceleration", s.max_acceleration);
  y.add("max_yaw_rate_deg", s.yaw.max_yaw_rate * kRadToDeg);
  y.add("mass", s.quadrotor.mass);
  y.add("inertia", s.quadrotor.inertia);
  y.add("gravity", s.quadrotor.gravity);
  y.add("min_thrust", s.quadrotor.min_thrust);
  y.add("max_thrust", s.quadrotor.max_thrust);
  y.add("max_torque", s.quadrotor.max_torque);
  y.add("motor_time_constant", s.quadrotor.motor_time_constant);
  y.add("physics_step", s.quadrotor.physics_step);
  y.end();
  y.section("controller");
  y.add("kx", s.controller.kx);
  y.add("kv", s.controller.kv);
  y.add("kR", s.controller.kR);
  y.add("kOmega", s.controller.kOmega);
  y.end();
  y.section("camera");
  y.add("width", s.camera.width);
  y.add("height", s.camera.height);
  y.add("hfov_deg", s.camera.hfov_deg);
  y.add("vfov_deg", s.camera.vfov_deg);
  y.add("min_range", s.camera.min_range);
  y.add("max_range", s.camera.max_range);
  y.add("rate_hz", s.camera.rate_hz);
  y.add("pixel_stride", s.camera.pixel_stride);
  y.add("noise_stddev", s.camera.noise_stddev);
  y.add("free_ray_margin", s.camera.free_ray_margin);
  y.add("mount_translation", s.camera.mount_translation);
  y.end();
  y.section("map");
  y.add("resolution", s.map.resolution);
  y.add("prob_hit", s.map.prob_hit);
  y.add("prob_miss", s.map.prob_miss);
  y.add("clamping_min", s.map.clamping_min);
  y.add("clamping_max", s.map.clamping_max);
  y.add("occupancy_threshold", s.map.occupancy_threshold);
  y.add("max_range", s.map.max_range);
  y.add("range_model", std::string(env::toString(s.map.range_model)));
  y.end();
  return y.text();
}

}  // namespace peacock::metrics
