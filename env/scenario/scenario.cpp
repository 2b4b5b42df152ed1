#include "env/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/core/yaml_fields.hpp"
#include "env/scenario/scenario_keys.hpp"
#include "env/trajectory/takeoff.hpp"

namespace peacock::env {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Aabb readBox(YamlFields fields) {
  Aabb box;
  fields.require("min", box.min);
  fields.require("max", box.max);
  fields.finish();
  if (!box.valid()) fields.fail("max", "expected max > min on every axis");
  return box;
}

std::filesystem::path resolvedPath(const std::filesystem::path& base, const std::string& text) {
  const std::filesystem::path path(text);
  return path.is_absolute() ? path : (base / path).lexically_normal();
}

// A struct-level validation error ("map.resolution: ...") re-raised at the YAML key it came
// from, so the user sees the file and line.
template <typename Validate>
void validateAt(YamlFields& section, const std::string& prefix, Validate&& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    std::string key = e.field();
    if (key.rfind(prefix + ".", 0) == 0) key = key.substr(prefix.size() + 1);
    section.fail(key, e.message());
  }
}

// Reads one section's keys (scenario_keys.hpp) into its struct; a key left out keeps the
// default. Degrees read the default back from radians, as the file would spell it.
struct KeyReader {
  YamlFields& fields;
  double degrees = 0.0;  // the last Degrees key as read, for its range message

  template <typename T>
  void operator()(const char* key, T& value, const char* /*doc*/) {
    fields.read(key, value);
  }
  void operator()(const char* key, Degrees member, const char* /*doc*/) {
    degrees = member.radians / kDegToRad;
    fields.read(key, degrees);
    member.radians = degrees * kDegToRad;
  }
  void operator()(const char* key, RangeModel& model, const char* /*doc*/) {
    std::string text = toString(model);
    fields.read(key, text);
    if (text == "euclidean") {
      model = RangeModel::euclidean;
    } else if (text == "depth") {
      model = RangeModel::depth;
    } else {
      fields.fail(key, "expected euclidean or depth, got '" + text + "'");
    }
  }
};

void readMap(YamlFields& fields, MapParams& map) {
  mapKeys(map, KeyReader{fields});
  fields.finish();
  validateAt(fields, "map", [&] { map.validate(); });
}

void readCamera(YamlFields& fields, DepthCameraParams& camera) {
  cameraKeys(camera, KeyReader{fields});
  fields.finish();
  validateAt(fields, "camera", [&] { camera.validate(); });
}

void readLidar(YamlFields& fields, LidarParams& lidar) {
  lidarKeys(lidar, KeyReader{fields});
  fields.finish();
  validateAt(fields, "lidar", [&] { lidar.validate(); });
}

void readVehicle(YamlFields& fields, Scenario& s) {
  KeyReader reader{fields};
  vehicleKeys(s, reader);
  const double max_yaw_rate_deg = reader.degrees;
  const QuadrotorParams& q = s.quadrotor;
  fields.finish();
  // Finite but absurd values are refused too (issue 27: max_speed 1e308 flew an episode).
  if (!(s.vehicle_radius > 0.0 && s.vehicle_radius <= limits::kMaxVehicleRadius))
    fields.fail("radius", "expected a number in (0, 10] m, got " + numberText(s.vehicle_radius));
  if (!(s.max_speed > 0.0 && s.max_speed <= limits::kMaxVehicleSpeed))
    fields.fail("max_speed", "expected a number in (0, 100] m/s, got " + numberText(s.max_speed));
  if (!(s.max_acceleration > 0.0 && s.max_acceleration <= limits::kMaxVehicleAcceleration))
    fields.fail("max_acceleration",
                "expected a number in (0, 100] m/s^2, got " + numberText(s.max_acceleration));
  if (!(s.yaw.max_yaw_rate > 0.0 && max_yaw_rate_deg <= limits::kMaxYawRateDeg))
    fields.fail("max_yaw_rate_deg",
                "expected a number in (0, 3600] deg/s, got " + numberText(max_yaw_rate_deg));
  validateAt(fields, "quadrotor", [&] {
    const std::vector<InputError> found = q.problems();
    if (!found.empty()) throw found.front();
  });
}

void readController(YamlFields& fields, Scenario& s) {
  ControllerGains& g = s.controller;
  controllerKeys(g, KeyReader{fields});
  fields.finish();
  validateAt(fields, "controller", [&] {
    const std::vector<InputError> gain_problems = g.problems();
    if (!gain_problems.empty()) throw gain_problems.front();
  });
}

// The RK4 stability check needs the vehicle and the controller together. It is blamed on the
// physics step when the file sets one, else on the gain (or motor lag) behind the fastest pole.
void checkStepStability(YamlFields& vehicle, YamlFields& controller, const Scenario& s) {
  const std::vector<InputError> found = problems(s.quadrotor, s.controller, vehicle.file());
  if (found.empty()) return;
  const std::string cause = vehicle.has("physics_step")
                                ? "quadrotor.physics_step"
                                : fastestPoleField(s.quadrotor, s.controller);
  const std::string key = cause.substr(cause.find('.') + 1);
  if (cause.starts_with("controller.")) controller.fail(key, found.front().message());
  vehicle.fail(key, found.front().message());
}

// Cells of the map and of the free-volume reference: bounded before anything is allocated.
void checkMapSize(YamlFields& root, YamlFields& map_fields, const Scenario& s) {
  const double cell = s.map.resolution;
  const Eigen::Vector3d size = s.map_bounds.size();
  if (cell > size.minCoeff()) {
    map_fields.fail("resolution",
                    "expected a cell no larger than the smallest extent of "
                    "map_bounds (" +
                        roundedText(size.minCoeff()) + " m), got " + roundedText(cell) + " m");
  }
  if (!s.flight_volume.empty()) {
    // The reachability flood runs on the box around the flight volume, at this cell.
    Aabb box = s.flight_volume.front();
    for (const Aabb& b : s.flight_volume) {
      box.min = box.min.cwiseMin(b.min);
      box.max = box.max.cwiseMax(b.max);
    }
    if (cell > box.size().minCoeff()) {
      map_fields.fail("resolution",
                      "expected a cell no larger than the smallest extent of the "
                      "flight volume (" +
                          roundedText(box.size().minCoeff()) + " m), got " + roundedText(cell) +
                          " m");
    }
  }
  const double cells = (size / cell).prod();
  if (!(cells <= limits::kMaxMapCells)) {
    map_fields.fail("resolution", "map_bounds (" + roundedText(size.x()) + " x " +
                                      roundedText(size.y()) + " x " + roundedText(size.z()) +
                                      " m) at this resolution hold " + roundedText(cells) +
                                      " cells, more than the limit of 2^30; use a coarser "
                                      "resolution or smaller map_bounds");
  }
  const double reach = limits::kOctomapHalfRangeCells * cell;
  if (s.map_bounds.min.cwiseAbs().maxCoeff() >= reach ||
      s.map_bounds.max.cwiseAbs().maxCoeff() >= reach) {
    root.fail("map_bounds", "expected coordinates within +-" + roundedText(reach) +
                                " m: OctoMap addresses 32768 cells of map.resolution (" +
                                roundedText(cell) + " m) on either side of the origin");
  }
}

}  // namespace

void checkEpisodeLength(const Scenario& s) {
  if (!(s.time_limit <= limits::kMaxTimeLimit)) {
    throw InputError(s.file, 0, "time_limit",
                     "expected at most 86400 s, got " + roundedText(s.time_limit) + " s");
  }
  const double steps = s.time_limit / s.quadrotor.physics_step;
  if (!(steps <= limits::kMaxPhysicsSteps)) {
    throw InputError(s.file, 0, "vehicle.physics_step",
                     "time_limit / physics_step = " + roundedText(steps) +
                         " steps, more than the limit of 1e8; use a larger step or a shorter "
                         "time limit");
  }
  VehicleState start;
  start.position = s.start_position;
  TakeoffParams takeoff;
  takeoff.altitude = s.takeoff_altitude;
  const double climb = Takeoff(start, takeoff).climb_duration();
  const double allowed = std::max(s.time_limit, limits::kMinTakeoffAllowance);
  if (climb > allowed) {
    throw InputError(s.file, 0, "takeoff_altitude",
                     "the take-off climb takes " + roundedText(climb) +
                         " s, longer than the time limit (" + roundedText(s.time_limit) +
                         " s) and than 30 s");
  }
}

bool Scenario::insideFlightVolume(const Eigen::Vector3d& p) const {
  return insideAny(flight_volume, p);
}

double Scenario::sensorRateHz() const {
  return sensor == SensorKind::lidar ? lidar.rate_hz : camera.rate_hz;
}

Scenario loadScenario(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (name.empty()) throw InputError("", 0, "", "expected a scenario file, got an empty path");
  const std::filesystem::path base = std::filesystem::absolute(file).parent_path();
  YamlFields root(loadYamlFile(name), name);
  Scenario s;
  s.file = name;
  root.read("name", s.name);

  std::string world;
  root.require("world", world);
  s.world_file = resolvedPath(base, world);
  std::vector<std::string> model_paths;
  root.read("model_paths", model_paths);
  for (const std::string& path : model_paths) s.model_paths.push_back(resolvedPath(base, path));

  if (!root.has("map_bounds")) root.fail("map_bounds", "required key is missing");
  s.map_bounds = readBox(root.child("map_bounds"));
  for (YamlFields box : root.children("flight_volume")) s.flight_volume.push_back(readBox(box));
  if (s.flight_volume.size() > static_cast<std::size_t>(limits::kMaxFlightVolumeBoxes))
    root.fail("flight_volume", "expected at most 1000 boxes, got " +
                                   std::to_string(s.flight_volume.size()) +
                                   " (every position check visits each box)");
  if (s.flight_volume.empty()) s.flight_volume.push_back(s.map_bounds);
  if (!root.has("goal_region")) root.fail("goal_region", "required key is missing");
  s.goal_region = readBox(root.child("goal_region"));

  if (!root.has("start")) root.fail("start", "required key is missing");
  YamlFields start = root.child("start");
  start.require("position", s.start_position);
  double yaw_deg = 0.0;
  start.read("yaw_deg", yaw_deg);
  start.read("jitter_position", s.start_jitter_position);
  double jitter_yaw_deg = 0.0;
  start.read("jitter_yaw_deg", jitter_yaw_deg);
  start.finish();
  s.start_yaw = yaw_deg * kDegToRad;
  s.start_jitter_yaw = jitter_yaw_deg * kDegToRad;
  if (!(s.start_jitter_position >= 0.0) || !std::isfinite(s.start_jitter_position))
    start.fail("jitter_position", "expected a finite number >= 0 (m)");
  if (!(jitter_yaw_deg >= 0.0 && jitter_yaw_deg <= 180.0))
    start.fail("jitter_yaw_deg", "expected an angle in [0, 180] degrees");

  root.read("takeoff_altitude", s.takeoff_altitude);
  root.read("time_limit", s.time_limit);
  root.read("reference_time", s.reference_time);
  if (!(s.takeoff_altitude > 0.0)) root.fail("takeoff_altitude", "expected a number > 0");
  if (!(s.takeoff_altitude <= s.map_bounds.max.z()))
    root.fail("takeoff_altitude", "expected at most the top of map_bounds (" +
                                      numberText(s.map_bounds.max.z()) + " m), got " +
                                      numberText(s.takeoff_altitude) + " m");
  if (!(s.time_limit > 0.0)) root.fail("time_limit", "expected a number > 0");
  if (!(s.reference_time >= 0.0 && s.reference_time <= limits::kMaxTimeLimit))
    root.fail("reference_time",
              "expected a number in [0, 86400] s, got " + numberText(s.reference_time));

  YamlFields latency = root.child("planning_latency");
  s.planning_latency = readPlanningLatency(latency);
  YamlFields vehicle = root.child("vehicle");
  readVehicle(vehicle, s);
  YamlFields controller = root.child("controller");
  readController(controller, s);
  checkStepStability(vehicle, controller, s);
  std::string sensor = toString(s.sensor);
  root.read("sensor", sensor);
  if (sensor == "camera") {
    s.sensor = SensorKind::camera;
  } else if (sensor == "lidar") {
    s.sensor = SensorKind::lidar;
  } else {
    root.fail("sensor", "expected camera or lidar, got '" + sensor + "'");
  }
  YamlFields camera = root.child("camera");
  readCamera(camera, s.camera);
  YamlFields lidar = root.child("lidar");
  readLidar(lidar, s.lidar);
  YamlFields map = root.child("map");
  readMap(map, s.map);
  checkMapSize(root, map, s);
  root.finish();
  if (s.sensor == SensorKind::lidar && s.map.range_model != RangeModel::euclidean) {
    root.fail("sensor", "a lidar has no optical axis: it needs map.range_model euclidean");
  }
  try {
    checkEpisodeLength(s);
  } catch (const InputError& e) {
    if (e.field().starts_with("vehicle.")) vehicle.fail(e.field().substr(8), e.message());
    root.fail(e.field(), e.message());
  }

  const Eigen::Vector3d hover(s.start_position.x(), s.start_position.y(), s.takeoff_altitude);
  if (!s.insideFlightVolume(hover)) {
    // Blame the start when no box of the flight volume lies above it at any height.
    const bool above_a_box =
        std::any_of(s.flight_volume.begin(), s.flight_volume.end(), [&](const Aabb& box) {
          return hover.x() >= box.min.x() && hover.x() <= box.max.x() && hover.y() >= box.min.y() &&
                 hover.y() <= box.max.y();
        });
    if (!above_a_box)
      start.fail("position",
                 "the start (x, y) lies outside every flight_volume box, so the "
                 "take-off hover point cannot be inside it");
    root.fail("takeoff_altitude", "the take-off hover point is outside the flight volume");
  }
  return s;
}

}  // namespace peacock::env
