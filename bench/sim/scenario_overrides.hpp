#pragma once

#include <optional>
#include <string>
#include <vector>

#include "env/scenario/scenario.hpp"

namespace peacock::bench {

/// Values a suite (or `run`'s command line) sets over a scenario file's: the same for every
/// planner of a suite, so a comparison is fair by construction.
struct ScenarioOverrides {
  std::optional<double> time_limit_s;    // > 0
  std::optional<double> start_jitter_m;  // >= 0: start x, y uniform in +-this
  std::optional<double> yaw_jitter_deg;  // [0, 180]: start yaw uniform in +-this
  std::optional<double> camera_noise_m;  // >= 0: depth noise standard deviation

  /// Throws InputError naming the command-line option (--time-limit, --start-jitter,
  /// --yaw-jitter, --camera-noise) of a value out of range; file is "" for the command line.
  void validate(const std::string& file) const;
  void applyTo(env::Scenario& scenario) const;
  /// The `peacock-bench run` options that set these (--time-limit, --start-jitter,
  /// --yaw-jitter, --camera-noise), shortest round-trip numbers.
  std::vector<std::string> runArgs() const;
};

}  // namespace peacock::bench
