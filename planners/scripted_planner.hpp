#pragma once

#include "planners/planner.hpp"

namespace peacock::planners {

/// Flies one fixed trajectory (the `fly` command's waypoint path): the first plan() returns
/// it whole, the next reports no_informative_move ("scripted path finished"). Not an
/// exploration planner; it exists so scripted flights run through the same episode loop.
class ScriptedPlanner final : public Planner {
 public:
  explicit ScriptedPlanner(env::Trajectory path) : path_(std::move(path)) {}

  std::string name() const override { return "scripted"; }
  void setup(const PlannerContext& context) override {
    done_ = false;
    limits_ = {context.max_speed, context.max_acceleration};
  }
  PlanResult plan(const PlanRequest& request) override;
  PlannerLimits effectiveLimits() const override;

 private:
  env::Trajectory path_;
  bool done_ = false;
  PlannerLimits limits_;  // the scenario's: the `fly` command times its path within them
};

}  // namespace peacock::planners
