#include "bench/sim/scenario_overrides.hpp"

#include <cmath>
#include <numbers>

#include "env/core/input_error.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::bench {
void ScenarioOverrides::validate(const std::string& file) const {
  if (time_limit_s && !(std::isfinite(*time_limit_s) && *time_limit_s > 0.0))
    throw env::InputError(file, 0, "--time-limit", "expected a finite number > 0 (s)");
  if (start_jitter_m && !(std::isfinite(*start_jitter_m) && *start_jitter_m >= 0.0))
    throw env::InputError(file, 0, "--start-jitter", "expected a finite distance >= 0 m");
  if (yaw_jitter_deg && !(*yaw_jitter_deg >= 0.0 && *yaw_jitter_deg <= 180.0))
    throw env::InputError(file, 0, "--yaw-jitter", "expected an angle in [0, 180] degrees");
  if (camera_noise_m && !(std::isfinite(*camera_noise_m) && *camera_noise_m >= 0.0))
    throw env::InputError(file, 0, "--camera-noise", "expected a finite standard deviation >= 0 m");
}

void ScenarioOverrides::applyTo(env::Scenario& s) const {
  if (time_limit_s) s.time_limit = *time_limit_s;
  if (start_jitter_m) s.start_jitter_position = *start_jitter_m;
  if (yaw_jitter_deg) s.start_jitter_yaw = *yaw_jitter_deg * std::numbers::pi / 180.0;
  if (camera_noise_m) s.camera.noise_stddev = *camera_noise_m;
}

std::vector<std::string> ScenarioOverrides::runArgs() const {
  std::vector<std::string> args;
  if (time_limit_s) args.insert(args.end(), {"--time-limit", metrics::shortestText(*time_limit_s)});
  if (start_jitter_m)
    args.insert(args.end(), {"--start-jitter", metrics::shortestText(*start_jitter_m)});
  if (yaw_jitter_deg)
    args.insert(args.end(), {"--yaw-jitter", metrics::shortestText(*yaw_jitter_deg)});
  if (camera_noise_m)
    args.insert(args.end(), {"--camera-noise", metrics::shortestText(*camera_noise_m)});
  return args;
}

}  // namespace peacock::bench
