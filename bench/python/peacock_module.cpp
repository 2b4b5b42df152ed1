// The peacock_bench._peacock extension: scenarios, stepped episodes and their observations,
// and episodes flown by a planner (a registered C++ one or a Python object). The Python
// package beside it (bench/python/peacock_bench/) adds the Gymnasium-shaped environment.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/python/python_planner.hpp"
#include "bench/sim/episode_files.hpp"
#include "bench/sim/episode_session.hpp"
#include "bench/sim/map_queries.hpp"
#include "bench/sim/planner_context.hpp"
#include "bench/sim/scenario_overrides.hpp"
#include "env/core/input_error.hpp"
#include "env/core/libm_probe.hpp"
#include "env/core/yaml_fields.hpp"
#include "env/trajectory/waypoint_path.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_json.hpp"
#include "metrics/io/scenario_yaml.hpp"
#include "planners/planner_registry.hpp"

namespace py = pybind11;

namespace peacock::bench {
namespace {

using World = std::shared_ptr<const SimulatedWorld>;

// A scenario file with the overrides `peacock-bench run` takes (--time-limit, --start-jitter,
// --yaw-jitter, --camera-noise), by their long names without dashes.
World loadWorld(const std::string& file, const py::dict& overrides,
                const std::vector<std::string>& model_paths) {
  ScenarioOverrides o;
  for (const auto& [key_handle, value] : overrides) {
    const auto key = key_handle.cast<std::string>();
    const auto number = value.cast<double>();
    if (key == "time_limit") {
      o.time_limit_s = number;
    } else if (key == "start_jitter") {
      o.start_jitter_m = number;
    } else if (key == "yaw_jitter") {
      o.yaw_jitter_deg = number;
    } else if (key == "camera_noise") {
      o.camera_noise_m = number;
    } else {
      throw env::InputError("", 0, key,
                            "unknown override (expected time_limit, start_jitter, yaw_jitter "
                            "or camera_noise)");
    }
  }
  o.validate("");
  env::Scenario scenario = env::loadScenario(file);
  for (const std::string& path : model_paths) scenario.model_paths.emplace_back(path);
  o.applyTo(scenario);
  return std::make_shared<const SimulatedWorld>(loadSimulatedWorld(scenario));
}

env::VehicleMode modeNamed(const std::string& mode) {
  if (mode == "kinematic") return env::VehicleMode::kinematic;
  if (mode == "dynamic") return env::VehicleMode::dynamic;
  throw env::InputError("", 0, "mode", "expected kinematic or dynamic, got '" + mode + "'");
}

py::dict table3Dict(const metrics::Table3Metrics& t) {
  py::dict d;
  d["duration_s"] = t.duration_s;
  d["flight_length_m"] = t.flight_length_m;
  d["average_velocity_mps"] = t.average_velocity_mps;
  d["mapped_volume_m3"] = t.mapped_volume_m3;
  d["average_rate_of_mapping_m3ps"] = t.average_rate_of_mapping_m3ps;
  d["mapping_efficiency_m3pm"] = t.mapping_efficiency_m3pm;
  return d;
}

// (N, 3) doubles viewed without a copy; `owner` keeps the storage alive.
py::array_t<double> pointsView(const std::vector<Eigen::Vector3d>& points, py::handle owner) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
  return py::array_t<double>({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}},
                             points.empty() ? nullptr : points.front().data(), owner);
}

// (N, 3) doubles, copied (for points computed on request).
py::array_t<double> pointsArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (py::ssize_t k = 0; k < 3; ++k)
      out(static_cast<py::ssize_t>(i), k) = points[i][static_cast<Eigen::Index>(k)];
  return a;
}

std::vector<Eigen::Vector3d> pointsOf(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument("expected an (N, 3) array of points");
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    points[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2)};
  return points;
}

py::array_t<std::int8_t> occupancy(
    const env::OccupancyMap& map,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& points) {
  const std::vector<Eigen::Vector3d> p = pointsOf(points);
  py::array_t<std::int8_t> states(static_cast<py::ssize_t>(p.size()));
  auto out = states.mutable_unchecked<1>();
  for (std::size_t i = 0; i < p.size(); ++i)
    out(static_cast<py::ssize_t>(i)) = static_cast<std::int8_t>(map.state(p[i]));
  return states;
}

py::dict counts(const env::OccupancyMap& map, const Eigen::Vector3d& min,
                const Eigen::Vector3d& max) {
  const CellCounts c = countCells(map, {min, max});
  py::dict d;
  d["unknown"] = c.unknown;
  d["free"] = c.free;
  d["occupied"] = c.occupied;
  return d;
}

// What the CLI's `run` adds after the flight: the resolved scenario and planner parameters.
void recordResolved(EpisodeOutput& output, const SimulatedWorld& world,
                    const std::string& planner_params) {
  output.record.planner_resolved_params = planner_params;
  output.record.scenario_resolved = metrics::scenarioYaml(world.scenario);
}

// A stepped episode: the world it flies in and the session over it.
class Episode {
 public:
  Episode(World world, const std::string& mode, std::uint64_t seed, const std::string& name)
      : world_(std::move(world)), session_(*world_, optionsFor(mode, seed), name) {}

  static EpisodeOptions optionsFor(const std::string& mode, std::uint64_t seed) {
    EpisodeOptions options;
    options.mode = modeNamed(mode);
    options.seed = seed;
    return options;
  }

  // Take-off, then the frame at t = 0; the caller is the planner and plans with the
  // scenario's limits.
  void reset(std::optional<std::uint64_t> seed) {
    session_.reset(seed);
    if (session_.running())
      session_.start({world_->scenario.max_speed, world_->scenario.max_acceleration});
  }

  void stepWaypoints(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                     double speed, double replan_after) {
    std::vector<Eigen::Vector3d> points{session_.state().position};
    for (const Eigen::Vector3d& p : pointsOf(a))
      if ((p - points.back()).norm() > 1e-6) points.push_back(p);
    if (points.size() < 2) throw std::invalid_argument("step_waypoints: no waypoint to fly to");
    session_.followTrajectory(env::waypointTrajectory(points, speed), replan_after);
  }

  void stepSegments(const std::vector<std::pair<double, Eigen::Matrix<double, 3, 8>>>& segments,
                    double replan_after) {
    std::vector<env::PolynomialSegment> pieces;
    for (const auto& [duration, coefficients] : segments) {
      env::PolynomialSegment segment;
      segment.duration = duration;
      segment.coefficients = coefficients;
      pieces.push_back(segment);
    }
    session_.followTrajectory(env::Trajectory(std::move(pieces)), replan_after);
  }

  py::array_t<float> depthImage(py::handle self) const {
    const env::DepthFrame& f = session_.lastFrame();
    return py::array_t<float>(
        {static_cast<py::ssize_t>(f.height), static_cast<py::ssize_t>(f.width)},
        f.depth.empty() ? nullptr : f.depth.data(), self);
  }

  std::string recordJson() const {
    return metrics::episodeJson(session_.recordSoFar(), metrics::currentBuildInfo());
  }

  // Ends the episode: its episode.json text; with out_dir, every file `run` writes.
  std::string finish(const std::string& out_dir) {
    EpisodeOutput output = session_.finish();
    recordResolved(output, *world_, "{}");
    if (!out_dir.empty()) writeEpisodeFiles(out_dir, output);
    return metrics::episodeJson(output.record, metrics::currentBuildInfo());
  }

  const SimulatedWorld& world() const { return *world_; }
  EpisodeSession& session() { return session_; }

 private:
  World world_;
  EpisodeSession session_;
};

// One whole episode flown by `planner`: a registered planner's name (params a YAML mapping of
// its parameters, as --planner-params-yaml) or a Python object (docs/python.md "Python
// planners"). Returns the episode.json text; with out_dir, writes every file `run` writes.
std::string runEpisodeWith(const World& world, const py::object& planner,
                           const std::string& params_yaml, const std::string& mode,
                           std::uint64_t seed, const std::string& out_dir,
                           const std::string& name) {
  EpisodeOptions options = Episode::optionsFor(mode, seed);
  std::unique_ptr<planners::Planner> flown;
  std::string resolved = "{}";
  if (py::isinstance<py::str>(planner)) {
    // As `run` reads --planner-params-yaml, so that the record's parameter text is the CLI's.
    YAML::Node node;
    if (params_yaml != "{}") node = YAML::Load(params_yaml);
    env::YamlFields params(node, "params");
    flown = planners::createPlanner(planner.cast<std::string>(), params);
    {  // as `run` does: parameters that do not fit the scenario fail before the flight
      env::YamlFields probe_params(node, "params");
      checkPlannerSetup(*planners::createPlanner(planner.cast<std::string>(), probe_params),
                        world->scenario, "params");
    }
    resolved = params.resolvedYaml();
    options.planner_params_yaml = node ? YAML::Dump(node) : "{}";
  } else {
    const std::string label =
        name.empty() ? py::str(planner.attr("__class__").attr("__name__")).cast<std::string>()
                     : name;
    flown = std::make_unique<PythonPlanner>(planner, label);
    options.planner_params_yaml = params_yaml;
  }
  if (!out_dir.empty()) checkEpisodeFolder(out_dir, "out");
  EpisodeOutput output = runEpisode(*world, *flown, options);
  recordResolved(output, *world, resolved);
  if (!out_dir.empty()) writeEpisodeFiles(out_dir, output);
  return metrics::episodeJson(output.record, metrics::currentBuildInfo());
}

}  // namespace
}  // namespace peacock::bench

PYBIND11_MODULE(_peacock, m) {
  using namespace peacock;
  using namespace peacock::bench;
  m.doc() = "peacock-bench's episode core (docs/python.md)";
  py::register_exception<env::InputError>(m, "InputError", PyExc_ValueError);

  py::class_<SimulatedWorld, std::shared_ptr<SimulatedWorld>>(m, "World")
      .def_property_readonly("name", [](const SimulatedWorld& w) { return w.scenario.name; })
      .def_property_readonly("file", [](const SimulatedWorld& w) { return w.scenario.file; })
      .def_property_readonly("time_limit",
                             [](const SimulatedWorld& w) { return w.scenario.time_limit; })
      .def_property_readonly("max_speed",
                             [](const SimulatedWorld& w) { return w.scenario.max_speed; })
      .def_property_readonly("max_acceleration",
                             [](const SimulatedWorld& w) { return w.scenario.max_acceleration; })
      .def_property_readonly("map_bounds",
                             [](const SimulatedWorld& w) {
                               return py::make_tuple(Eigen::Vector3d(w.scenario.map_bounds.min),
                                                     Eigen::Vector3d(w.scenario.map_bounds.max));
                             })
      .def_property_readonly("observable_volume_m3",
                             [](const SimulatedWorld& w) { return w.observable_volume_m3; });

  m.def(
      "load_world",
      [](const std::string& file, const py::dict& overrides,
         const std::vector<std::string>& model_paths) {
        return std::const_pointer_cast<SimulatedWorld>(loadWorld(file, overrides, model_paths));
      },
      py::arg("scenario"), py::arg("overrides") = py::dict(),
      py::arg("model_paths") = std::vector<std::string>{},
      "Loads a scenario and its world; overrides as `peacock-bench run`'s options.");

  py::class_<env::OccupancyMap>(m, "Map")
      .def_property_readonly("resolution",
                             [](const env::OccupancyMap& map) { return map.params().resolution; })
      .def("occupancy", &occupancy, py::arg("points"),
           "States of the cells holding the points, (N, 3): 0 unknown, 1 free, 2 occupied.")
      .def("count_cells", &counts, py::arg("min"), py::arg("max"),
           "Cells at map resolution with centres in the box, by state.")
      .def(
          "frontier_cells",
          [](const env::OccupancyMap& map, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
             const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& flight_volume) {
            std::vector<env::Aabb> boxes;
            for (const auto& [lo, hi] : flight_volume) boxes.push_back({lo, hi});
            if (boxes.empty()) boxes.push_back({min, max});
            return pointsArray(frontierCells(map, {min, max}, boxes));
          },
          py::arg("min"), py::arg("max"),
          py::arg("flight_volume") = std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{},
          "Frontier cell centres (free, next to unknown) in the box, as the frontier planner's.");

  py::class_<Episode>(m, "Episode")
      .def(py::init([](const std::shared_ptr<SimulatedWorld>& world, const std::string& mode,
                       std::uint64_t seed, const std::string& name) {
             return std::make_unique<Episode>(world, mode, seed, name);
           }),
           py::arg("world"), py::arg("mode") = "kinematic", py::arg("seed") = 0,
           py::arg("planner_name") = "python")
      .def("reset", &Episode::reset, py::arg("seed") = py::none(),
           "Take-off (maps, not counted), then the frame at t = 0.")
      .def("step_waypoints", &Episode::stepWaypoints, py::arg("waypoints"), py::arg("speed"),
           py::arg("replan_after") = 1.0,
           "Flies min-snap legs from the vehicle through the (N, 3) waypoints for replan_after s.")
      .def("step_segments", &Episode::stepSegments, py::arg("segments"),
           py::arg("replan_after") = 1.0,
           "Flies [(duration, 3x8 coefficients), ...] (t = 0 is now) for replan_after s.")
      .def_property_readonly("running", [](Episode& e) { return e.session().running(); })
      .def_property_readonly("status", [](Episode& e) { return e.session().status(); })
      .def_property_readonly("status_detail", [](Episode& e) { return e.session().statusDetail(); })
      .def_property_readonly("time", [](Episode& e) { return e.session().time(); })
      .def_property_readonly("cycles", [](Episode& e) { return e.session().cycles(); })
      .def_property_readonly(
          "position", [](Episode& e) { return Eigen::Vector3d(e.session().state().position); })
      .def_property_readonly(
          "velocity", [](Episode& e) { return Eigen::Vector3d(e.session().state().velocity); })
      .def_property_readonly("yaw", [](Episode& e) { return e.session().state().yaw; })
      .def_property_readonly(
          "map", [](Episode& e) -> const env::OccupancyMap& { return e.session().map(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("mapped_volume_m3",
                             [](Episode& e) { return e.session().map().trackedKnownVolume(); })
      .def(
          "depth_image", [](py::object self) { return self.cast<Episode&>().depthImage(self); },
          "The last depth frame, (rows, cols) float32 metres, NaN without a hit; a view that "
          "the next step overwrites (copy it to keep it).")
      .def(
          "scan_hits",
          [](py::object self) {
            return pointsView(self.cast<Episode&>().session().lastFrame().scan.hits, self);
          },
          "The last frame's hit points, (N, 3) world frame; a view the next step overwrites.")
      .def(
          "table3", [](Episode& e) { return table3Dict(e.session().recordSoFar().table3); },
          "The Table 3 row so far.")
      .def("record_json", &Episode::recordJson, "episode.json's text as if it ended now.")
      .def("finish", &Episode::finish, py::arg("out_dir") = "",
           "Ends the episode: episode.json's text; writes run's files into out_dir if given.");

  m.def("run_episode", &runEpisodeWith, py::arg("world"), py::arg("planner"),
        py::arg("params") = "{}", py::arg("mode") = "kinematic", py::arg("seed") = 0,
        py::arg("out_dir") = "", py::arg("name") = "",
        "One episode flown by a registered planner (its name) or a Python planner object; "
        "returns episode.json's text.");
  m.def("planner_names", &planners::plannerNames);
  m.def("libm_is_pinned", &env::libmIsPinned,
        "whether OctoMap, FCL and OMPL in this process compute sin, exp, ... with the pinned "
        "libm (python3 started with LD_PRELOAD=build/python/libpeacock_pinned_libm.so)");
}
