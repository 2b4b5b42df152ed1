#include "env/scenario/planning_latency.hpp"

#include <cmath>

namespace peacock::env {
namespace {

// s: a cycle longer than this is not a latency but a stalled planner.
constexpr double kMaxLatency = 10.0;

void checkSeconds(YamlFields& fields, const std::string& key, double seconds) {
  if (!(seconds >= 0.0 && seconds <= kMaxLatency)) {
    fields.fail(key, "expected seconds in [0, 10], got " + std::to_string(seconds));
  }
}

}  // namespace

const char* toString(LatencyMode mode) {
  switch (mode) {
    case LatencyMode::none:
      return "none";
    case LatencyMode::measured:
      return "measured";
    case LatencyMode::fixed:
      return "fixed";
  }
  return "?";
}

std::optional<double> PlanningLatency::fixedFor(const std::string& planner) const {
  if (all_s) return all_s;
  const auto it = by_planner_s.find(planner);
  if (it == by_planner_s.end()) return std::nullopt;
  return it->second;
}

double PlanningLatency::chargedSeconds(const std::string& planner, double cpu_s) const {
  switch (mode) {
    case LatencyMode::none:
      return 0.0;
    case LatencyMode::measured:
      return std::isfinite(cpu_s) && cpu_s > 0.0 ? cpu_s : 0.0;
    case LatencyMode::fixed:
      return fixedFor(planner).value_or(0.0);
  }
  return 0.0;
}

PlanningLatency readPlanningLatency(YamlFields& fields) {
  PlanningLatency latency;
  std::string mode = toString(latency.mode);
  fields.read("mode", mode);
  if (mode == "none") {
    latency.mode = LatencyMode::none;
  } else if (mode == "measured") {
    latency.mode = LatencyMode::measured;
  } else if (mode == "fixed") {
    latency.mode = LatencyMode::fixed;
  } else {
    fields.fail("mode", "expected none, measured or fixed, got '" + mode + "'");
  }
  if (fields.has("fixed_s") && latency.mode != LatencyMode::fixed) {
    fields.fail("fixed_s", "only read with mode fixed (mode is " + mode + ")");
  }
  if (latency.mode == LatencyMode::fixed) {
    if (!fields.has("fixed_s")) {
      fields.fail("fixed_s",
                  "mode fixed needs fixed_s: seconds for every planner, or a mapping from "
                  "planner names to seconds");
    }
    if (!fields.isMapping("fixed_s")) {
      double seconds = 0.0;
      fields.read("fixed_s", seconds);
      checkSeconds(fields, "fixed_s", seconds);
      latency.all_s = seconds;
    } else {
      YamlFields by_name = fields.child("fixed_s");
      for (const std::string& name : by_name.keys()) {
        double seconds = 0.0;
        by_name.read(name, seconds);
        checkSeconds(by_name, name, seconds);
        latency.by_planner_s[name] = seconds;
      }
      by_name.finish();
    }
  }
  fields.finish();
  return latency;
}

}  // namespace peacock::env
