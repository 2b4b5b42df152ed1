#include "bench/python/python_planner.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <utility>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/trajectory/waypoint_path.hpp"

namespace py = pybind11;

namespace peacock::bench {
namespace {

py::tuple box(const env::Aabb& b) {
  return py::make_tuple(Eigen::Vector3d(b.min), Eigen::Vector3d(b.max));
}

py::dict contextDict(const planners::PlannerContext& c) {
  py::dict d;
  d["map_bounds"] = box(c.map_bounds);
  py::list flight_volume;
  for (const env::Aabb& b : c.flight_volume) flight_volume.append(box(b));
  d["flight_volume"] = flight_volume;
  d["goal_region"] = box(c.goal_region);
  d["vehicle_radius"] = c.vehicle_radius;
  d["max_speed"] = c.max_speed;
  d["max_acceleration"] = c.max_acceleration;
  d["map_resolution"] = c.map_resolution;
  d["max_yaw_rate"] = c.max_yaw_rate;
  d["sensor"] = env::toString(c.sensor);
  d["seed"] = c.seed;
  return d;
}

planners::PlanStatus statusNamed(const std::string& name) {
  for (const auto status : {planners::PlanStatus::ok, planners::PlanStatus::recovery,
                            planners::PlanStatus::no_informative_move,
                            planners::PlanStatus::no_feasible_move, planners::PlanStatus::failed})
    if (name == planners::toString(status)) return status;
  throw std::invalid_argument("plan() returned the unknown status '" + name +
                              "' (expected ok, recovery, no_informative_move, "
                              "no_feasible_move or failed)");
}

}  // namespace

std::string pythonTraceback(py::error_already_set& error) {
  try {
    const py::module_ traceback = py::module_::import("traceback");
    const py::list lines =
        traceback.attr("format_exception")(error.type(), error.value(), error.trace());
    std::string text;
    for (const py::handle line : lines) text += line.cast<std::string>();
    return text;
  } catch (const py::error_already_set&) {
    return error.what();  // the traceback module itself failed: the exception's text
  }
}

PythonPlanner::PythonPlanner(py::object planner, std::string name)
    : planner_(std::move(planner)), name_(std::move(name)) {}

void PythonPlanner::setup(const planners::PlannerContext& context) {
  context_ = context;
  planner_.attr("setup")(contextDict(context));
  limits_ = {context.max_speed, context.max_acceleration};
  if (py::hasattr(planner_, "effective_limits")) {
    const auto [speed, acceleration] =
        planner_.attr("effective_limits")().cast<std::pair<double, double>>();
    limits_ = {speed, acceleration};
  }
  // The harness's rule: a planner may plan slower than the scenario's vehicle, never faster.
  if (!(limits_.max_speed <= context.max_speed))
    throw env::InputError("", 0, "effective_limits",
                          "Python planner '" + name_ + "' plans with max_speed " +
                              std::to_string(limits_.max_speed) + " m/s, above the scenario's " +
                              std::to_string(context.max_speed));
  if (!(limits_.max_acceleration <= context.max_acceleration))
    throw env::InputError("", 0, "effective_limits",
                          "Python planner '" + name_ + "' plans with max_acceleration " +
                              std::to_string(limits_.max_acceleration) +
                              " m/s^2, above the scenario's " +
                              std::to_string(context.max_acceleration));
}

planners::PlanResult PythonPlanner::plan(const planners::PlanRequest& request) {
  py::dict r;
  r["position"] = Eigen::Vector3d(request.state.position);
  r["velocity"] = Eigen::Vector3d(request.state.velocity);
  r["yaw"] = request.state.yaw;
  r["time"] = request.sim_time;
  r["reference_position"] =
      request.reference ? py::cast(Eigen::Vector3d(request.reference->position)) : py::none();
  // Valid during this call only: the map changes as soon as the vehicle flies on.
  r["map"] = py::cast(&request.map, py::return_value_policy::reference);
  try {
    return translate(planner_.attr("plan")(r), request);
  } catch (py::error_already_set& error) {
    planners::PlanResult failed;
    failed.message = "Python exception in " + name_ + ".plan():\n" + pythonTraceback(error);
    return failed;
  } catch (const std::exception& error) {  // a return value of the wrong shape
    planners::PlanResult failed;
    failed.message = "Python planner " + name_ + ": " + error.what();
    return failed;
  }
}

planners::PlanResult PythonPlanner::translate(const py::handle& returned,
                                              const planners::PlanRequest& request) const {
  py::dict d;
  if (py::isinstance<py::tuple>(returned)) {
    const py::tuple pair = returned.cast<py::tuple>();
    if (pair.size() != 2)
      throw std::invalid_argument("plan() returned a tuple of " + std::to_string(pair.size()) +
                                  " items (expected (waypoints, status))");
    d["waypoints"] = pair[0];
    d["status"] = pair[1];
  } else if (py::isinstance<py::dict>(returned)) {
    d = returned.cast<py::dict>();
  } else {
    throw std::invalid_argument("plan() returned neither a (waypoints, status) tuple nor a dict");
  }
  planners::PlanResult result;
  result.status = statusNamed(d.contains("status") ? d["status"].cast<std::string>() : "ok");
  result.replan_after = d.contains("replan_after") ? d["replan_after"].cast<double>() : 1.0;
  if (d.contains("message")) result.message = d["message"].cast<std::string>();
  if (d.contains("counters"))
    for (const auto& [key, value] : d["counters"].cast<py::dict>())
      result.stats.counters.emplace_back(key.cast<std::string>(), value.cast<double>());
  if (result.status != planners::PlanStatus::ok && result.status != planners::PlanStatus::recovery)
    return result;
  if (d.contains("segments")) {
    std::vector<env::PolynomialSegment> segments;
    for (const py::handle item : d["segments"]) {
      const auto [duration, coefficients] =
          item.cast<std::pair<double, Eigen::Matrix<double, 3, 8>>>();
      env::PolynomialSegment segment;
      segment.duration = duration;
      segment.coefficients = coefficients;
      segments.push_back(segment);
    }
    result.trajectory = env::Trajectory(std::move(segments));
  } else if (d.contains("waypoints")) {
    // Waypoints are flown from the vehicle's position: min-snap legs whose peak speed is
    // `speed` (env/trajectory/waypoint_path), 0.8 of the planned max speed unless the planner says
    // otherwise, which keeps a 3 m rest-to-rest leg under 10 m/s^2 at 5 m/s.
    std::vector<Eigen::Vector3d> points{request.state.position};
    for (const py::handle p : d["waypoints"]) {
      const auto point = p.cast<Eigen::Vector3d>();
      if ((point - points.back()).norm() > 1e-6) points.push_back(point);
    }
    const double speed = d.contains("speed") ? d["speed"].cast<double>() : 0.8 * limits_.max_speed;
    if (points.size() >= 2) result.trajectory = env::waypointTrajectory(points, speed);
  }
  if (result.trajectory.empty() && result.message.empty())
    result.message = "plan() returned status ok without waypoints or segments";
  return result;
}

}  // namespace peacock::bench
