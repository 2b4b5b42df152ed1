#pragma once

namespace peacock::env {

/// Which sensor a scenario maps with (scenario key `sensor`): the forward RGB-D camera of the
/// paper's Table 2, or a spinning LiDAR (env/sensors/lidar.hpp) as the paper ran MBP.
enum class SensorKind { camera, lidar };

inline const char* toString(SensorKind kind) {
  return kind == SensorKind::camera ? "camera" : "lidar";
}

}  // namespace peacock::env
