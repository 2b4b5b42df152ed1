#include "env/scenario/scenario_key_table.hpp"

#include <Eigen/Core>

#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"
#include "env/scenario/scenario_keys.hpp"

namespace peacock::env {
namespace {

constexpr double kRadToDeg = 180.0 / 3.141592653589793;

// One row per key: "| `section.key` | default | meaning |".
struct KeyRows {
  std::string section;
  std::string* out;

  void row(const char* key, const std::string& value, const char* doc) const {
    *out += "| `" + section + "." + key + "` | " + value + " | " + doc + " |\n";
  }
  void operator()(const char* key, double value, const char* doc) const {
    row(key, numberText(value), doc);
  }
  void operator()(const char* key, int value, const char* doc) const {
    row(key, numberText(value), doc);
  }
  void operator()(const char* key, const Eigen::Vector3d& v, const char* doc) const {
    row(key, "[" + numberText(v.x()) + ", " + numberText(v.y()) + ", " + numberText(v.z()) + "]",
        doc);
  }
  void operator()(const char* key, Degrees angle, const char* doc) const {
    row(key, numberText(angle.radians * kRadToDeg), doc);
  }
  void operator()(const char* key, RangeModel model, const char* doc) const {
    row(key, toString(model), doc);
  }
};

}  // namespace

std::string scenarioKeyTable() {
  Scenario s;  // the defaults: what a key left out of the file holds
  std::string out = "| key | default | meaning |\n|---|---|---|\n";
  vehicleKeys(s, KeyRows{"vehicle", &out});
  controllerKeys(s.controller, KeyRows{"controller", &out});
  cameraKeys(s.camera, KeyRows{"camera", &out});
  lidarKeys(s.lidar, KeyRows{"lidar", &out});
  mapKeys(s.map, KeyRows{"map", &out});
  return out;
}

}  // namespace peacock::env
