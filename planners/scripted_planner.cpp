#include "planners/scripted_planner.hpp"

namespace peacock::planners {

PlanResult ScriptedPlanner::plan(const PlanRequest& /*request*/) {
  PlanResult result;
  if (done_) {
    result.status = PlanStatus::no_informative_move;
    result.message = "scripted path finished";
    return result;
  }
  done_ = true;
  result.status = PlanStatus::ok;
  result.trajectory = path_;
  result.replan_after = path_.duration();
  return result;
}

PlannerLimits ScriptedPlanner::effectiveLimits() const { return limits_; }

}  // namespace peacock::planners
