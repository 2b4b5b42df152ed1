#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "planners/planner.hpp"

namespace peacock::bench {

/// A planner written in Python behind the C++ interface, so it flies through the same episode
/// runner, collectors and limit checks as Peacock (docs/python.md "Python planners").
///
/// The object has setup(context) and plan(request); plan returns (path, status) or a dict
/// with "waypoints" or "segments", and optionally "status", "replan_after", "speed",
/// "message", "counters". It may define effective_limits() -> (max_speed, max_acceleration);
/// without it the planner plans with the scenario's. A limit above the scenario's is refused
/// at setup (docs/fair_baselines.md "Fair baselines"). Any Python exception in plan() becomes
/// PlanStatus::failed with the traceback as the message: the episode ends planner_failed and
/// the harness goes on. Needs the GIL held by the caller (the module's functions hold it).
class PythonPlanner final : public planners::Planner {
 public:
  PythonPlanner(pybind11::object planner, std::string name);
  std::string name() const override { return name_; }
  void setup(const planners::PlannerContext& context) override;
  planners::PlanResult plan(const planners::PlanRequest& request) override;
  planners::PlannerLimits effectiveLimits() const override { return limits_; }

 private:
  planners::PlanResult translate(const pybind11::handle& returned,
                                 const planners::PlanRequest& request) const;

  pybind11::object planner_;
  std::string name_;
  planners::PlannerContext context_;
  planners::PlannerLimits limits_;
};

/// The traceback of the Python exception being handled, as Python prints it.
std::string pythonTraceback(pybind11::error_already_set& error);

}  // namespace peacock::bench
