#include "planners/planner.hpp"

namespace peacock::planners {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::recovery:
      return "recovery";
    case PlanStatus::no_informative_move:
      return "no_informative_move";
    case PlanStatus::no_feasible_move:
      return "no_feasible_move";
    case PlanStatus::failed:
      return "failed";
  }
  return "unknown";
}

env::MotionLimits limitsOf(const PlannerContext& context) {
  return {context.max_speed, context.max_acceleration, context.max_yaw_rate};
}

}  // namespace peacock::planners
