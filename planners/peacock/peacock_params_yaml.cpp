#include "planners/peacock/peacock_params_yaml.hpp"

#include <charconv>
#include <cmath>

namespace peacock::planners {
namespace {

// "key: value" lines; doubles in the shortest form that reads back to the same value.
class YamlLines {
 public:
  void add(const char* key, double value) {
    char text[64];
    const auto result = std::to_chars(text, text + sizeof text, value);
    line(key, std::isfinite(value) ? std::string(text, result.ptr) : std::string(".nan"));
  }
  void add(const char* key, int value) { line(key, std::to_string(value)); }
  void add(const char* key, unsigned value) { line(key, std::to_string(value)); }
  void add(const char* key, bool value) { line(key, value ? "true" : "false"); }
  void add(const char* key, const char* value) { line(key, value); }
  const std::string& text() const { return text_; }

 private:
  void line(const char* key, const std::string& value) {
    text_ += key;
    text_ += ": ";
    text_ += value;
    text_ += '\n';
  }
  std::string text_;
};

}  // namespace

std::string peacockParamsYaml(const PeacockParams& p) {
  YamlLines y;
  y.add("speed", p.speed);
  y.add("period", p.period);
  y.add("yaw_count", p.yaw_count);
  y.add("yaw_min_deg", p.yaw_min_deg);
  y.add("yaw_max_deg", p.yaw_max_deg);
  y.add("pitch_count", p.pitch_count);
  y.add("pitch_min_deg", p.pitch_min_deg);
  y.add("pitch_max_deg", p.pitch_max_deg);
  y.add("rest_start_period_factor", p.rest_start_period_factor);
  y.add("branch_count", p.branch_count);
  y.add("branch_min_deg", p.branch_min_deg);
  y.add("branch_max_deg", p.branch_max_deg);
  y.add("sample_spacing", p.sample_spacing);
  y.add("search_depth", p.search_depth);
  y.add("score_free", p.score_free);
  y.add("score_unknown", p.score_unknown);
  y.add("second_step_occupied", toString(p.second_step_occupied));
  y.add("safety_check", p.safety_check);
  y.add("safety_margin", p.safety_margin);
  y.add("safety_search_depth", p.safety_search_depth);
  y.add("unknown_first_step_blocks", p.unknown_first_step_blocks);
  y.add("unknown_in_safety_ball_blocks", p.unknown_in_safety_ball_blocks);
  y.add("flight_volume_check", p.flight_volume_check);
  y.add("acceleration_check", p.acceleration_check);
  y.add("stopping_path_check", p.stopping_path_check);
  y.add("anchor_at_reference", p.anchor_at_reference);
  y.add("replan_lead_time", p.replan_lead_time);
  y.add("recovery_yaw_step_deg", p.recovery_yaw_step_deg);
  y.add("recovery_stop_first", p.recovery_stop_first);
  y.add("recovery_toward_unknown", p.recovery_toward_unknown);
  y.add("recovery_probe_range", p.recovery_probe_range);
  y.add("recovery_yaw_duration", p.recovery_yaw_duration);
  y.add("recovery_brake_duration", p.recovery_brake_duration);
  y.add("max_consecutive_recoveries", p.max_consecutive_recoveries);
  return y.text();
}

}  // namespace peacock::planners
