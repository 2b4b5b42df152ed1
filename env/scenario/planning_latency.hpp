#pragma once

#include <map>
#include <optional>
#include <string>

#include "env/core/yaml_fields.hpp"

namespace peacock::env {

/// How much simulated time a planning cycle costs (scenario key `planning_latency`, README
/// "Fair baselines"). While it runs the vehicle keeps flying its previous reference; the new
/// one takes over that much later, at its own time of that age (its t = 0 is the request).
enum class LatencyMode {
  none,      // planning is instantaneous: the clock stops while plan() runs (the default)
  measured,  // the cycle's thread CPU time: HOST-DEPENDENT, so results are not reproducible
  fixed,     // a set time per planner (fixed_s), reproducible on any host
};

const char* toString(LatencyMode mode);

struct PlanningLatency {
  LatencyMode mode = LatencyMode::none;
  // s per cycle with mode fixed: `all` for every planner, else by planner registry name
  // (a name absent from both is an input error when its episode starts).
  std::optional<double> all_s;
  std::map<std::string, double> by_planner_s;

  /// The fixed time for `planner`: all_s, else its entry; nullopt when neither is set.
  std::optional<double> fixedFor(const std::string& planner) const;
  /// The simulated seconds one cycle of `planner` that took cpu_s of thread CPU time costs
  /// (0 with none). Precondition: with fixed, fixedFor(planner) has a value.
  double chargedSeconds(const std::string& planner, double cpu_s) const;
};

/// Reads the `planning_latency` mapping: `mode` (none | measured | fixed) and, with fixed only,
/// `fixed_s`, a number of seconds for every planner or a mapping planner name -> seconds, each
/// in [0, 10]. Throws InputError naming the file, line and field.
PlanningLatency readPlanningLatency(YamlFields& fields);

}  // namespace peacock::env
